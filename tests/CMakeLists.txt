find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(waterpaint_tests
  test_brush.cpp
  test_brush_script.cpp
  test_cli.cpp
  test_painting_file.cpp
  test_params.cpp
  test_particles.cpp
  test_reference_stepper.cpp
)
target_link_libraries(waterpaint_tests PRIVATE waterpaint_io GTest::gtest_main)
target_compile_definitions(waterpaint_tests PRIVATE
  WATERPAINT_CLI="$<TARGET_FILE:waterpaint-cli>"
  WATERPAINT_ASSETS="${PROJECT_SOURCE_DIR}/assets")
add_dependencies(waterpaint_tests waterpaint-cli)
waterpaint_warnings(waterpaint_tests)
gtest_discover_tests(waterpaint_tests DISCOVERY_TIMEOUT 60)

# The renderer's tests need a real GL context (Mesa llvmpipe, no display: SDL's offscreen
# driver), so they are a separate executable.
add_executable(waterpaint_gl_tests test_render.cpp)
target_link_libraries(waterpaint_gl_tests PRIVATE waterpaint_render waterpaint_offscreen
  GTest::gtest_main)
target_compile_definitions(waterpaint_gl_tests PRIVATE WATERPAINT_CLI="$<TARGET_FILE:waterpaint-cli>")
add_dependencies(waterpaint_gl_tests waterpaint-cli)
waterpaint_warnings(waterpaint_gl_tests)
# Mesa and LLVM keep allocations until exit, which LeakSanitizer reports; the suppressions
# cover only those libraries, and only for these tests.
gtest_discover_tests(waterpaint_gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_mesa.supp:print_suppressions=0")

# The app, driven by synthetic SDL events through a real (offscreen) GL context. Its own
# executable, so that the ThreadSanitizer build (WATERPAINT_TSAN) builds only this.
if(TARGET waterpaint_app_core)
  add_executable(waterpaint_app_tests test_app.cpp)
  target_link_libraries(waterpaint_app_tests PRIVATE waterpaint_app_core GTest::gtest_main)
  waterpaint_warnings(waterpaint_app_tests)
  # The tests pick SDL's offscreen driver themselves; Mesa's leaks as for the GL tests.
  gtest_discover_tests(waterpaint_app_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_mesa.supp:print_suppressions=0")
endif()
