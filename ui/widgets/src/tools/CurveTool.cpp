#include "patchwork/ui/tools/CurveTool.h"

#include "patchwork/ui/tools/PointDrag.h"
#include "patchwork/ui/views/Gizmo.h"

#include "patchwork/editor/Editor.h"
#include "patchwork/editor/Picking.h"

#include "patchwork/core/KnotVector.h"

#include <QKeyEvent>

#include <glm/geometric.hpp>

#include <cmath>

namespace ui {

namespace {
// The construction plane's normal axis: z from the top and in perspective, y from the front,
// x from the right.
int planeAxis(editor::StandardView kind) {
    return kind == editor::StandardView::Front ? 1 : kind == editor::StandardView::Right ? 0 : 2;
}
} // namespace

QString constructionPlaneName(editor::StandardView kind) {
    return QStringList{toolText("YZ"), toolText("XZ"), toolText("XY")}[planeAxis(kind)];
}

std::optional<glm::dvec3> onConstructionPlane(ToolHost& host, const QPointF& position) {
    const int axis = planeAxis(host.kind());
    const core::Ray ray = host.cursorRay(position);
    if (std::abs(ray.direction[axis]) < 1e-9)
        return std::nullopt; // looking along the plane
    const double t = -ray.origin[axis] / ray.direction[axis];
    if (t <= 0 && !host.camera().orthographic())
        return std::nullopt; // behind the eye
    glm::dvec3 p = ray.origin + t * ray.direction;
    p[axis] = 0; // exactly on it
    const QSize size = host.viewSize();
    if (host.snapToPoints())
        if (const auto target = editor::pickSnapTarget(host.toolDocument(), host.camera(),
                                                       {position.x(), position.y()}, size.width(),
                                                       size.height(), kPickRadiusPixels, {}))
            return target->position;
    if (host.snapToGrid()) {
        glm::bvec3 which(true);
        which[axis] = false;
        p = snapToGrid(p, sceneGridStep(host.toolDocument().scene().bounds()), which);
    }
    return p;
}

CurveTool::CurveTool(ToolHost& host) : ViewportTool(host) {
    host.setToolCursor(Qt::CrossCursor);
    host.showStatus(toolText("Click control points on the %1 plane; Enter makes the curve, "
                       "Backspace takes back a point, Esc cancels")
                        .arg(constructionPlaneName(host.kind())));
    host.redraw();
}

bool CurveTool::press(const ToolInput& in) {
    if (in.button != Qt::LeftButton)
        return false;
    if (const auto p = onConstructionPlane(host(), in.position)) {
        m_points.push_back(*p);
        host().showStatus(toolText("%n point(s); Enter makes the curve", int(m_points.size())));
        host().redraw();
    }
    return true;
}

bool CurveTool::hover(const ToolInput& in) {
    m_cursor = onConstructionPlane(host(), in.position);
    host().redraw();
    return true;
}

std::optional<core::NurbsCurve> CurveTool::preview() const {
    const size_t n = m_points.size();
    if (n < 2)
        return std::nullopt;
    core::CurveData d;
    d.degree = int(std::min<size_t>(3, n - 1)); // cubic once there are four points
    d.points = m_points;
    d.knots = core::clampedUniformKnots(d.degree, int(n));
    return core::NurbsCurve(std::move(d));
}

void CurveTool::finish() {
    const auto curve = preview();
    m_finished = true;
    host().redraw();
    if (!curve) {
        host().showStatus(toolText("A curve needs two points at least: nothing made"));
        return;
    }
    editor::Document& document = host().toolDocument();
    (void)host().toolEditor().addCurve(*curve, toolText("Curve %1").arg(document.scene().curves.size() + 1));
}

void CurveTool::cancel() {
    m_finished = true;
    host().redraw();
}

bool CurveTool::key(QKeyEvent* event) {
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
        finish();
        return true;
    case Qt::Key_Backspace:
        if (!m_points.empty())
            m_points.pop_back();
        host().redraw();
        return true;
    case Qt::Key_Escape:
        cancel();
        host().showStatus(toolText("Curve cancelled"));
        return true;
    default:
        return false;
    }
}

void CurveTool::drawOverlay(ToolOverlay& out) const {
    // The points so far, the curve they make, and where the next one goes.
    std::vector<glm::dvec3> polygon = m_points;
    if (m_cursor)
        polygon.push_back(*m_cursor);
    for (size_t k = 0; k + 1 < polygon.size(); ++k)
        addSegment(out.handles, polygon[k], polygon[k + 1], colours::kNet);
    if (const auto c = preview()) {
        std::vector<ColoredVertex> unused;
        addCurve(out.handles, unused, *c, false, true);
    }
    const core::Camera& camera = host().camera();
    const double size =
        3.0 * camera.worldPerPixel(glm::length(camera.target - camera.eye), host().viewSize().height());
    for (const glm::dvec3& q : m_points)
        addSnapCue(out.handles, q, camera, size);
}

} // namespace ui
