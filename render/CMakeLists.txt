# render: ray tracing on Embree (direct Newton intersection and tessellation), shading, tiles,
# image output. Qt Core only (QThreadPool); no widgets, no GL.
find_package(embree 3 CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
# Debian's OpenImageIO target lists /usr/include/opencv4, absent without OpenCV: drop it.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    list(FILTER dirs EXCLUDE REGEX "opencv4")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
  endif()
endforeach()

add_library(patchwork_render STATIC
  BlockingRender.cpp
  ImageOutput.cpp
  Lighting.cpp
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
  PRIVATE embree OpenImageIO::OpenImageIO patchwork_warnings)
