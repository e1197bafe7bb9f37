# render: ray tracing on Embree (direct Newton intersection and tessellation), shading, tiles,
# image output. Qt Core only (QThreadPool); no widgets, no GL.
add_library(patchwork_render STATIC
  BlockingRender.cpp
  Comparison.cpp
  FileOutput.cpp
  HoleCount.cpp
  ImageOutput.cpp
  Lighting.cpp
  MeshExport.cpp
  NewtonIntersector.cpp
  PatchPieces.cpp
  ProgressiveRenderer.cpp
  RenderScene.cpp
  RenderSettings.cpp
  Shading.cpp
  TileRenderer.cpp
  TileSchedule.cpp
)
target_link_libraries(patchwork_render
  PUBLIC patchwork_core Qt6::Core
  PRIVATE embree OpenImageIO::OpenImageIO OpenMeshCore patchwork_warnings)
