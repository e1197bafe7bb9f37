#include "patchwork/ui/tools/HoleTool.h"

#include "patchwork/editor/Editor.h"
#include "patchwork/editor/Picking.h"

#include <QKeyEvent>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace ui {

HoleTool::HoleTool(ToolHost& host, Shape shape) : ViewportTool(host), m_shape(shape) {
    host.setToolCursor(Qt::CrossCursor);
    host.showStatus(shape == Shape::Round ? toolText("Drag on a patch from the hole's centre out (Esc cancels)")
                                          : toolText("Drag on a patch from corner to corner (Esc cancels)"));
}

bool HoleTool::press(const ToolInput& in) {
    if (in.button != Qt::LeftButton)
        return false;
    const auto pick = editor::pickSurface(host().displayMeshes(), host().cursorRay(in.position));
    if (!pick) {
        host().showStatus(toolText("Press on a patch to cut a hole in it"));
        return true;
    }
    host().toolDocument().setCurrentPatch(pick->patch);
    m_patch = pick->patch;
    m_from = m_to = {pick->u, pick->v};
    m_drawing = true;
    return true;
}

void HoleTool::dragTo(const QPointF& position) {
    // Only the patch pressed on: the cursor may pass over others (or through the hole drawn).
    const auto& meshes = host().displayMeshes();
    if (const auto it = meshes.find(m_patch); it != meshes.end())
        if (const auto pick = editor::pickSurface(it->first, it->second, host().cursorRay(position)))
            m_to = {pick->u, pick->v};
    host().redraw();
}

void HoleTool::move(const ToolInput& in) {
    if (m_drawing)
        dragTo(in.position);
}

void HoleTool::release(const ToolInput& in) {
    if (!m_drawing)
        return;
    dragTo(in.position);
    m_drawing = false;
    m_finished = true;
    editor::Editor& editor = host().toolEditor();
    if (m_shape == Shape::Round)
        (void)editor.addCircularHole(m_patch, m_from, glm::length(m_to - m_from));
    else
        (void)editor.addRectangularHole(m_patch, m_from, m_to);
    host().redraw(); // a refusal is shown in the status bar by the document
}

bool HoleTool::key(QKeyEvent* event) {
    if (event->key() != Qt::Key_Escape)
        return false;
    cancel();
    host().showStatus(toolText("Hole cancelled"));
    return true;
}

void HoleTool::cancel() {
    m_drawing = false;
    m_finished = true;
    host().redraw();
}

std::vector<core::TrimLoop> HoleTool::preview() const {
    if (!m_drawing || !host().toolDocument().patch(m_patch))
        return {};
    std::vector<core::TrimLoop> loops;
    if (m_shape == Shape::Round) {
        const double radius = glm::length(m_to - m_from);
        if (radius > 0)
            loops.push_back({core::TrimLoop::Kind::Hole, {core::trimCircle(m_from, radius, true)}});
    } else {
        const glm::dvec2 lo = glm::min(m_from, m_to), hi = glm::max(m_from, m_to);
        if (lo.x < hi.x && lo.y < hi.y)
            loops.push_back({core::TrimLoop::Kind::Hole, {core::trimRectangle(lo, hi, true)}});
    }
    return loops;
}

void HoleTool::drawOverlay(ToolOverlay& out) const {
    if (const auto* p = host().toolDocument().patch(m_patch); p && m_drawing) {
        core::PatchObject shown = *p;
        shown.trims = preview();
        addTrimCurves(out.scene, shown, colours::kSelectedPoint);
    }
}

} // namespace ui
