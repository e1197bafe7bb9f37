#pragma once
// The current patch's control points; table and viewport selection follow each other.
#include <QDockWidget>

class QTableView;

namespace editor {
class Document;
class Editor;
} // namespace editor

namespace ui {

class ControlPointModel;

class ControlPointDock : public QDockWidget {
    Q_OBJECT
public:
    explicit ControlPointDock(editor::Editor* editor, QWidget* parent = nullptr);
    QTableView* table() const { return m_table; }
    ControlPointModel* model() const { return m_model; }

private:
    editor::Document* m_document;
    ControlPointModel* m_model;
    QTableView* m_table;
    bool m_updating = false;
};

} // namespace ui
