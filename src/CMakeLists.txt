# One library per layer; each links only what it needs.
#   sim  the method (Eigen only: no GL, SDL, ImGui or file formats)
#   io   files: paintings, brush scripts
#   seed paintings from contour pictures (OpenCV, stb_image)
#   cli  waterpaint-cli
add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(seed)
add_subdirectory(cli)
