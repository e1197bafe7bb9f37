#pragma once
// The modelling commands of the editor window: Create > primitives, Edit > Transform and
// Duplicate, and the Surface menu (split, join, reverse, swap, refine, rebuild). Each asks what
// it needs in a dialog on the window, then hands the edit to the Editor (one undo step or a
// refusal in the status bar).
#include "patchwork/ui/dialogs/PrimitiveDialog.h"

#include "patchwork/editor/Editor.h"

#include "patchwork/core/Scene.h"

#include <QObject>

class QMenu;
class QWidget;

namespace editor {
class Document;
class Editor;
} // namespace editor

namespace ui {

class ViewLayout;

class ModelingController : public QObject {
    Q_OBJECT
public:
    ModelingController(editor::Editor* editor, ViewLayout* views, QWidget* window);

    void populate(QMenu* edit, QMenu* create, QMenu* surface);

    void createPrimitive(PrimitiveDialog::Kind kind);
    // Surface > From Curves: the tool on Document::selectedCurves (in the order picked).
    void surfaceFromCurves(editor::Editor::SurfaceTool tool);
    void transform();
    void split();
    void joinWithNeighbour();
    void refine();
    void rebuild();
    // The patches whose edges meet the current one's (what Join offers).
    std::vector<core::ObjectId> joinCandidates() const;

signals:
    void message(const QString& text, int timeout);

private:
    editor::Editor* m_editor;
    editor::Document* m_document;
    ViewLayout* m_views;
    QWidget* m_window;
};

} // namespace ui
