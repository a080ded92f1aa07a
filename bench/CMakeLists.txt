add_executable(waterpaint_bench bench_step.cpp)
target_link_libraries(waterpaint_bench PRIVATE waterpaint_sim waterpaint_scenes benchmark::benchmark)
waterpaint_warnings(waterpaint_bench)

add_executable(waterpaint_bench_file bench_file.cpp)
target_link_libraries(waterpaint_bench_file PRIVATE waterpaint_io benchmark::benchmark)
waterpaint_warnings(waterpaint_bench_file)

add_executable(waterpaint_bench_seed bench_seed.cpp)
target_link_libraries(waterpaint_bench_seed PRIVATE waterpaint_seed opencv_core opencv_imgproc
  benchmark::benchmark)
waterpaint_warnings(waterpaint_bench_seed)
add_executable(waterpaint_render_bench bench_render.cpp)
target_link_libraries(waterpaint_render_bench PRIVATE waterpaint_render waterpaint_offscreen
  benchmark::benchmark)
waterpaint_warnings(waterpaint_render_bench)
# The tests' render scenes (tests/render_scenes.h), named from the source root.
target_include_directories(waterpaint_render_bench PRIVATE ${PROJECT_SOURCE_DIR})

# Replay against the bare stepper, and the time-lapse export against its replay and drawing.
add_executable(waterpaint_bench_replay bench_replay.cpp)
target_link_libraries(waterpaint_bench_replay PRIVATE waterpaint_replay waterpaint_scenes waterpaint_offscreen
  waterpaint_io waterpaint_sim benchmark::benchmark)
waterpaint_warnings(waterpaint_bench_replay)
