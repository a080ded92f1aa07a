# Time-lapse files (H.264 MP4, animated WebP, GIF) through FFmpeg's libraries. Depends on
# nothing else of Waterpaint: it takes RGBA frames, whoever rendered them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)

add_library(waterpaint_video video_writer.cpp)
target_include_directories(waterpaint_video PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(waterpaint_video PRIVATE PkgConfig::FFMPEG waterpaint_files)
waterpaint_warnings(waterpaint_video)
