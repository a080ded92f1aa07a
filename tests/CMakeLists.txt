find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(waterpaint_tests
  test_brush.cpp
  test_brush_script.cpp
  test_cli.cpp
  test_fuzz_regressions.cpp
  test_fast_stepper.cpp
  test_history.cpp
  test_ink.cpp
  test_painting_file.cpp
  test_params.cpp
  test_particles.cpp
  test_recovery.cpp
  test_reference_stepper.cpp
  test_tilt.cpp
)
# waterpaint_seed and waterpaint_picture: test_fuzz_regressions.cpp replays the picture
# fuzzer's inputs through seeding too.
target_link_libraries(waterpaint_tests PRIVATE waterpaint_io waterpaint_seed waterpaint_picture
  waterpaint_replay_core
  waterpaint_scenes
  GTest::gtest_main)
target_compile_definitions(waterpaint_tests PRIVATE
  WATERPAINT_VERSION="${PROJECT_VERSION}"
  WATERPAINT_CLI="$<TARGET_FILE:waterpaint-cli>"
  WATERPAINT_ASSETS="${PROJECT_SOURCE_DIR}/assets"
  WATERPAINT_TESTS="${PROJECT_SOURCE_DIR}/tests")
add_dependencies(waterpaint_tests waterpaint-cli)
waterpaint_warnings(waterpaint_tests)
gtest_discover_tests(waterpaint_tests DISCOVERY_TIMEOUT 60)

# The stepper on several threads: its own executable, so that scripts/test can build and
# run it under ThreadSanitizer with the app's tests.
add_executable(waterpaint_thread_tests test_threads.cpp)
target_link_libraries(waterpaint_thread_tests PRIVATE waterpaint_sim waterpaint_scenes
  GTest::gtest_main)
waterpaint_warnings(waterpaint_thread_tests)
gtest_discover_tests(waterpaint_thread_tests DISCOVERY_TIMEOUT 60)

# The layering of src/ (also checked by every build: waterpaint_layout).
add_test(NAME Layout.LayersIncludeOnlyDownwards
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layout.cmake)
# ... and that check, over small trees that each break one of its rules: it refuses them.
add_test(NAME Layout.TheCheckCatchesEachBreach
  COMMAND ${CMAKE_COMMAND} -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_layout.cmake
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layout-trees -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layout_catches.cmake)

# The independent reading of the method (tests/oracle, Python's standard library only)
# against `waterpaint-cli simulate`: its hand-made edge scenes must agree bit for bit.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME Oracle.EdgeScenesAgreeBitForBit
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/oracle/check.py)
set_tests_properties(Oracle.EdgeScenesAgreeBitForBit PROPERTIES
  ENVIRONMENT "WPCLI=$<TARGET_FILE:waterpaint-cli>" TIMEOUT 300)

# Seeding from pictures. GoldenSeed (test_golden_seed.cpp) and GoldenRender
# (test_golden_render.cpp, below) compare hashes of fixed outputs with tests/golden/hashes.txt;
# scripts/update-golden makes them again when a change is meant.
add_executable(waterpaint_seed_tests test_cli_seed.cpp test_golden_seed.cpp test_grey_image.cpp
  test_seed.cpp test_skeleton.cpp)
target_link_libraries(waterpaint_seed_tests PRIVATE waterpaint_seed waterpaint_io opencv_core
  opencv_imgproc opencv_imgcodecs ${WATERPAINT_STB_LIBRARY} GTest::gtest_main)
# Text for the seeding tests is drawn with a real font (Debian's fonts-dejavu-core, in the
# package list) by stb_truetype.
target_compile_definitions(waterpaint_seed_tests PRIVATE
  WATERPAINT_CLI="$<TARGET_FILE:waterpaint-cli>"
  WATERPAINT_ASSETS="${PROJECT_SOURCE_DIR}/assets"
  WATERPAINT_TESTS="${PROJECT_SOURCE_DIR}/tests"
  WATERPAINT_FONTS="/usr/share/fonts/truetype/dejavu/")
add_dependencies(waterpaint_seed_tests waterpaint-cli)
waterpaint_warnings(waterpaint_seed_tests)
gtest_discover_tests(waterpaint_seed_tests DISCOVERY_TIMEOUT 60)

# A debug view of seeding (the particles over the picture), to judge by eye.
add_executable(waterpaint_seed_preview seed_preview.cpp)
target_link_libraries(waterpaint_seed_preview PRIVATE waterpaint_seed opencv_core opencv_imgproc
  opencv_imgcodecs)
waterpaint_warnings(waterpaint_seed_preview)
# The renderer's tests need a real GL context (Mesa llvmpipe, no display: SDL's offscreen
# driver), so they are a separate executable.
add_executable(waterpaint_gl_tests test_cli_replay.cpp test_golden_render.cpp test_render.cpp)
target_link_libraries(waterpaint_gl_tests PRIVATE waterpaint_render waterpaint_offscreen waterpaint_io
  GTest::gtest_main)
target_compile_definitions(waterpaint_gl_tests PRIVATE WATERPAINT_CLI="$<TARGET_FILE:waterpaint-cli>"
  WATERPAINT_ASSETS="${PROJECT_SOURCE_DIR}/assets"
  WATERPAINT_TESTS="${PROJECT_SOURCE_DIR}/tests")
add_dependencies(waterpaint_gl_tests waterpaint-cli)
waterpaint_warnings(waterpaint_gl_tests)
# Mesa's GL driver (dlopen'ed by EGL, unloaded again at exit) leaves allocations that
# LeakSanitizer reports with frames in "<unknown module>", so no suppression can name
# them. Leak checking is therefore off for these tests only (and the waterpaint-cli they
# run); AddressSanitizer's other checks and UBSan stay on.
gtest_discover_tests(waterpaint_gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
  "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")

# The app, driven by synthetic SDL events through a real (offscreen) GL context. Its own
# executable, so that the ThreadSanitizer build (WATERPAINT_TSAN) builds only this.
if(TARGET waterpaint_app_core)
  add_executable(waterpaint_app_tests test_app.cpp)
  target_link_libraries(waterpaint_app_tests PRIVATE waterpaint_app_core GTest::gtest_main)
  # WATERPAINT_APP: the program itself, for its command line's exit codes.
  target_compile_definitions(waterpaint_app_tests PRIVATE
    WATERPAINT_ASSETS="${PROJECT_SOURCE_DIR}/assets" WATERPAINT_APP="$<TARGET_FILE:waterpaint>"
    WATERPAINT_VERSION="${PROJECT_VERSION}")
  add_dependencies(waterpaint_app_tests waterpaint)
  waterpaint_warnings(waterpaint_app_tests)
  # The tests pick SDL's offscreen driver themselves. Leak checking is off as for the GL
  # tests (Mesa's unloaded driver, see above).
  gtest_discover_tests(waterpaint_app_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  # The app's parts that need no window or GL context: the simulation thread, the undo
  # history, the stroke sampler. The ThreadSanitizer build builds these too.
  add_executable(waterpaint_app_unit_tests test_shortcuts.cpp test_sim_thread.cpp test_stroke.cpp
    test_tilt_control.cpp test_undo_history.cpp)
  target_link_libraries(waterpaint_app_unit_tests PRIVATE waterpaint_app_core GTest::gtest_main)
  waterpaint_warnings(waterpaint_app_unit_tests)
  gtest_discover_tests(waterpaint_app_unit_tests DISCOVERY_TIMEOUT 60)
  # The soak and the kill test's driver (scripts/soak, scripts/kill-test).
  add_subdirectory(soak)
endif()

# Time-lapse files. The MP4 and GIF checks read the files back with ffprobe (Debian's
# ffmpeg, in the package list).
add_executable(waterpaint_video_tests test_video.cpp)
target_link_libraries(waterpaint_video_tests PRIVATE waterpaint_video GTest::gtest_main)
waterpaint_warnings(waterpaint_video_tests)
gtest_discover_tests(waterpaint_video_tests DISCOVERY_TIMEOUT 60)

# The renderer's CPU stages (bodies, splats, the field's fast loops against their reference:
# src/render/water_field.h), without GL.
add_executable(waterpaint_field_tests test_render_bodies.cpp test_render_field.cpp
  test_water_field.cpp)
target_link_libraries(waterpaint_field_tests PRIVATE waterpaint_field GTest::gtest_main)
waterpaint_warnings(waterpaint_field_tests)
gtest_discover_tests(waterpaint_field_tests DISCOVERY_TIMEOUT 60)

# Installing (the top-level CMakeLists.txt's install rules) into a temporary prefix, and
# running what was installed from there.
if(TARGET waterpaint)
  add_test(NAME Install.IntoAPrefixRunsFromThere
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
            ${PROJECT_VERSION})
  add_test(NAME Install.TheDebianPackageDeclaresItsDependencies
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_package.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION})
  set_tests_properties(Install.IntoAPrefixRunsFromThere Install.TheDebianPackageDeclaresItsDependencies
    PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1" TIMEOUT 300)
endif()
