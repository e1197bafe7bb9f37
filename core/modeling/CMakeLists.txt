# modeling: building surfaces: exact primitives (rational NURBS by revolution) and the surface
# tools (extrude, revolve, ruled, loft, Coons) on curves in space. GLM and core only.
patchwork_add_library(modeling
  SOURCES
    src/Arcs.cpp
    src/Coons.cpp
    src/MatchEdge.cpp
    src/PatchOperations.cpp
    src/Primitives.cpp
    src/Rebuild.cpp
    src/Revolve.cpp
    src/SurfaceTools.cpp
    src/Sweep.cpp
    src/Transform.cpp
  PUBLIC patchwork_core)
set_target_properties(patchwork_modeling PROPERTIES AUTOMOC OFF)
