# editor: the open document and every edit on it (undo commands, the Editor service), crash
# recovery, picking and camera navigation. Qt Core/Gui (QUndoStack), no widgets, no GL: all
# of it is tested without a window.
patchwork_add_library(editor
  SOURCES
    src/CameraControl.cpp
    src/Document.cpp
    src/Editor.cpp
    src/HistoryModel.cpp
    src/MoveControlPointsCommand.cpp
    src/PatchEditCommand.cpp
    src/PatchOperations.cpp
    src/CurveEdits.cpp
    src/Picking.cpp
    src/Recovery.cpp
    src/SetSurfaceCommand.cpp
    src/TrimEdits.cpp
  PUBLIC patchwork_render patchwork_modeling Qt6::Gui)
