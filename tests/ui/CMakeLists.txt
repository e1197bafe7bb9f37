# GUI tests: need a display (Xvfb with the xcb platform); scripts/test.sh provides one. One
# executable per file, all on GuiFixture.h (the main window, fresh for each test function).
function(patchwork_gui_test name)
  add_executable(${name} ${name}.cpp GuiFixture.h)
  target_link_libraries(${name} PRIVATE patchwork_ui Qt6::Test patchwork_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support) # EdgeForms.h
  target_compile_definitions(${name} PRIVATE PATCHWORK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
  if(PATCHWORK_SANITIZE MATCHES "address")
    # Mesa's llvmpipe keeps allocations from its JIT-compiled shaders, which LeakSanitizer
    # cannot attribute to a library (no module, no frames) and so cannot suppress by name. Leak
    # checking stays on for every other test; here ASan still catches every memory error.
    set_tests_properties(${name} PROPERTIES ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=1")
  endif()
endfunction()
foreach(test DocumentEditingTests ViewportTests FileTests TrimEditingTests TransformTests
             SurfaceMenuTests AnalysisGuiTests RenderWindowTests)
  patchwork_gui_test(${test})
endforeach()
# The render window's sized render against the command line's render of the saved scene.
target_compile_definitions(RenderWindowTests PRIVATE PATCHWORK_CLI="$<TARGET_FILE:patchwork-cli>")
add_dependencies(RenderWindowTests patchwork-cli)

# The viewport's parts without GL (no display needed).
add_executable(viewport_parts_tests ViewportPartsTests.cpp)
target_link_libraries(viewport_parts_tests PRIVATE patchwork_ui GTest::gtest_main patchwork_warnings)
gtest_discover_tests(viewport_parts_tests DISCOVERY_TIMEOUT 120) # sanitizer builds on a busy machine list slowly

# The viewport's tools, each on a host without GL (tools/ToolTestHost.h): no display needed.
add_executable(tool_tests tools/main.cpp tools/NavigationToolTests.cpp tools/SelectToolTests.cpp
               tools/GizmoToolTests.cpp tools/RubberBandToolTests.cpp tools/CurveToolTests.cpp
               tools/HoleToolTests.cpp tools/ToolChainTests.cpp)
target_link_libraries(tool_tests PRIVATE patchwork_ui GTest::gtest patchwork_warnings)
gtest_discover_tests(tool_tests DISCOVERY_TIMEOUT 120 PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen)
