# ui: the Qt Widgets editor: viewport, docks, render window, dialogs. Widgets call the editor
# library for every change and read its Document.
patchwork_add_library(ui
  SOURCES
    src/CompareDialog.cpp
    src/ControlPointModel.cpp
    src/ControlPointDock.cpp
    src/DockHelpers.cpp
    src/HistoryDock.cpp
    src/KnotDock.cpp
    src/PropertiesDock.cpp
    src/SceneDock.cpp
    src/ExportMeshDialog.cpp
    src/FileController.cpp
    src/KnotModel.cpp
    src/MainWindow.cpp
    src/NewPatchDialog.cpp
    src/RenderWindow.cpp
    src/Viewport.cpp
  PUBLIC patchwork_editor Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent)
