// The viewport's hole tool (Viewport.h, setHoleTool): press on a patch, drag, release.
#include "patchwork/ui/Viewport.h"

#include "patchwork/editor/Editor.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace ui {

void Viewport::setHoleTool(HoleTool tool) {
    m_holeTool = tool;
    setCursor(tool == HoleTool::None ? Qt::ArrowCursor : Qt::CrossCursor);
    if (tool != HoleTool::None)
        emit statusMessage(tool == HoleTool::Round
                               ? tr("Drag on a patch from the hole's centre out (Esc cancels)")
                               : tr("Drag on a patch from corner to corner (Esc cancels)"));
}

bool Viewport::beginHole(const QPointF& position) {
    const auto pick = editor::pickSurface(displayMeshes(), cursorRay(position));
    if (!pick) {
        emit statusMessage(tr("Press on a patch to cut a hole in it"));
        return false;
    }
    m_document->setCurrentPatch(pick->patch);
    m_holePatch = pick->patch;
    m_holeFrom = m_holeTo = {pick->u, pick->v};
    return true;
}

void Viewport::dragHole(const QPointF& position) {
    // Only the patch pressed on: the cursor may pass over others (or through the hole drawn).
    const auto& meshes = displayMeshes();
    if (const auto it = meshes.find(m_holePatch); it != meshes.end())
        if (const auto pick = editor::pickSurface(it->first, it->second, cursorRay(position)))
            m_holeTo = {pick->u, pick->v};
    update();
}

std::vector<core::TrimLoop> Viewport::holePreview() const {
    const auto* p = m_document->patch(m_holePatch);
    if (!p)
        return {};
    std::vector<core::TrimLoop> loops;
    if (m_holeTool == HoleTool::Round) {
        const double radius = glm::length(m_holeTo - m_holeFrom);
        if (radius > 0)
            loops.push_back({core::TrimLoop::Kind::Hole, {core::trimCircle(m_holeFrom, radius, true)}});
    } else {
        const glm::dvec2 lo = glm::min(m_holeFrom, m_holeTo), hi = glm::max(m_holeFrom, m_holeTo);
        if (lo.x < hi.x && lo.y < hi.y)
            loops.push_back({core::TrimLoop::Kind::Hole, {core::trimRectangle(lo, hi, true)}});
    }
    return loops;
}

void Viewport::finishHole() {
    const HoleTool tool = m_holeTool;
    setHoleTool(HoleTool::None);
    m_mode = Mode::None;
    if (tool == HoleTool::Round)
        (void)m_editor->addCircularHole(m_holePatch, m_holeFrom, glm::length(m_holeTo - m_holeFrom));
    else
        (void)m_editor->addRectangularHole(m_holePatch, m_holeFrom, m_holeTo);
    update(); // a refusal is shown in the status bar by the document
}

} // namespace ui
