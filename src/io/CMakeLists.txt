add_library(waterpaint_io
  atomic_file.cpp
  recovery.cpp
  brush_script.cpp
  history_json.cpp
  painting_file.cpp
)
target_link_libraries(waterpaint_io PUBLIC waterpaint_sim PRIVATE nlohmann_json::nlohmann_json)
waterpaint_warnings(waterpaint_io)
