#include "patchwork/editor/HistoryModel.h"

#include <QFont>
#include <QUndoStack>

namespace editor {

HistoryModel::HistoryModel(const QUndoStack* stack, QObject* parent)
    : QAbstractListModel(parent), m_stack(stack) {
    // Steps are pushed, merged, undone and dropped in ways a diff would not follow: reset.
    auto reset = [this] {
        beginResetModel();
        endResetModel();
    };
    connect(stack, &QUndoStack::indexChanged, this, reset);
    connect(stack, &QUndoStack::cleanChanged, this, reset);
}

int HistoryModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : m_stack->count() + 1;
}

QVariant HistoryModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() > m_stack->count())
        return {};
    const int row = index.row();
    if (role == Qt::DisplayRole) {
        QString text = row == 0 ? tr("<opened>") : m_stack->text(row - 1);
        if (row == m_stack->cleanIndex())
            text += tr("  (saved)");
        return text;
    }
    if (role == Qt::FontRole && row == currentRow()) {
        QFont bold;
        bold.setBold(true);
        return bold;
    }
    return {};
}

int HistoryModel::currentRow() const {
    return m_stack->index();
}

} // namespace editor
