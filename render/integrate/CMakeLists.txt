# render/integrate: light along the rays a scene answers. Shading, the film, tiles and passes,
# the blocking and progressive (QThreadPool) renderers, frames cut into crops.
patchwork_add_library(render_integrate HEADERS_IN render
  SOURCES
    src/BlockingRender.cpp
    src/FrameSplit.cpp
    src/ProgressiveRenderer.cpp
    src/Shading.cpp
    src/TileRenderer.cpp
    src/TileSchedule.cpp
  PUBLIC patchwork_render_scene patchwork_io Qt6::Core)
