#pragma once
// Continuity across the edges patches share: every pair the analysis finds, with its gap,
// crease angle, curvature jump and class, coloured as the views colour the edges. Selecting a
// row makes its first patch current and highlights the edge; Match makes that patch's edge G0,
// G1 or G2 with the other (one undo step) and says what it reached. The measuring runs off
// the UI thread on a copy of the surfaces (a large model takes seconds); a newer edit cancels
// a run still going.
#include "patchwork/ui/views/Overlays.h"

#include "patchwork/core/Continuity.h"

#include <QDockWidget>
#include <QTimer>

#include <atomic>
#include <memory>

class QComboBox;
class QLabel;
class QTableWidget;
template <typename T>
class QFutureWatcher;

namespace editor {
class Document;
class Editor;
} // namespace editor

namespace ui {

class AnalysisDock : public QDockWidget {
    Q_OBJECT
public:
    AnalysisDock(editor::Editor* editor, QWidget* parent = nullptr);
    ~AnalysisDock() override;

    // The edges as measured last (patch indices into the document's scene).
    const std::vector<core::EdgeContinuity>& edges() const { return m_edges; }
    QTableWidget* table() const { return m_table; }
    // Starts measuring the document as it is now (the list changes when it is done: measured).
    void measureNow();
    bool measuring() const;
    // Match the selected row's first patch to its second at G`level`.
    void matchSelected(int level);

signals:
    // What the views draw: every measured edge, the selected one highlighted.
    void edgesChanged(const std::vector<ContinuityEdgeMark>& marks);
    // A measurement finished and the list shows it.
    void measured();

private:
    struct Measurement; // what a run measured, and of which patches
    void showMeasurement(const Measurement& m);
    // Stops the run going, if any; nothing it delivers is shown.
    void giveUpRun();
    void publish();

    editor::Editor* m_editor;
    editor::Document* m_document;
    QTableWidget* m_table;
    QComboBox* m_level;
    QLabel* m_summary;
    QTimer m_remeasure; // edits in a burst measure once
    std::vector<core::EdgeContinuity> m_edges;
    std::vector<core::ObjectId> m_ids; // the patch ids behind m_edges' indices
    QFutureWatcher<std::shared_ptr<const Measurement>>* m_watcher;
    std::shared_ptr<std::atomic<bool>> m_cancel; // the running measurement's
    int m_generation = 0; // the one run whose result may show: bumped at each start and give-up
    QString m_note; // what Match reached, shown once the list is measured again
    bool m_shown = false; // on screen (not closed, not behind another dock's tab)
};

} // namespace ui
