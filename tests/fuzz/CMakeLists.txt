# libFuzzer needs clang; scripts/test configures a separate build for it.
add_executable(fuzz_files fuzz_files.cpp)
target_link_libraries(fuzz_files PRIVATE waterpaint_io)
target_link_options(fuzz_files PRIVATE -fsanitize=fuzzer)
