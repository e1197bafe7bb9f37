#include "patchwork/editor/MoveControlPointsCommand.h"

#include <QCoreApplication>

#include <map>

namespace editor {

MoveControlPointsCommand::MoveControlPointsCommand(Document* document,
                                                   std::vector<ControlPointRef> points,
                                                   std::vector<glm::dvec3> before,
                                                   std::vector<glm::dvec3> after, int dragId)
    : m_document(document), m_points(std::move(points)), m_before(std::move(before)),
      m_after(std::move(after)), m_dragId(dragId) {
    const auto* p = m_points.empty() ? nullptr : document->patch(m_points.front().patch);
    const auto* c = m_points.empty() ? nullptr : document->curve(m_points.front().patch);
    const QString name = QString::fromStdString(p ? p->name : c ? c->name : std::string());
    setText(m_points.size() == 1 && c
                ? QCoreApplication::translate("Commands", "Move point %1 of %2")
                      .arg(m_points[0].i)
                      .arg(name)
            : m_points.size() == 1
                ? QCoreApplication::translate("Commands", "Move point (%1, %2) of %3")
                      .arg(m_points[0].i)
                      .arg(m_points[0].j)
                      .arg(name)
                : QCoreApplication::translate("Commands", "Move %1 points").arg(m_points.size()));
}

void MoveControlPointsCommand::apply(const std::vector<glm::dvec3>& positions) {
    // One document call per patch, so each patch is re-tessellated once.
    std::map<core::ObjectId, std::pair<std::vector<std::pair<int, int>>, std::vector<glm::dvec3>>>
        byPatch;
    for (size_t k = 0; k < m_points.size(); ++k) {
        auto& entry = byPatch[m_points[k].patch];
        entry.first.emplace_back(m_points[k].i, m_points[k].j);
        entry.second.push_back(positions[k]);
    }
    for (const auto& [patch, entry] : byPatch)
        m_document->setControlPoints(patch, entry.first, entry.second);
}

bool MoveControlPointsCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const MoveControlPointsCommand*>(other);
    if (m_dragId < 0 || o->m_dragId != m_dragId || o->m_points != m_points)
        return false;
    m_after = o->m_after;
    return true;
}

} // namespace editor
