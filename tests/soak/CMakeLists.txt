# waterpaint-soak: the real app (waterpaint_app_core) in a real SDL window, driven through
# its own event loop for a long day of work (soak) or until it is killed (work). Run by scripts/soak and scripts/kill-test (docs/reliability.md); not
# installed, and not a ctest (it runs for minutes under Xvfb).
add_executable(waterpaint-soak soak.cpp)
target_link_libraries(waterpaint-soak PRIVATE waterpaint_app_core)
target_include_directories(waterpaint-soak PRIVATE ${PROJECT_SOURCE_DIR}/tests)
waterpaint_warnings(waterpaint-soak)
