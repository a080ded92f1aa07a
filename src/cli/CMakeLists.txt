add_executable(waterpaint-cli
  cmd_render.cpp
  cmd_replay.cpp
  cmd_seed.cpp
  command_line.cpp
  commands.cpp
  main.cpp
)
target_link_libraries(waterpaint-cli PRIVATE waterpaint_io waterpaint_seed waterpaint_render
  waterpaint_offscreen waterpaint_replay nlohmann_json::nlohmann_json)
waterpaint_warnings(waterpaint-cli)
