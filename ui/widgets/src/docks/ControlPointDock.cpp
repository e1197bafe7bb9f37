#include "patchwork/ui/docks/ControlPointDock.h"

#include "common/WidgetHelpers.h"
#include "patchwork/ui/docks/ControlPointModel.h"

#include "patchwork/editor/Editor.h"

#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QItemSelectionModel>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ui {


ControlPointDock::ControlPointDock(editor::Editor* editor, QWidget* parent)
    : QDockWidget(tr("Control points"), parent), m_document(editor->document()) {
    setObjectName("ControlPointDock");
    m_model = new ControlPointModel(editor, this);
    m_table = makeTable(m_model, this);
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_table->setObjectName("ControlPointTable");
    m_table->setToolTip(tr("Control points of the current patch or curve. Edit x, y, z or w to move one."));
    setWidget(m_table);
    // Table selection -> document selection.
    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
        if (m_updating)
            return;
        std::vector<editor::ControlPointRef> points;
        for (const QModelIndex& row : m_table->selectionModel()->selectedRows())
            points.push_back(m_model->pointAt(row.row()));
        m_updating = true;
        m_document->setSelectedPoints(points);
        m_updating = false;
    });
    // editor::Document selection -> table selection.
    auto sync = [this] {
        if (m_updating)
            return;
        m_updating = true;
        QItemSelection selection;
        for (const auto& ref : m_document->selectedPoints()) {
            const int row = m_model->rowOf(ref);
            if (row >= 0)
                selection.select(m_model->index(row, 0),
                                 m_model->index(row, ControlPointModel::ColumnCount - 1));
        }
        m_table->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect);
        if (!selection.isEmpty())
            m_table->scrollTo(selection.indexes().first());
        m_updating = false;
    };
    connect(m_document, &editor::Document::selectionChanged, this, sync);
    connect(m_model, &QAbstractItemModel::modelReset, this, sync);
}

} // namespace ui
