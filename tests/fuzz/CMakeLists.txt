# The s3d reader fuzzer (clang only): cmake -DPATCHWORK_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
add_executable(s3d_reader_fuzz S3dReaderFuzz.cpp)
target_link_libraries(s3d_reader_fuzz PRIVATE patchwork_core)
target_compile_options(s3d_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(s3d_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
