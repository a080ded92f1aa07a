add_executable(waterpaint-cli
  command_line.cpp
  commands.cpp
  main.cpp
)
target_link_libraries(waterpaint-cli PRIVATE waterpaint_io nlohmann_json::nlohmann_json)
waterpaint_warnings(waterpaint-cli)
