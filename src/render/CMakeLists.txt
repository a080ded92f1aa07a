# The droplet renderer (GL only), its CPU half (no GL) and its offscreen context (SDL), as
# three targets, so that the renderer itself needs neither SDL nor ImGui (its panel is the
# app's: app/render_panel.h), and its CPU half (bodies, splats, the field) is tested without
# a GL context.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(SDL2 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's libstb holds the stb implementations; the headers live in /usr/include/stb.
find_library(STB_LIBRARY NAMES stb REQUIRED)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)

# The shaders, embedded: a C++ file generated from shaders/*.vert and *.frag.
file(GLOB WATERPAINT_SHADER_FILES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUTPUT=${embedded}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${WATERPAINT_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders/"
  VERBATIM)

# internal/ holds the headers that only this folder's .cpp files include (named from src/,
# "render/internal/tiles.h"); nothing outside render but the tests reaches them
# (tests/check_layout.cmake checks, on every build).
find_package(Threads REQUIRED)
add_library(waterpaint_field frame_water.cpp water_field.cpp water_shading.cpp)
target_link_libraries(waterpaint_field PUBLIC waterpaint_sim Threads::Threads)
waterpaint_warnings(waterpaint_field)

# The renderer as passes, each its own file (docs/architecture.md, "The renderer's passes"),
# listed by water_renderer.cpp in the order a frame runs them.
add_library(waterpaint_render
  composite.cpp
  cpu_shading.cpp
  frame_layout.cpp
  gl_shared.cpp
  gpu_shading.cpp
  render_image.cpp
  shader_sources.cpp
  sheet_cache.cpp
  stain_layer.cpp
  tiles.cpp
  water_renderer.cpp
  ${embedded}
)
target_include_directories(waterpaint_render PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(waterpaint_render PUBLIC waterpaint_field waterpaint_model OpenGL::GL
  PRIVATE waterpaint_files waterpaint_picture ${STB_LIBRARY})
waterpaint_warnings(waterpaint_render)

add_library(waterpaint_offscreen offscreen_gl.cpp)
target_link_libraries(waterpaint_offscreen PUBLIC OpenGL::GL PRIVATE SDL2::SDL2)
target_include_directories(waterpaint_offscreen PUBLIC ${PROJECT_SOURCE_DIR}/src)
waterpaint_warnings(waterpaint_offscreen)

# The field's splat and shading loops are written to vectorize, which GCC does at -O3 (its
# -O2 leaves loops of unknown trip count alone), and only if sqrt need not set errno nor the
# float operations of both sides of a select keep their traps. The bodies, splats and the
# stain's field (frame_water.cpp) were built with the field's flags when they shared its
# file, and still are, so that their floats come out as they did.
set_source_files_properties(frame_water.cpp water_field.cpp water_shading.cpp
  PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fno-trapping-math")
