# render/intersect: a ray against a patch, exactly. Patch pieces with their normal cones and
# fans, Newton on the net seen along the ray, root counts by winding, exits, the SIMD packet
# search (Google Highway), Bezier clipping and the independent reference intersector. No
# Embree: the scene room hands pieces to these searches.
patchwork_add_library(render_intersect HEADERS_IN render
  SOURCES
    src/BezierBatch.cpp
    src/BezierClip.cpp
    src/NewtonIntersector.cpp
    src/NewtonKernel.cpp
    src/NormalCones.cpp
    src/PacketKernels.cpp
    src/PacketNewton.cpp
    src/PatchPieces.cpp
    src/PieceExits.cpp
    src/RootCount.cpp
    src/RefinementArena.cpp
    src/ReferenceIntersector.cpp
    src/ReferenceSearch.cpp
    src/WindingKernel.cpp
  PUBLIC patchwork_render_settings
  PRIVATE hwy::hwy)
set_target_properties(patchwork_render_intersect PROPERTIES AUTOMOC OFF)
# Highway's per-target re-inclusion (foreach_target.h) wants a file of its own, also in CI's
# unity builds.
set_source_files_properties(src/BezierBatch.cpp src/NewtonKernel.cpp src/PacketKernels.cpp
  src/WindingKernel.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
