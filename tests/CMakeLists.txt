find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(waterpaint_tests
  test_brush.cpp
  test_brush_script.cpp
  test_cli.cpp
  test_fast_stepper.cpp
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
