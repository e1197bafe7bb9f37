#include "patchwork/ui/tools/GizmoTool.h"

#include "patchwork/editor/Editor.h"
#include "patchwork/editor/Picking.h"

#include "patchwork/modeling/Transform.h"

#include <QKeyEvent>

namespace ui {

std::optional<Gizmo> selectionGizmo(const editor::Document& document, const core::Camera& camera,
                                    int viewHeight) {
    const auto& selected = document.selectedPoints();
    if (selected.empty())
        return std::nullopt;
    // One point: the gizmo sits on it exactly, so snaps put that very point on the target.
    const auto one = selected.size() == 1 ? document.pointPosition(selected[0]) : std::nullopt;
    const glm::dvec3 pivot = one ? *one : editor::selectionBounds(document).center();
    return gizmoFor(camera, pivot, viewHeight);
}

std::optional<Gizmo> GizmoTool::gizmo() const {
    return selectionGizmo(host().toolDocument(), host().camera(), host().viewSize().height());
}

bool GizmoTool::press(const ToolInput& in) {
    if (in.button != Qt::LeftButton)
        return false;
    const auto g = gizmo();
    if (!g)
        return false;
    const QSize size = host().viewSize();
    const GizmoPick pick = pickGizmo(*g, host().camera(), {in.position.x(), in.position.y()},
                                     size.width(), size.height());
    if (pick.kind == GizmoPick::None)
        return false;
    if (pick.kind == GizmoPick::Axis) { // an arrow: drag the selection along its axis
        m_arrow.setAxis(char('x' + pick.axis));
        m_arrow.arm(in.position, g->pivot);
        m_arrowDrag = true;
        return true;
    }
    // A plane square, a scale square or a ring: a map of the points as they are now.
    editor::Document& document = host().toolDocument();
    m_handle = pick;
    m_handleGizmo = *g;
    m_handlePress = host().cursorRay(in.position);
    m_handlePoints = document.selectedPoints();
    m_handleStart.clear();
    for (const auto& ref : m_handlePoints)
        m_handleStart.push_back(*document.pointPosition(ref));
    m_handleDragId = newDragId();
    m_typed.clear();
    return true;
}

void GizmoTool::move(const ToolInput& in) {
    if (m_arrowDrag)
        m_arrow.move(in.position);
    else if (m_handle.kind != GizmoPick::None)
        dragHandle(in.position);
}

void GizmoTool::release(const ToolInput&) {
    if (m_arrowDrag) {
        m_arrow.release();
        m_arrow.setAxis(0);
        m_arrowDrag = false;
    }
    if (m_handle.kind != GizmoPick::None)
        endHandleDrag();
}

void GizmoTool::endHandleDrag() {
    m_handle = {};
    m_typed.clear();
    host().redraw();
}

bool GizmoTool::hover(const ToolInput& in) {
    const auto g = gizmo();
    const QSize size = host().viewSize();
    const GizmoPick hover =
        g ? pickGizmo(*g, host().camera(), {in.position.x(), in.position.y()}, size.width(), size.height())
          : GizmoPick{};
    if (!(hover == m_hover)) {
        m_hover = hover;
        host().redraw();
    }
    return false;
}

bool GizmoTool::key(QKeyEvent* event) {
    if (m_arrowDrag)
        return m_arrow.key(event);
    if (m_handle.kind == GizmoPick::None)
        return false;
    switch (m_typed.feed(event)) {
    case TypedNumber::Outcome::Edited:
        host().showStatus(m_typed.prompt());
        return true;
    case TypedNumber::Outcome::Enter:
        applyTypedValue();
        return true;
    case TypedNumber::Outcome::NotMine:
        break;
    }
    if (event->key() != Qt::Key_Escape)
        return false;
    host().toolEditor().cancelDrag(m_handleDragId); // back where they were
    endHandleDrag();
    host().showStatus(toolText("Transform cancelled"));
    return true;
}

bool GizmoTool::keyRelease(QKeyEvent* event) {
    return m_arrowDrag && m_arrow.keyRelease(event);
}

void GizmoTool::dragHandle(const QPointF& position) {
    double amount = 0;
    const double snap = !host().snapToGrid()                  ? 0.0
                        : m_handle.kind == GizmoPick::Plane ? sceneGridStep(host().toolDocument().scene().bounds())
                                                            : 1.0;
    const auto m = handleDrag(m_handle, m_handleGizmo, m_handlePress, host().cursorRay(position), snap, &amount);
    if (!m)
        return;
    const QChar axis = QChar("XYZ"[m_handle.axis]);
    const QString value = QString::number(amount, 'g', 6);
    applyHandleMap(*m, m_handle.kind == GizmoPick::Ring    ? toolText("Rotating %1 degrees about %2").arg(value).arg(axis)
                       : m_handle.kind == GizmoPick::Scale ? toolText("Scaling %1 times along %2").arg(value).arg(axis)
                                                           : toolText("Moving %1 in the plane across %2").arg(value).arg(axis));
}

void GizmoTool::applyHandleMap(const glm::dmat4& m, const QString& what) {
    std::vector<glm::dvec3> to;
    for (const glm::dvec3& p : m_handleStart)
        to.push_back(modeling::apply(m, p));
    if (host().toolEditor().moveControlPoints(m_handlePoints, m_handleStart, to, m_handleDragId))
        host().showStatus(what + toolText(" · type a value, Enter"));
}

void GizmoTool::applyTypedValue() { // degrees for a ring, a factor for a scale square
    bool ok = false;
    const double value = m_typed.text().toDouble(&ok);
    if (!ok || m_handle.kind == GizmoPick::Plane || (m_handle.kind == GizmoPick::Scale && value == 0)) {
        host().showStatus(toolText("Not a usable value here: %1").arg(m_typed.text()));
        m_typed.clear();
        return;
    }
    applyHandleMap(typedHandleMap(m_handle, m_handleGizmo, value),
                   m_handle.kind == GizmoPick::Ring ? toolText("Rotated %1 degrees").arg(value)
                                                    : toolText("Scaled %1 times").arg(value));
    endHandleDrag(); // releasing the button changes nothing more
}

void GizmoTool::drawOverlay(ToolOverlay& out) const {
    const core::Camera& camera = host().camera();
    if (m_handle.kind != GizmoPick::None)
        addGizmo(out.handles, m_handleGizmo, camera, m_handle);
    else if (const auto g = gizmo())
        addGizmo(out.handles, *g, camera,
                 m_arrowDrag && m_arrow.dragging() ? GizmoPick{GizmoPick::Axis, m_arrow.axis() - 'x'} : m_hover);
    m_arrow.drawOverlay(out);
}

} // namespace ui
