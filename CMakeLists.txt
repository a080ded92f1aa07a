cmake_minimum_required(VERSION 3.20)
project(Waterpaint VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(WATERPAINT_WERROR "Treat compiler warnings as errors" OFF)
option(WATERPAINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WATERPAINT_TSAN "Build with ThreadSanitizer (scripts/test: the app tests only)" OFF)
option(WATERPAINT_TESTS "Build the tests" ON)
option(WATERPAINT_BENCH "Build the benchmarks" ON)
option(WATERPAINT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

# Results must be the same bits on every build: no fused multiply-add contraction, which
# would make the fast stepper, the reference and other machines disagree.
add_compile_options(-ffp-contract=off)

if(WATERPAINT_FUZZ)
  # Every library the fuzzer reaches is instrumented for coverage and checked by ASan/UBSan.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(WATERPAINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

if(WATERPAINT_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# Warnings for the project's own targets (not for third-party code).
function(waterpaint_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(WATERPAINT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
# Seeding from pictures: OpenCV for thresholds, edges and (in tests) drawing; stb_image,
# whose implementation Debian's libstb already holds, for reading pictures.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(ZLIB REQUIRED)
if(WATERPAINT_FUZZ)
  # The same code from its header, instrumented (tests/fuzz/stb_image.cpp), so that the
  # picture fuzzer sees inside the decoders.
  add_library(waterpaint_stb_fuzz STATIC tests/fuzz/stb_image.cpp)
  set(WATERPAINT_STB_LIBRARY waterpaint_stb_fuzz)
else()
  find_library(WATERPAINT_STB_LIBRARY stb REQUIRED)
endif()

add_subdirectory(src)

# The layering of src/ (each folder includes only its own layer and those below; the
# simulation uses only the C++ library and Eigen): an include that points upwards fails
# the build. The layers and the rules: tests/check_layout.cmake.
add_custom_target(waterpaint_layout ALL
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P
          ${PROJECT_SOURCE_DIR}/tests/check_layout.cmake
  COMMENT "Checking the layering of src/" VERBATIM)

# Scenes for the tests and the benchmarks (not shipped).
if(WATERPAINT_TESTS OR WATERPAINT_BENCH)
  add_subdirectory(tests/support)
endif()
if(WATERPAINT_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(WATERPAINT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WATERPAINT_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# ---- installing and packaging -----------------------------------------------------------
# `cmake --install build/release --prefix P`: the programs in P/bin, the assets in
# P/share/waterpaint/assets (where the app looks beside its bin/), and what a desktop
# wants: the desktop entry, the icon (SVG and PNG sizes), the .wpaint file type, the
# AppStream metainfo and the man pages. `cpack -G DEB` (in the build folder) makes a Debian
# package of the same, its dependencies found by dpkg-shlibdeps. tests/check_install.sh
# checks both.
include(GNUInstallDirs)
install(TARGETS waterpaint waterpaint-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/waterpaint/assets
  PATTERN desktop EXCLUDE)
install(FILES assets/desktop/waterpaint.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES assets/desktop/io.github.waterpaint.Waterpaint.metainfo.xml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES assets/desktop/waterpaint-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
  RENAME waterpaint.xml)
install(FILES assets/desktop/waterpaint.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(size 16 24 32 48 64 128 256)
  install(FILES assets/desktop/icons/${size}/waterpaint.png
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
install(FILES docs/man/waterpaint.1 docs/man/waterpaint-cli.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_PACKAGE_NAME waterpaint)
set(CPACK_PACKAGE_VENDOR "The Waterpaint authors")
set(CPACK_PACKAGE_CONTACT "The Waterpaint authors <waterpaint@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "paint with simulated drops of water that stay editable")
set(CPACK_PACKAGE_DESCRIPTION
  "Waterpaint simulates drops of water on a smooth sheet: they bead, join and split, so a
water-drop painting stays editable. Paint, push and erase water; tune the method live;
seed a painting from a picture; replay it and export a time-lapse.")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)
# What dpkg-shlibdeps cannot see: the UI font, loaded by path, and a GL driver.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, libgl1-mesa-dri")
include(CPack)
