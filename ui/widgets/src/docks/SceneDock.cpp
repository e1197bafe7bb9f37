#include "patchwork/ui/docks/SceneDock.h"

#include "common/WidgetHelpers.h"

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

namespace {
// Items of the scene list carry the object id, whether it is a patch, and whether a curve.
constexpr int kIdRole = Qt::UserRole;
constexpr int kIsPatchRole = Qt::UserRole + 1;
constexpr int kIsCurveRole = Qt::UserRole + 2;
} // namespace


SceneDock::SceneDock(editor::Editor* editor, QWidget* parent)
    : QDockWidget(tr("Scene"), parent), m_editor(editor), m_document(editor->document()) {
    setObjectName("SceneDock");
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body);
    layout->setContentsMargins(2, 2, 2, 2);
    m_list = new QListWidget(body);
    m_list->setToolTip(tr("Patches, meshes and curves. Check to show, double-click to rename; "
                          "Ctrl-click picks several curves for a surface tool, in order."));
    m_list->setSelectionMode(QAbstractItemView::ExtendedSelection);
    layout->addWidget(m_list);
    auto* buttons = new QHBoxLayout;
    auto* add = new QPushButton(tr("New…"), body);
    add->setToolTip(tr("Add a flat patch at the view centre"));
    auto* duplicate = new QPushButton(tr("Duplicate"), body);
    duplicate->setToolTip(tr("Copy the selected patch"));
    auto* remove = new QPushButton(tr("Delete"), body);
    remove->setToolTip(tr("Delete the selected patch (Delete)"));
    buttons->addWidget(add);
    buttons->addWidget(duplicate);
    buttons->addWidget(remove);
    layout->addLayout(buttons);
    setWidget(body);

    connect(add, &QPushButton::clicked, this, &SceneDock::newPatchRequested);
    connect(duplicate, &QPushButton::clicked, this, [this] {
        (void)m_editor->duplicatePatch(m_document->currentPatch());
    });
    connect(remove, &QPushButton::clicked, this, [this] {
        if (!m_document->currentPatch() && m_document->currentCurve())
            (void)m_editor->removeCurve(m_document->currentCurve());
        else
            (void)m_editor->removePatch(m_document->currentPatch());
    });
    connect(m_list, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        if (m_updating)
            return;
        const auto id = item->data(kIdRole).value<core::ObjectId>();
        m_document->setVisible(id, item->checkState() == Qt::Checked);
        if (item->data(kIsPatchRole).toBool()) {
            const QString name = item->text().trimmed();
            const auto* p = m_document->patch(id);
            if (p && name != QString::fromStdString(p->name) &&
                !m_editor->renamePatch(id, name))
                rebuild(); // refused (an empty name): put the old one back
        }
    });
    connect(m_list, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
        if (m_updating || !item || !item->data(kIsPatchRole).toBool())
            return;
        m_document->setCurrentPatch(item->data(kIdRole).value<core::ObjectId>());
    });
    // Curves picked in the list, in the order they were picked (loft and Coons care).
    connect(m_list, &QListWidget::itemSelectionChanged, this, [this] {
        if (m_updating)
            return;
        std::vector<core::ObjectId> picked = m_document->selectedCurves();
        std::vector<core::ObjectId> now;
        for (QListWidgetItem* item : m_list->selectedItems())
            if (item->data(kIsCurveRole).toBool())
                now.push_back(item->data(kIdRole).value<core::ObjectId>());
        std::erase_if(picked, [&](core::ObjectId id) {
            return std::find(now.begin(), now.end(), id) == now.end();
        });
        for (core::ObjectId id : now)
            if (std::find(picked.begin(), picked.end(), id) == picked.end())
                picked.push_back(id);
        if (!picked.empty())
            m_document->setSelectedCurves(picked);
    });
    connect(m_document, &editor::Document::structureChanged, this, &SceneDock::rebuild);
    connect(m_document, &editor::Document::sceneReset, this, &SceneDock::rebuild);
    connect(m_document, &editor::Document::selectionChanged, this, &SceneDock::syncSelection);
    rebuild();
}

void SceneDock::rebuild() {
    m_updating = true;
    m_list->clear();
    for (const auto& p : m_document->scene().patches) {
        auto* item = new QListWidgetItem(QString::fromStdString(p.name), m_list);
        item->setData(kIdRole, QVariant::fromValue(p.id));
        item->setData(kIsPatchRole, true);
        item->setFlags(item->flags() | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
        item->setCheckState(m_document->isVisible(p.id) ? Qt::Checked : Qt::Unchecked);
        item->setToolTip(tr("Patch, degree %1 x %2, %3 x %4 control points")
                             .arg(p.surface.degree(core::ParamDir::U))
                             .arg(p.surface.degree(core::ParamDir::V))
                             .arg(p.surface.count(core::ParamDir::U))
                             .arg(p.surface.count(core::ParamDir::V)));
    }
    for (const auto& m : m_document->scene().meshes) {
        auto* item = new QListWidgetItem(QString::fromStdString(m.name), m_list);
        item->setData(kIdRole, QVariant::fromValue(m.id));
        item->setData(kIsPatchRole, false);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(m_document->isVisible(m.id) ? Qt::Checked : Qt::Unchecked);
        item->setForeground(QColor(150, 150, 160));
        item->setToolTip(tr("Mesh, %n face(s)", nullptr, int(m.mesh.faceSizes.size())));
    }
    for (const auto& c : m_document->scene().curves) {
        auto* item = new QListWidgetItem(QString::fromStdString(c.name), m_list);
        item->setData(kIdRole, QVariant::fromValue(c.id));
        item->setData(kIsPatchRole, false);
        item->setData(kIsCurveRole, true);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(m_document->isVisible(c.id) ? Qt::Checked : Qt::Unchecked);
        item->setForeground(QColor(200, 200, 230));
        item->setToolTip(tr("Curve, degree %1, %2 control points")
                             .arg(c.curve.degree())
                             .arg(c.curve.points().size()));
    }
    m_updating = false;
    syncSelection();
}

void SceneDock::syncSelection() {
    m_updating = true;
    for (int r = 0; r < m_list->count(); ++r) {
        auto* item = m_list->item(r);
        const auto id = item->data(kIdRole).value<core::ObjectId>();
        if (item->data(kIsPatchRole).toBool()) {
            if (id == m_document->currentPatch())
                m_list->setCurrentItem(item);
            item->setSelected(id == m_document->currentPatch());
        }
        if (item->data(kIsCurveRole).toBool()) {
            const auto& picked = m_document->selectedCurves();
            item->setSelected(std::find(picked.begin(), picked.end(), id) != picked.end());
        }
    }
    m_updating = false;
}

} // namespace ui
