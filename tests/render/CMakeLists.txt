add_executable(render_tests OwnOutputRegressionTests.cpp BezierBatchTests.cpp PacketTests.cpp TrimTests.cpp ComparisonTests.cpp ReferenceTests.cpp ReferenceAuditTests.cpp PoleTests.cpp DirectMethodTests.cpp RendererTests.cpp
               RobustnessTests.cpp AnalysisTests.cpp CropTests.cpp ExitTests.cpp NormalFanTests.cpp
               ReferenceAnalyticTests.cpp)
target_link_libraries(render_tests PRIVATE patchwork_render patchwork_io patchwork_modeling patchwork_testsupport OpenImageIO::OpenImageIO OpenMeshCore Qt6::Core
                      GTest::gtest_main patchwork_warnings)
target_compile_definitions(render_tests PRIVATE PATCHWORK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  PATCHWORK_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data" PATCHWORK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 120) # sanitizer builds on a busy machine list slowly
