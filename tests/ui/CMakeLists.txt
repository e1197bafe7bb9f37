# GUI tests: need a display (Xvfb with the xcb platform); scripts/test.sh provides one.
add_executable(editor_tests EditorTests.cpp)
target_link_libraries(editor_tests PRIVATE patchwork_ui Qt6::Test patchwork_warnings)
target_compile_definitions(editor_tests PRIVATE PATCHWORK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
add_test(NAME editor_tests COMMAND editor_tests)
set_tests_properties(editor_tests PROPERTIES TIMEOUT 300)
