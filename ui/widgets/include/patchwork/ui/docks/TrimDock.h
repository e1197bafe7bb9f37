#pragma once
// The current patch's trim loops: kind, curves and orientation of each; delete one; add a round
// or rectangular hole given in (u, v) or drawn on the surface. Every change goes through the Editor: one undo step.
#include "patchwork/core/Trim.h"

#include <QDockWidget>

class QListWidget;
class QPushButton;

namespace editor {
class Document;
class Editor;
} // namespace editor

namespace ui {

class TrimDock : public QDockWidget {
    Q_OBJECT
public:
    explicit TrimDock(editor::Editor* editor, QWidget* parent = nullptr);
    QListWidget* loopList() const { return m_loops; }
    void deleteSelectedLoop();
    void askForRoundHole();
    void askForRectangularHole();

signals:
    // The user wants to draw a hole on the surface in the viewport (round or rectangular).
    void drawHoleRequested(bool round);

private:
    void refresh();
    editor::Editor* m_editor;
    editor::Document* m_document;
    QListWidget* m_loops;
    QPushButton* m_delete;
    QPushButton* m_round;
    QPushButton* m_rectangle;
    QPushButton* m_drawRound;
    QPushButton* m_drawRectangle;
};

// One line describing a loop, as the dock lists it ("2. Hole, 1 curve, degree 2 rational,
// clockwise").
QString describeTrimLoop(int index, const core::TrimLoop& loop);

} // namespace ui
