#pragma once
// Continuity across the edges patches share: every pair the analysis finds, with its gap,
// crease angle, curvature jump and class, coloured as the views colour the edges. Selecting a
// row makes its first patch current and highlights the edge; Match makes that patch's edge G0,
// G1 or G2 with the other (one undo step) and says what it reached.
#include "patchwork/ui/Overlays.h"

#include "patchwork/core/Continuity.h"

#include <QDockWidget>
#include <QTimer>

class QComboBox;
class QLabel;
class QTableWidget;

namespace editor {
class Document;
class Editor;
} // namespace editor

namespace ui {

class AnalysisDock : public QDockWidget {
    Q_OBJECT
public:
    AnalysisDock(editor::Editor* editor, QWidget* parent = nullptr);

    // The edges as measured last (patch indices into the document's scene).
    const std::vector<core::EdgeContinuity>& edges() const { return m_edges; }
    QTableWidget* table() const { return m_table; }
    void measureNow();
    // Match the selected row's first patch to its second at G`level`.
    void matchSelected(int level);

signals:
    // What the views draw: every measured edge, the selected one highlighted.
    void edgesChanged(const std::vector<ContinuityEdgeMark>& marks);

private:
    void publish();

    editor::Editor* m_editor;
    editor::Document* m_document;
    QTableWidget* m_table;
    QComboBox* m_level;
    QLabel* m_summary;
    QTimer m_remeasure; // edits in a burst measure once
    std::vector<core::EdgeContinuity> m_edges;
    std::vector<core::ObjectId> m_ids; // the patch ids behind m_edges' indices
};

} // namespace ui
