# render/settings: what the user chooses for a render and every render default, in one place.
patchwork_add_library(render_settings HEADERS_IN render
  SOURCES src/RenderSettings.cpp
  PUBLIC patchwork_core)
set_target_properties(patchwork_render_settings PROPERTIES AUTOMOC OFF)
