# render: the ray tracer, in rooms that are libraries of their own, each seeing only the rooms
# below it (docs/architecture.md):
#   settings <- intersect <- scene <- integrate <- analysis <- compare
# Every room keeps patchwork/render/ as its include path; patchwork_render is all of them.
add_subdirectory(settings)
add_subdirectory(intersect)
add_subdirectory(scene)
add_subdirectory(integrate)
add_subdirectory(analysis)
add_subdirectory(compare)
add_library(patchwork_render INTERFACE)
target_link_libraries(patchwork_render INTERFACE patchwork_render_compare)
