# Benchmarks: built with the project, run by hand (not part of the test run).


add_executable(evaluator_bench EvaluatorBench.cpp)
target_link_libraries(evaluator_bench PRIVATE patchwork_render benchmark::benchmark_main
                      patchwork_warnings)

# Open CASCADE is an optional peer: when installed, the same binary times Geom_BSplineSurface::D1.
find_package(OpenCASCADE CONFIG QUIET)
if(OpenCASCADE_FOUND)
  target_compile_definitions(evaluator_bench PRIVATE PATCHWORK_HAVE_OCCT)
  target_include_directories(evaluator_bench SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(evaluator_bench PRIVATE TKG3d TKGeomBase TKMath TKernel)
  message(STATUS "evaluator_bench: Open CASCADE ${OpenCASCADE_VERSION} found, timing D1 as a peer")
endif()

add_executable(analysis_bench AnalysisBench.cpp)
target_link_libraries(analysis_bench PRIVATE patchwork_core benchmark::benchmark_main
                      patchwork_warnings)
target_compile_definitions(analysis_bench PRIVATE PATCHWORK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

add_executable(render_bench RenderBench.cpp)
target_link_libraries(render_bench PRIVATE patchwork_render benchmark::benchmark_main
                      patchwork_warnings)
target_compile_definitions(render_bench PRIVATE PATCHWORK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

if(PATCHWORK_BUILD_GUI)
  add_executable(edit_bench EditBench.cpp)
  target_link_libraries(edit_bench PRIVATE patchwork_ui benchmark::benchmark patchwork_warnings)
  target_compile_definitions(edit_bench PRIVATE PATCHWORK_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
endif()

# Assembly import against Open CASCADE's own reader (issue "Real CAD files open whole and safely").
if(OpenCASCADE_FOUND)
  add_executable(make_cad_assembly cad/MakeAssembly.cpp)
  add_executable(occt_read cad/OcctRead.cpp)
  foreach(tool make_cad_assembly occt_read)
    target_include_directories(${tool} SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
    target_link_libraries(${tool} PRIVATE TKSTEP TKIGES TKXSBase TKTopAlgo TKBRep TKG3d
                          TKGeomBase TKMath TKernel)
  endforeach()
endif()
