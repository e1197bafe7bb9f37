add_executable(io_tests MeshExportTests.cpp AtomicFileTests.cpp)
target_link_libraries(io_tests PRIVATE patchwork_io patchwork_testsupport OpenMeshCore
                      GTest::gtest_main patchwork_warnings)
target_compile_definitions(io_tests PRIVATE PATCHWORK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
gtest_discover_tests(io_tests)
