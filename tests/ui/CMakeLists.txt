# GUI tests: need a display (Xvfb with the xcb platform); scripts/test.sh provides one.
add_executable(editor_tests EditorTests.cpp)
target_link_libraries(editor_tests PRIVATE patchwork_ui Qt6::Test patchwork_warnings)
target_compile_definitions(editor_tests PRIVATE PATCHWORK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
add_test(NAME editor_tests COMMAND editor_tests)
set_tests_properties(editor_tests PROPERTIES TIMEOUT 300)
if(PATCHWORK_SANITIZE MATCHES "address")
  # Mesa's llvmpipe keeps allocations from its JIT-compiled shaders, which LeakSanitizer
  # cannot attribute to a library (no module, no frames) and so cannot suppress by name. Leak
  # checking stays on for every other test; here ASan still catches every memory error.
  set_tests_properties(editor_tests PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=1")
endif()

# The viewport's parts without GL (no display needed).
add_executable(viewport_parts_tests ViewportPartsTests.cpp)
target_link_libraries(viewport_parts_tests PRIVATE patchwork_ui GTest::gtest_main patchwork_warnings)
gtest_discover_tests(viewport_parts_tests DISCOVERY_TIMEOUT 120) # sanitizer builds on a busy machine list slowly

# The modelling workspace through its menus and dialogs (needs a display, like editor_tests).
add_executable(workspace_tests WorkspaceTests.cpp)
target_link_libraries(workspace_tests PRIVATE patchwork_ui Qt6::Test patchwork_warnings)
target_compile_definitions(workspace_tests PRIVATE PATCHWORK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
add_test(NAME workspace_tests COMMAND workspace_tests)
set_tests_properties(workspace_tests PROPERTIES TIMEOUT 300)
if(PATCHWORK_SANITIZE MATCHES "address")
  set_tests_properties(workspace_tests PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=1")
endif()

# The viewport's tools, each on a host without GL (tools/ToolTestHost.h): no display needed.
add_executable(tool_tests tools/main.cpp tools/NavigationToolTests.cpp tools/SelectToolTests.cpp
               tools/GizmoToolTests.cpp tools/RubberBandToolTests.cpp tools/CurveToolTests.cpp
               tools/HoleToolTests.cpp tools/ToolChainTests.cpp)
target_link_libraries(tool_tests PRIVATE patchwork_ui GTest::gtest patchwork_warnings)
gtest_discover_tests(tool_tests DISCOVERY_TIMEOUT 120 PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen)
