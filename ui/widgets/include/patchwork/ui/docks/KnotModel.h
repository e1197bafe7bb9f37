#pragma once
// One knot vector of the current patch: index, value, multiplicity. Editing a value replaces
// the knot vector when the result is valid; otherwise the edit is refused with the reason.
#include "patchwork/editor/Document.h"

namespace editor {
class Editor;
}

#include <QAbstractTableModel>

namespace ui {

class KnotModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Index, Value, Multiplicity, ColumnCount };
    KnotModel(editor::Editor* editor, core::ParamDir direction, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

private:
    void refresh();
    editor::Editor* m_editor;
    editor::Document* m_document;
    core::ParamDir m_dir;
    core::ObjectId m_patch = 0;
    std::vector<double> m_knots;
};

} // namespace ui
