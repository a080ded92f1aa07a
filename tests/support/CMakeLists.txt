# Support for the tests and the benchmarks, never shipped: deterministic scenes of water at
# any size (scenes.h), the same numbers on every machine.
add_library(waterpaint_scenes STATIC scenes.cpp)
target_include_directories(waterpaint_scenes PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(waterpaint_scenes PUBLIC waterpaint_sim)
waterpaint_warnings(waterpaint_scenes)
