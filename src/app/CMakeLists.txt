# The painting app. waterpaint_app_core holds everything but main(): the document and its
# history, brush strokes, the simulation thread, the window, the panels and the drawing,
# so the tests drive the same code with synthetic SDL events.
find_package(SDL2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(Threads REQUIRED)

add_library(waterpaint_app_core
  app.cpp
  app_args.cpp
  autosave.cpp
  background_job.cpp
  canvas_input.cpp
  contour_import.cpp
  document_session.cpp
  file_browser.cpp
  file_commands.cpp
  frame_pacer.cpp
  help.cpp
  inks.cpp
  message_dialog.cpp
  undo_history.cpp
  video_export.cpp
  method_panel.cpp
  panel_rects.cpp
  panels.cpp
  pointer_input.cpp
  recent_files.cpp
  render_panel.cpp
  replay_mode.cpp
  shortcuts.cpp
  sim_thread.cpp
  startup_prompts.cpp
  stroke.cpp
  tilt_control.cpp
  termination.cpp
  theme.cpp
  view.cpp
  tool_bar.cpp
  underlay_questions.cpp
  window.cpp
  workspace.cpp
)
target_include_directories(waterpaint_app_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(waterpaint_app_core
  PUBLIC waterpaint_io waterpaint_seed waterpaint_render waterpaint_replay SDL2::SDL2 PkgConfig::IMGUI OpenGL::GL nlohmann_json::nlohmann_json
         Threads::Threads)
# The default painting: assets/ next to the program (an installed copy), else the source
# tree's assets/ (a build tree). See README.md, "The app".
target_compile_definitions(waterpaint_app_core PRIVATE
  WATERPAINT_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets" WATERPAINT_VERSION="${PROJECT_VERSION}")
waterpaint_warnings(waterpaint_app_core)

add_executable(waterpaint main.cpp)
target_link_libraries(waterpaint PRIVATE waterpaint_app_core)
waterpaint_warnings(waterpaint)
