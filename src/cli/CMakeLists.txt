add_executable(waterpaint-cli
  cmd_seed.cpp
  command_line.cpp
  commands.cpp
  main.cpp
)
target_link_libraries(waterpaint-cli PRIVATE waterpaint_io waterpaint_seed nlohmann_json::nlohmann_json)
waterpaint_warnings(waterpaint-cli)
