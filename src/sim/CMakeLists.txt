add_library(waterpaint_sim
  brush.cpp
  fast_stepper.cpp
  history.cpp
  ink.cpp
  params.cpp
  particles.cpp
  reference_stepper.cpp
  stepper.cpp
  tilt.cpp
  worker_pool.cpp
)
target_include_directories(waterpaint_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(waterpaint_sim PUBLIC Eigen3::Eigen Threads::Threads)
waterpaint_warnings(waterpaint_sim)
