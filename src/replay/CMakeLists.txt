# Replaying a painting: the time-lapse (its history replayed, drawn by the renderer, encoded
# as video) and the re-flow (its gestures under other parameters).
add_library(waterpaint_replay reflow.cpp time_lapse.cpp)
target_link_libraries(waterpaint_replay PUBLIC waterpaint_render waterpaint_video)
waterpaint_warnings(waterpaint_replay)
