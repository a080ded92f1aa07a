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
find_library(WATERPAINT_STB_LIBRARY stb REQUIRED)

add_subdirectory(src)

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
