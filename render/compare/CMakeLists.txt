# render/compare: the methods and evaluators side by side (images, timings, differences
# against the reference), for renders and for analysis shading.
patchwork_add_library(render_compare HEADERS_IN render
  SOURCES
    src/AnalysisComparison.cpp
    src/Comparison.cpp
  PUBLIC patchwork_render_analysis)
set_target_properties(patchwork_render_compare PROPERTIES AUTOMOC OFF)
