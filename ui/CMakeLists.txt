# ui: the Qt Widgets editor: viewport, docks, render window, dialogs. Widgets call the editor
# library for every change and read its Document.
patchwork_add_library(ui
  SOURCES
    src/CompareDialog.cpp
    src/ControlPointModel.cpp
    src/ControlPointDock.cpp
    src/DisplayMeshCache.cpp
    src/DockHelpers.cpp
    src/DragController.cpp
    src/HistoryDock.cpp
    src/KnotDock.cpp
    src/PropertiesDock.cpp
    src/SceneDock.cpp
    src/TrimDock.cpp
    src/ExportMeshDialog.cpp
    src/FileController.cpp
    src/KnotModel.cpp
    src/MainWindow.cpp
    src/NewPatchDialog.cpp
    src/Overlays.cpp
    src/RenderWindow.cpp
    src/Viewport.cpp
    src/ViewportRenderer.cpp
    src/ViewportHoleTool.cpp
    src/ViewportCurveTool.cpp
    src/ViewLayout.cpp
    src/TransformDialog.cpp
    src/PrimitiveDialog.cpp
    src/PatchOperationDialogs.cpp
    src/ModelingController.cpp
    src/Gizmo.cpp
    src/AnalysisDock.cpp
  PUBLIC patchwork_editor Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent)
# Shaders and the icon, compiled in.
qt_add_resources(patchwork_ui "patchwork_resources"
  PREFIX "/"
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES
    ${PROJECT_SOURCE_DIR}/resources/shaders/surface.vert
    ${PROJECT_SOURCE_DIR}/resources/shaders/surface.frag
    ${PROJECT_SOURCE_DIR}/resources/shaders/lines.vert
    ${PROJECT_SOURCE_DIR}/resources/shaders/lines.frag
    ${PROJECT_SOURCE_DIR}/resources/icons/patchwork-256.png)
