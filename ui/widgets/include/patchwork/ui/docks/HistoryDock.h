#pragma once
// Every undo step of the document; clicking one goes back (or forward) to it.
#include <QDockWidget>

class QListView;

namespace editor {
class Document;
}

namespace ui {

class HistoryDock : public QDockWidget {
    Q_OBJECT
public:
    explicit HistoryDock(editor::Document* document, QWidget* parent = nullptr);
    QListView* list() const { return m_list; }

private:
    void showCurrent();
    editor::Document* m_document;
    QListView* m_list;
    bool m_updating = false;
};

} // namespace ui
