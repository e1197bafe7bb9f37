# The fuzzers (clang only): cmake -DPATCHWORK_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
add_executable(s3d_reader_fuzz S3dReaderFuzz.cpp)
target_link_libraries(s3d_reader_fuzz PRIVATE patchwork_core)
target_compile_options(s3d_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(s3d_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

# The OBJ reader and writer use the model alone: their sources are built in here, so the fuzzing
# build stays without Qt, OpenMesh and Open CASCADE.
set(obj_sources ${PROJECT_SOURCE_DIR}/core/io/src/ObjReader.cpp
    ${PROJECT_SOURCE_DIR}/core/io/src/ObjStatements.cpp ${PROJECT_SOURCE_DIR}/core/io/src/ObjWriter.cpp)
add_executable(obj_reader_fuzz ObjReaderFuzz.cpp ${obj_sources})
target_include_directories(obj_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/core/io/include
                           ${PROJECT_SOURCE_DIR}/core/io/src)
target_link_libraries(obj_reader_fuzz PRIVATE patchwork_core)
target_compile_options(obj_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(obj_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
