# render/analysis: surface analysis shading (curvature, zebra, isophotes, normals) on the
# exact surface, one primary ray per pixel.
patchwork_add_library(render_analysis HEADERS_IN render
  SOURCES src/Analysis.cpp
  PUBLIC patchwork_render_integrate)
set_target_properties(patchwork_render_analysis PROPERTIES AUTOMOC OFF)
