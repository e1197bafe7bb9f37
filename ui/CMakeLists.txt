# ui: the Qt Widgets editor (document, undo commands, viewport, docks, render window).
add_library(patchwork_ui STATIC
  CameraControl.cpp
  CompareDialog.cpp
  ControlPointModel.cpp
  Docks.cpp
  Document.cpp
  ExportMeshDialog.cpp
  KnotModel.cpp
  MainWindow.cpp
  NewPatchDialog.cpp
  Picking.cpp
  Recovery.cpp
  RenderWindow.cpp
  Viewport.cpp
  commands/MoveControlPointsCommand.cpp
  commands/SetSurfaceCommand.cpp
)
target_link_libraries(patchwork_ui
  PUBLIC patchwork_render Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent
  PRIVATE patchwork_warnings)
