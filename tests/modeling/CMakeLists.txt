add_executable(modeling_tests ModelingTests.cpp CurveTests.cpp PatchOperationTests.cpp ContinuityTests.cpp)
target_link_libraries(modeling_tests PRIVATE patchwork_modeling GTest::gtest_main patchwork_warnings)
target_include_directories(modeling_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support) # EdgeForms.h
gtest_discover_tests(modeling_tests DISCOVERY_TIMEOUT 120) # sanitizer builds on a busy machine list slowly
