#pragma once
// The undo stack as a read-only list for a history view: row 0 is the state at load, row k
// the state after step k; the current state is the one reported by currentRow(). Views move
// through history with Document::goToHistoryStep, never by touching the stack.
#include <QAbstractListModel>

class QUndoStack;

namespace editor {

class HistoryModel : public QAbstractListModel {
    Q_OBJECT
public:
    explicit HistoryModel(const QUndoStack* stack, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    int currentRow() const;

private:
    const QUndoStack* m_stack;
};

} // namespace editor
