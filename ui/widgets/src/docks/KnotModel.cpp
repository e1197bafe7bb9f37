#include "patchwork/ui/docks/KnotModel.h"

#include "patchwork/editor/Editor.h"

#include <cmath>

namespace ui {

KnotModel::KnotModel(editor::Editor* editor, core::ParamDir direction, QObject* parent)
    : QAbstractTableModel(parent), m_editor(editor), m_document(editor->document()), m_dir(direction) {
    connect(m_document, &editor::Document::selectionChanged, this, &KnotModel::refresh);
    connect(m_document, &editor::Document::structureChanged, this, &KnotModel::refresh);
    connect(m_document, &editor::Document::sceneReset, this, &KnotModel::refresh);
    auto changed = [this](core::ObjectId id) {
        if (id == m_patch)
            refresh();
    };
    connect(m_document, &editor::Document::patchChanged, this, changed);
    connect(m_document, &editor::Document::curveChanged, this, changed);
    refresh();
}

void KnotModel::refresh() {
    // The current patch's knots in this direction; a current curve's in the u table only.
    const auto* p = m_document->patch(m_document->currentPatch());
    const auto* c = p || m_dir != core::ParamDir::U ? nullptr : m_document->curve(m_document->currentCurve());
    std::vector<double> knots = p ? p->surface.knots(m_dir) : c ? c->curve.knots() : std::vector<double>{};
    const core::ObjectId id = p ? p->id : c ? c->id : 0;
    if (id == m_patch && knots == m_knots)
        return;
    beginResetModel();
    m_patch = id;
    m_knots = std::move(knots);
    endResetModel();
}

int KnotModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : int(m_knots.size());
}
int KnotModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant KnotModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= int(m_knots.size()))
        return {};
    if (role == Qt::TextAlignmentRole)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    const double t = m_knots[index.row()];
    switch (index.column()) {
    case Index:
        return index.row();
    case Value:
        return role == Qt::EditRole ? QString::number(t, 'g', 17) : QString::number(t, 'g', 6);
    case Multiplicity:
        return core::multiplicity(m_knots, t);
    }
    return {};
}

QVariant KnotModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (role != Qt::DisplayRole || orientation != Qt::Horizontal)
        return {};
    switch (section) {
    case Index:
        return tr("#");
    case Value:
        return tr("value");
    case Multiplicity:
        return tr("mult.");
    }
    return {};
}

Qt::ItemFlags KnotModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.column() == Value)
        f |= Qt::ItemIsEditable;
    return f;
}

bool KnotModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    const auto* p = m_document->patch(m_patch);
    const auto* c = m_document->curve(m_patch);
    if ((!p && !c) || role != Qt::EditRole || index.column() != Value)
        return false;
    const QString axis = QChar(core::name(m_dir));
    bool ok = false;
    const double t = value.toString().trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(t)) {
        m_document->refuse(tr("Refused: '%1' is not a number (knot %2[%3])")
                               .arg(value.toString(), axis)
                               .arg(index.row()));
        return false;
    }
    if (c)
        return m_editor->setCurveKnot(m_patch, index.row(), t).ok();
    return m_editor->setKnot(m_patch, m_dir, index.row(), t).ok();
}

} // namespace ui
