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
# --version prints the project's version (CMakeLists.txt's project()).
target_compile_definitions(waterpaint-cli PRIVATE WATERPAINT_VERSION="${PROJECT_VERSION}")
waterpaint_warnings(waterpaint-cli)
