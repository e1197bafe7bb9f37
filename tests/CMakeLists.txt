find_package(GTest CONFIG REQUIRED)
include(GoogleTest)
add_subdirectory(core)
add_subdirectory(render)
if(PATCHWORK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh
         $<TARGET_FILE:patchwork-cli> ${PROJECT_SOURCE_DIR}/scenes)
