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

# Reads STEP and IGES for both programs in a process of its own (core/io/CadImportProcess.h).
add_executable(patchwork-import import/main.cpp)
target_link_libraries(patchwork-import PRIVATE patchwork_io patchwork_warnings)
add_dependencies(patchwork-cli patchwork-import)

if(PATCHWORK_BUILD_GUI)
  add_executable(patchwork editor/main.cpp)
  target_link_libraries(patchwork PRIVATE patchwork_ui patchwork_warnings)
  add_dependencies(patchwork patchwork-import)
  target_compile_definitions(patchwork PRIVATE PATCHWORK_VERSION="${PROJECT_VERSION}")
endif()
