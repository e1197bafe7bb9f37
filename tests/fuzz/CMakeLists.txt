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

# The STEP and IGES import, its sources built in the same way (Open CASCADE is not instrumented:
# its crashes show as SEGVs in its libraries, which scripts/fuzz-cad.sh tells from ours).
if(OpenCASCADE_FOUND)
  set(cad_dir ${PROJECT_SOURCE_DIR}/core/io/src)
  add_executable(cad_import_fuzz CadImportFuzz.cpp ${cad_dir}/CadImport.cpp ${cad_dir}/CadFaces.cpp
                 ${cad_dir}/CadFaceConversion.cpp ${cad_dir}/CadTrimLoops.cpp
                 ${cad_dir}/CadMeshFallback.cpp ${cad_dir}/CadSession.cpp ${cad_dir}/FileReadWatch.cpp
                 ${cad_dir}/FileKinds.cpp)
  target_include_directories(cad_import_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/core/io/include ${cad_dir})
  target_include_directories(cad_import_fuzz SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(cad_import_fuzz PRIVATE patchwork_core TKXDESTEP TKXDEIGES TKXCAF TKVCAF
                        TKLCAF TKCAF TKSTEP TKIGES TKXSBase TKBRep TKTopAlgo TKGeomAlgo TKGeomBase
                        TKG3d TKG2d TKMath TKernel TKShHealing TKMesh)
  target_compile_options(cad_import_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(cad_import_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
