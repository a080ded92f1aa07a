# One library per layer; each links only what it needs.
#   sim     the method (Eigen only: no GL, SDL, ImGui or file formats)
#   model   the painting's settings, Document and the limits (header-only, on sim)
#   io      files: paintings, brush scripts, recovery files; atomic writes
#   seed    paintings from contour pictures (OpenCV, stb_image)
#   render  the droplet renderer (GL), its offscreen context (SDL), its panel (ImGui)
#   video   time-lapse files: H.264 MP4, animated WebP, GIF (FFmpeg's libraries)
#   replay  the time-lapse: a painting's history replayed, drawn and encoded
#   cli     waterpaint-cli
#   app     waterpaint, the painting app (SDL2, OpenGL, Dear ImGui)
add_subdirectory(sim)
add_subdirectory(model)
add_subdirectory(io)
add_subdirectory(seed)
add_subdirectory(render)
add_subdirectory(video)
add_subdirectory(replay)
add_subdirectory(cli)
add_subdirectory(app)
