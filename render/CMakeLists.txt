# render: the ray tracer. Embree scene (Newton patch pieces, triangles), shading, tiles and
# passes, blocking and progressive renderers, method comparison. Uses core, io and Qt Core
# (QThreadPool); no widgets, no GL.
patchwork_add_library(render
  SOURCES
    src/Analysis.cpp
    src/BezierBatch.cpp
    src/BezierClip.cpp
    src/BlockingRender.cpp
    src/Comparison.cpp
    src/AnalysisComparison.cpp
    src/FrameSplit.cpp
    src/NewtonIntersector.cpp
    src/NormalCones.cpp
    src/PacketKernels.cpp
    src/PacketNewton.cpp
    src/PatchPieces.cpp
    src/PieceExits.cpp
    src/RootCount.cpp
    src/RefinementArena.cpp
    src/ReferenceIntersector.cpp
    src/ProgressiveRenderer.cpp
    src/EmbreeCallbacks.cpp
    src/RenderScene.cpp
    src/RenderSettings.cpp
    src/Shading.cpp
    src/TileRenderer.cpp
    src/TileSchedule.cpp
    src/WindingKernel.cpp
  PUBLIC patchwork_core patchwork_io Qt6::Core
  PRIVATE embree hwy::hwy)
# Highway's per-target re-inclusion (foreach_target.h) wants a file of its own, also in CI's
# unity builds.
set_source_files_properties(src/BezierBatch.cpp src/PacketKernels.cpp src/WindingKernel.cpp
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
