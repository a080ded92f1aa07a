# The painting app. waterpaint_app_core holds everything but main(): the document and its
# history, brush strokes, the simulation thread, the window, the panels and the drawing,
# so the tests drive the same code with synthetic SDL events.
find_package(SDL2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(Threads REQUIRED)

# Shaders are files in shaders/, embedded into the program at build time so it runs from
# anywhere.
set(WATERPAINT_SHADERS ${PROJECT_SOURCE_DIR}/shaders/discs.vert ${PROJECT_SOURCE_DIR}/shaders/discs.frag)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded} -DSHADERS="${WATERPAINT_SHADERS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${WATERPAINT_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders")

add_library(waterpaint_app_core
  app.cpp
  disc_renderer.cpp
  document_session.cpp
  file_browser.cpp
  history.cpp
  method_panel.cpp
  pointer_input.cpp
  sim_thread.cpp
  stroke.cpp
  view.cpp
  window.cpp
  ${embedded}
)
target_include_directories(waterpaint_app_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(waterpaint_app_core
  PUBLIC waterpaint_io SDL2::SDL2 PkgConfig::IMGUI OpenGL::GL Threads::Threads)
# The default painting: assets/ next to the program (an installed copy), else the source
# tree's assets/ (a build tree). See README.md, "The app".
target_compile_definitions(waterpaint_app_core PRIVATE
  WATERPAINT_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
waterpaint_warnings(waterpaint_app_core)

add_executable(waterpaint main.cpp)
target_link_libraries(waterpaint PRIVATE waterpaint_app_core)
waterpaint_warnings(waterpaint)
