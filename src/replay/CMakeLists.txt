# Replaying a painting. waterpaint_replay_core: a history replayed step by step (replay.h),
# simulation only, no GL (the command line's --check and re-flow, the tests). waterpaint_replay:
# the re-flow (its gestures under other parameters), the time-lapse (replayed, drawn by the
# renderer, encoded as video) and the app's replay player (play, pause, speed, scrubber).
add_library(waterpaint_replay_core replay.cpp)
target_include_directories(waterpaint_replay_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(waterpaint_replay_core PUBLIC waterpaint_sim)
waterpaint_warnings(waterpaint_replay_core)

add_library(waterpaint_replay reflow.cpp replay_player.cpp time_lapse.cpp)
target_link_libraries(waterpaint_replay PUBLIC waterpaint_replay_core waterpaint_render
  waterpaint_video)
waterpaint_warnings(waterpaint_replay)
