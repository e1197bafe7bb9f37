add_executable(tessellation_tests TrimmedTessellationTests.cpp)
target_link_libraries(tessellation_tests PRIVATE patchwork_tessellation GTest::gtest_main patchwork_warnings)
target_include_directories(tessellation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support) # header-only measures
include(GoogleTest)
gtest_discover_tests(tessellation_tests DISCOVERY_TIMEOUT 120) # sanitizer builds on a busy machine list slowly
