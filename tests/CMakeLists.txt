find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(waterpaint_tests
  test_brush.cpp
  test_brush_script.cpp
  test_cli.cpp
  test_fuzz_regressions.cpp
  test_painting_file.cpp
  test_params.cpp
  test_particles.cpp
  test_recovery.cpp
  test_reference_stepper.cpp
)
target_link_libraries(waterpaint_tests PRIVATE waterpaint_io GTest::gtest_main)
target_compile_definitions(waterpaint_tests PRIVATE
  WATERPAINT_CLI="$<TARGET_FILE:waterpaint-cli>"
  WATERPAINT_ASSETS="${PROJECT_SOURCE_DIR}/assets"
  WATERPAINT_TESTS="${PROJECT_SOURCE_DIR}/tests")
add_dependencies(waterpaint_tests waterpaint-cli)
waterpaint_warnings(waterpaint_tests)
gtest_discover_tests(waterpaint_tests DISCOVERY_TIMEOUT 60)

# Seeding from pictures.
add_executable(waterpaint_seed_tests test_cli_seed.cpp test_grey_image.cpp test_seed.cpp
  test_skeleton.cpp)
target_link_libraries(waterpaint_seed_tests PRIVATE waterpaint_seed waterpaint_io opencv_core
  opencv_imgproc opencv_imgcodecs GTest::gtest_main)
target_compile_definitions(waterpaint_seed_tests PRIVATE
  WATERPAINT_CLI="$<TARGET_FILE:waterpaint-cli>"
  WATERPAINT_ASSETS="${PROJECT_SOURCE_DIR}/assets")
add_dependencies(waterpaint_seed_tests waterpaint-cli)
waterpaint_warnings(waterpaint_seed_tests)
gtest_discover_tests(waterpaint_seed_tests DISCOVERY_TIMEOUT 60)

# A debug view of seeding (the particles over the picture), to judge by eye.
add_executable(waterpaint_seed_preview seed_preview.cpp)
target_link_libraries(waterpaint_seed_preview PRIVATE waterpaint_seed opencv_core opencv_imgproc
  opencv_imgcodecs)
waterpaint_warnings(waterpaint_seed_preview)
