#pragma once
// The control net of the document's current patch (or curve: j is then '-') as a table:
// i, j, x, y, z, w. Editing a
// coordinate moves the point (one undo step); text that is not a number is refused.
#include "patchwork/editor/Document.h"

namespace editor {
class Editor;
}

#include <QAbstractTableModel>

namespace ui {

class ControlPointModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { I, J, X, Y, Z, W, ColumnCount };
    explicit ControlPointModel(editor::Editor* editor, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

    core::ObjectId patch() const { return m_patch; }
    editor::ControlPointRef pointAt(int row) const;
    int rowOf(const editor::ControlPointRef& ref) const;

private:
    void followCurrentPatch();
    int rowsOf(core::ObjectId id) const; // control points of a patch or curve
    editor::Editor* m_editor;
    editor::Document* m_document;
    core::ObjectId m_patch = 0;
    int m_rows = 0;
};

} // namespace ui
