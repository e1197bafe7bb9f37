add_executable(io_tests MeshExportTests.cpp AtomicFileTests.cpp ObjFileTests.cpp)
target_link_libraries(io_tests PRIVATE patchwork_io patchwork_testsupport OpenMeshCore
                      GTest::gtest_main patchwork_warnings)
if(PATCHWORK_WITH_OPENCASCADE)
  target_sources(io_tests PRIVATE CadImportTests.cpp CadExportTests.cpp CadFaceAreaTests.cpp
                 CadCorpusTests.cpp CadHostileTests.cpp)
  add_dependencies(io_tests patchwork-import) # CadHostileTests run it
  # Open CASCADE as the peer: it builds, writes and measures the solids.
  target_link_libraries(io_tests PRIVATE TKBO TKPrim TKXDESTEP TKXCAF TKVCAF TKLCAF TKCAF TKSTEP
                        TKIGES TKXSBase TKBRep TKTopAlgo TKGeomAlgo TKGeomBase TKG3d TKG2d TKMath TKernel)
  target_include_directories(io_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  # The direct method on the corpus against Open CASCADE's geometry and mesh.
  add_executable(cad_render_tests CadEdgeRayTests.cpp)
  target_link_libraries(cad_render_tests PRIVATE patchwork_render patchwork_io patchwork_testsupport
                        GTest::gtest_main patchwork_warnings TKMesh TKXDESTEP TKXCAF TKVCAF TKLCAF
                        TKCAF TKSTEP TKIGES TKXSBase TKBO TKPrim TKBRep TKTopAlgo TKGeomAlgo
                        TKGeomBase TKG3d TKG2d TKMath TKernel)
  target_include_directories(cad_render_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_compile_definitions(cad_render_tests PRIVATE PATCHWORK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(cad_render_tests DISCOVERY_TIMEOUT 120)
else()
  target_sources(io_tests PRIVATE CadUnavailableTests.cpp)
endif()
target_compile_definitions(io_tests PRIVATE PATCHWORK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  PATCHWORK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(io_tests DISCOVERY_TIMEOUT 120) # sanitizer builds on a busy machine list slowly
