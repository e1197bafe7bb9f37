#pragma once
// Patches and meshes: select, rename (double-click), show/hide (check box), delete, duplicate.
#include <QDockWidget>

class QListWidget;

namespace editor {
class Document;
class Editor;
} // namespace editor

namespace ui {

class SceneDock : public QDockWidget {
    Q_OBJECT
public:
    explicit SceneDock(editor::Editor* editor, QWidget* parent = nullptr);
    QListWidget* list() const { return m_list; }

signals:
    void newPatchRequested();

private:
    void rebuild();
    void syncSelection();
    editor::Editor* m_editor;
    editor::Document* m_document;
    QListWidget* m_list;
    bool m_updating = false;
};

} // namespace ui
