#pragma once
// Both knot vectors of the current patch, with exact knot insertion and presets.
#include "patchwork/core/KnotVector.h"

#include <QDockWidget>

class QDoubleSpinBox;
class QPushButton;
class QTableView;

namespace editor {
class Document;
class Editor;
} // namespace editor

namespace ui {

class KnotDock : public QDockWidget {
    Q_OBJECT
public:
    explicit KnotDock(editor::Editor* editor, QWidget* parent = nullptr);
    QTableView* table(core::ParamDir dir) const { return m_tables[core::index(dir)]; }
    QDoubleSpinBox* insertValue(core::ParamDir dir) const { return m_values[core::index(dir)]; }
    QPushButton* insertButton(core::ParamDir dir) const { return m_insert[core::index(dir)]; }

    // The actions behind the buttons (refusals reach the status bar through the editor).
    void insertKnot(core::ParamDir dir, double value);
    void applyPreset(core::ParamDir dir, bool clamped);

private:
    editor::Editor* m_editor;
    editor::Document* m_document;
    QTableView* m_tables[2];
    QDoubleSpinBox* m_values[2];
    QPushButton* m_insert[2];
};

} // namespace ui
