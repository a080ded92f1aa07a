# Whole files written atomically and read with a size limit, in no format: below the
# formats here and the renderer's PNG export, which needs no JSON.
add_library(waterpaint_files atomic_file.cpp)
target_include_directories(waterpaint_files PUBLIC ${PROJECT_SOURCE_DIR}/src)
waterpaint_warnings(waterpaint_files)

# Pictures (stb_image, whose implementation Debian's libstb holds): the one reader of every
# picture the program opens, its header checked against the limits before decoding.
# zlib inflates a PNG's data once before stb_image does, to refuse decompression bombs.
add_library(waterpaint_picture picture.cpp)
target_link_libraries(waterpaint_picture PUBLIC waterpaint_model
  PRIVATE waterpaint_files ${WATERPAINT_STB_LIBRARY} ZLIB::ZLIB)
waterpaint_warnings(waterpaint_picture)

# The file formats (nlohmann-json, private). internal/ holds the headers that only these
# .cpp files include, by their bare names; nothing outside io reaches them
# (tests/check_layout.cmake checks, on every build).
add_library(waterpaint_io
  recovery.cpp
  brush_script.cpp
  history_json.cpp
  painting_file.cpp
  symmetry_json.cpp
)
target_link_libraries(waterpaint_io PUBLIC waterpaint_model waterpaint_files
  PRIVATE nlohmann_json::nlohmann_json)
waterpaint_warnings(waterpaint_io)
