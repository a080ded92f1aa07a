add_executable(waterpaint-cli
  command_line.cpp
  cmd_render.cpp
  commands.cpp
  main.cpp
)
target_link_libraries(waterpaint-cli PRIVATE waterpaint_io waterpaint_render waterpaint_offscreen
  nlohmann_json::nlohmann_json)
waterpaint_warnings(waterpaint-cli)
