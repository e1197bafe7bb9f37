# ui/widgets: the Qt Widgets editor, in rooms (docs/architecture.md): views (the viewport, its GL
# renderer, overlays, display meshes, gizmo, layout), tools (the viewport's interaction modes),
# docks, dialogs, windows (main and render), controllers (menus that drive dialogs and files),
# common (small helpers). Widgets call the document library for every change and read its
# Document.
patchwork_add_library(ui
  SOURCES
    src/common/WidgetHelpers.cpp
    src/controllers/FileController.cpp
    src/controllers/ModelingController.cpp
    src/dialogs/CompareDialog.cpp
    src/dialogs/ExportMeshDialog.cpp
    src/dialogs/NewPatchDialog.cpp
    src/dialogs/PatchOperationDialogs.cpp
    src/dialogs/PrimitiveDialog.cpp
    src/dialogs/TransformDialog.cpp
    src/docks/AnalysisDock.cpp
    src/docks/ControlPointDock.cpp
    src/docks/ControlPointModel.cpp
    src/docks/HistoryDock.cpp
    src/docks/KnotDock.cpp
    src/docks/KnotModel.cpp
    src/docks/PropertiesDock.cpp
    src/docks/SceneDock.cpp
    src/docks/TrimDock.cpp
    src/tools/CurveTool.cpp
    src/tools/GizmoTool.cpp
    src/tools/HoleTool.cpp
    src/tools/NavigationTool.cpp
    src/tools/PointDrag.cpp
    src/tools/RubberBandTool.cpp
    src/tools/SelectTool.cpp
    src/tools/ToolChain.cpp
    src/tools/TypedNumber.cpp
    src/tools/ViewportTool.cpp
    src/views/AnalysisShading.cpp
    src/views/DisplayMeshCache.cpp
    src/views/DragController.cpp
    src/views/Gizmo.cpp
    src/views/Overlays.cpp
    src/views/ViewLayout.cpp
    src/views/Viewport.cpp
    src/views/ViewportRenderer.cpp
    src/windows/ImageView.cpp
    src/windows/MainWindow.cpp
    src/windows/MainWindowViewMenu.cpp
    src/windows/RenderWindow.cpp
    src/windows/RenderWindowAnalysis.cpp
    src/windows/RenderSizeBox.cpp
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
