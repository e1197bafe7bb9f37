# tessellation: trimmed patches as triangles. The trim loops sampled to the surface's tolerance,
# the trimmed domain triangulated with them as constraints (CGAL's 2D constrained Delaunay
# triangulation, private to one .cpp: it is heavy to compile), the surface evaluated at the
# vertices. Uses core only; no Qt.
find_package(CGAL CONFIG REQUIRED)
patchwork_add_library(tessellation
  SOURCES
    src/ConstrainedTriangulation.cpp
    src/PatchTessellation.cpp
    src/TriangleDeviation.cpp
    src/TrimSampling.cpp
  PUBLIC patchwork_core
  PRIVATE CGAL::CGAL)
set_target_properties(patchwork_tessellation PROPERTIES AUTOMOC OFF)
