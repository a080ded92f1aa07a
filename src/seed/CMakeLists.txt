add_library(waterpaint_seed
  grey_image.cpp
  seed.cpp
  skeleton.cpp
)
target_link_libraries(waterpaint_seed
  PUBLIC waterpaint_sim
  PRIVATE waterpaint_model waterpaint_files waterpaint_picture opencv_core opencv_imgproc)
target_include_directories(waterpaint_seed SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
waterpaint_warnings(waterpaint_seed)
