# The two programs: thin mains over the libraries.
add_executable(patchwork-cli
  cli/main.cpp
  cli/Arguments.cpp
  cli/Commands.cpp
  cli/InfoCommand.cpp
  cli/EvalCommand.cpp
  cli/RenderCommand.cpp
  cli/ExportCommand.cpp
  cli/CompareCommand.cpp
  cli/MakeCommand.cpp
  cli/AnalyzeCommand.cpp
  cli/StitchCommand.cpp
)
target_link_libraries(patchwork-cli PRIVATE patchwork_render patchwork_io patchwork_modeling Qt6::Core
                      patchwork_warnings)
target_compile_definitions(patchwork-cli PRIVATE PATCHWORK_VERSION="${PROJECT_VERSION}")

if(PATCHWORK_BUILD_GUI)
  add_executable(patchwork editor/main.cpp)
  target_link_libraries(patchwork PRIVATE patchwork_ui patchwork_warnings)
  target_compile_definitions(patchwork PRIVATE PATCHWORK_VERSION="${PROJECT_VERSION}")
endif()
