# libFuzzer needs clang; scripts/test configures a separate build for it (docs/fuzzing.md).
add_executable(fuzz_files fuzz_files.cpp)
target_link_libraries(fuzz_files PRIVATE waterpaint_io)
target_link_options(fuzz_files PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_pictures fuzz_pictures.cpp)
target_link_libraries(fuzz_pictures PRIVATE waterpaint_seed waterpaint_picture)
target_link_options(fuzz_pictures PRIVATE -fsanitize=fuzzer)
waterpaint_warnings(fuzz_pictures)
