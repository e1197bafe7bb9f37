#include "patchwork/ui/docks/ControlPointModel.h"

#include "patchwork/editor/Editor.h"

#include <cmath>

namespace ui {

ControlPointModel::ControlPointModel(editor::Editor* editor, QObject* parent)
    : QAbstractTableModel(parent), m_editor(editor), m_document(editor->document()) {
    connect(m_document, &editor::Document::selectionChanged, this, &ControlPointModel::followCurrentPatch);
    connect(m_document, &editor::Document::structureChanged, this, &ControlPointModel::followCurrentPatch);
    connect(m_document, &editor::Document::sceneReset, this, &ControlPointModel::followCurrentPatch);
    auto changed = [this](core::ObjectId id) {
        if (id != m_patch)
            return;
        const int rows = rowsOf(id);
        if (rows != m_rows) { // the net changed shape (knot insertion, degree elevation)
            beginResetModel();
            m_rows = rows;
            endResetModel();
        } else if (rows > 0) {
            emit dataChanged(index(0, 0), index(rows - 1, ColumnCount - 1));
        }
    };
    connect(m_document, &editor::Document::patchChanged, this, changed);
    connect(m_document, &editor::Document::curveChanged, this, changed);
    followCurrentPatch();
}

int ControlPointModel::rowsOf(core::ObjectId id) const {
    if (const auto* p = m_document->patch(id))
        return p->surface.count(core::ParamDir::U) * p->surface.count(core::ParamDir::V);
    if (const auto* c = m_document->curve(id))
        return int(c->curve.points().size());
    return 0;
}

void ControlPointModel::followCurrentPatch() {
    // The current patch, else the current curve.
    const core::ObjectId id =
        m_document->currentPatch() ? m_document->currentPatch() : m_document->currentCurve();
    const int rows = rowsOf(id);
    if (id == m_patch && rows == m_rows)
        return;
    beginResetModel();
    m_patch = rows > 0 ? id : 0;
    m_rows = rows;
    endResetModel();
}

int ControlPointModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : m_rows;
}
int ControlPointModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

editor::ControlPointRef ControlPointModel::pointAt(int row) const {
    const auto* p = m_document->patch(m_patch);
    const int nu = p ? p->surface.count(core::ParamDir::U) : std::max(1, m_rows);
    return {m_patch, row % nu, row / nu};
}

int ControlPointModel::rowOf(const editor::ControlPointRef& ref) const {
    if (ref.patch != m_patch || m_patch == 0)
        return -1;
    const auto* p = m_document->patch(m_patch);
    return ref.i + ref.j * (p ? p->surface.count(core::ParamDir::U) : 0);
}

QVariant ControlPointModel::data(const QModelIndex& index, int role) const {
    if (m_patch == 0 || !index.isValid())
        return {};
    const editor::ControlPointRef ref = pointAt(index.row());
    const auto at = m_document->pointPosition(ref);
    if (!at)
        return {};
    if (role == Qt::TextAlignmentRole)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    const auto* p = m_document->patch(m_patch);
    const auto* c = m_document->curve(m_patch);
    const glm::dvec3& q = *at;
    const bool edit = role == Qt::EditRole; // full precision for editing, short for reading
    auto number = [&](double v) -> QVariant {
        return edit ? QString::number(v, 'g', 17) : QString::number(v, 'g', 6);
    };
    switch (index.column()) {
    case I:
        return ref.i;
    case J:
        return p ? QVariant(ref.j) : QVariant(QStringLiteral("–")); // a curve has one index
    case X:
        return number(q.x);
    case Y:
        return number(q.y);
    case Z:
        return number(q.z);
    case W:
        return number(p ? p->surface.weight(ref.i, ref.j) : c->curve.weight(size_t(ref.i)));
    }
    return {};
}

QVariant ControlPointModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return section;
    static const char* names[] = {"i", "j", "x", "y", "z", "w"};
    return QString::fromLatin1(names[section]);
}

Qt::ItemFlags ControlPointModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.column() >= X)
        f |= Qt::ItemIsEditable;
    return f;
}

bool ControlPointModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (m_patch == 0 || role != Qt::EditRole || index.column() < X)
        return false;
    bool ok = false;
    const double v = value.toString().trimmed().toDouble(&ok);
    const editor::ControlPointRef ref = pointAt(index.row());
    const QString cell =
        QStringLiteral("%1 of point (%2, %3)")
            .arg(headerData(index.column(), Qt::Horizontal, Qt::DisplayRole).toString())
            .arg(ref.i)
            .arg(ref.j);
    if (!ok || !std::isfinite(v)) {
        m_document->refuse(tr("Refused: '%1' is not a number (%2)").arg(value.toString(), cell));
        return false;
    }
    if (index.column() == W) {
        if (!(v > 0)) {
            m_document->refuse(tr("Refused: weight must be > 0 (%1)").arg(cell));
            return false;
        }
        return m_editor->setWeight(ref, v).ok();
    }
    glm::dvec3 q = *m_document->pointPosition(ref);
    q[index.column() - X] = v;
    return m_editor->setControlPoint(ref, q).ok();
}

} // namespace ui
