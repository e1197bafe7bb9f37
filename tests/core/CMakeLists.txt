add_executable(core_tests
  BezierPatchTests.cpp
  EvaluatorTests.cpp
  CurvatureTests.cpp
  EditTests.cpp
  ValidationTests.cpp
  S3dRoundTripTests.cpp
  S3dMalformedTests.cpp
  CameraTests.cpp
  TessellatorTests.cpp
  TrimTests.cpp
)
target_link_libraries(core_tests PRIVATE patchwork_core GTest::gtest_main patchwork_warnings)
target_compile_definitions(core_tests PRIVATE
  PATCHWORK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  PATCHWORK_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
include(GoogleTest)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 120) # sanitizer builds on a busy machine list slowly
