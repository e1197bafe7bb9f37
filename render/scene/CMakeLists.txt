# render/scene: the Embree scene. Patch pieces as user geometry (the callbacks run intersect's
# searches), triangles of the tessellated method and of meshes, single rays and packets.
patchwork_add_library(render_scene HEADERS_IN render
  SOURCES
    src/EmbreeCallbacks.cpp
    src/RenderScene.cpp
    src/SceneQueries.cpp
  PUBLIC patchwork_render_intersect
  PRIVATE patchwork_tessellation embree)
set_target_properties(patchwork_render_scene PROPERTIES AUTOMOC OFF)
