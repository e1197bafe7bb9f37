#include "patchwork/ui/docks/HistoryDock.h"

#include "patchwork/editor/Document.h"
#include "patchwork/editor/HistoryModel.h"

#include <QListView>

namespace ui {

HistoryDock::HistoryDock(editor::Document* document, QWidget* parent)
    : QDockWidget(tr("History"), parent), m_document(document) {
    setObjectName("HistoryDock");
    m_list = new QListView(this);
    m_list->setModel(document->historyModel());
    m_list->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_list->setToolTip(tr("Every edit since the file was opened; click one to return to it"));
    setWidget(m_list);
    connect(m_list, &QListView::clicked, this, [this](const QModelIndex& index) {
        if (!m_updating)
            m_document->goToHistoryStep(index.row());
    });
    connect(document->historyModel(), &QAbstractItemModel::modelReset, this,
            &HistoryDock::showCurrent);
    showCurrent();
}

void HistoryDock::showCurrent() {
    m_updating = true;
    const editor::HistoryModel* model = m_document->historyModel();
    m_list->setCurrentIndex(m_list->model()->index(model->currentRow(), 0));
    m_updating = false;
}

} // namespace ui
