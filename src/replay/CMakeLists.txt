# The time-lapse: a painting's history replayed, drawn by the renderer, encoded as video.
add_library(waterpaint_replay time_lapse.cpp)
target_link_libraries(waterpaint_replay PUBLIC waterpaint_render waterpaint_video)
waterpaint_warnings(waterpaint_replay)
