// The viewport's curve tool (Viewport.h, setDrawCurve): click control points on the view's
// construction plane, Enter makes the curve (one undo step), Backspace takes back the last
// point, Esc cancels. Grid and point snapping apply to each click.
#include "patchwork/ui/Viewport.h"

#include "patchwork/editor/Editor.h"

#include "patchwork/core/KnotVector.h"

#include <QKeyEvent>

#include <glm/geometric.hpp>

#include <cmath>

namespace ui {

void Viewport::setDrawCurve(bool on) {
    m_drawCurve = on;
    m_curvePoints.clear();
    m_curveCursor.reset();
    setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
    if (on) {
        setFocus();
        emit statusMessage(tr("Click control points on the %1 plane; Enter makes the curve, "
                              "Backspace takes back a point, Esc cancels")
                               .arg(constructionPlaneName()));
    }
    update();
}

QString Viewport::constructionPlaneName() const {
    switch (m_kind) {
    case editor::StandardView::Front:
        return tr("XZ");
    case editor::StandardView::Right:
        return tr("YZ");
    default:
        return tr("XY");
    }
}

std::optional<glm::dvec3> Viewport::onConstructionPlane(const QPointF& position) const {
    // The plane through the origin the view looks at: z = 0 from the top and in perspective,
    // y = 0 from the front, x = 0 from the right.
    const int axis = m_kind == editor::StandardView::Front   ? 1
                     : m_kind == editor::StandardView::Right ? 0
                                                             : 2;
    const core::Ray ray = cursorRay(position);
    if (std::abs(ray.direction[axis]) < 1e-9)
        return std::nullopt; // looking along the plane
    const double t = -ray.origin[axis] / ray.direction[axis];
    if (t <= 0 && !camera().orthographic())
        return std::nullopt; // behind the eye
    glm::dvec3 p = ray.origin + t * ray.direction;
    p[axis] = 0; // exactly on it
    if (m_snapPoints)
        if (const auto target = editor::pickSnapTarget(*m_document, camera(), {position.x(), position.y()},
                                                       width(), height(), 7.0, {}))
            return target->position;
    if (m_snapGrid) {
        const double step = sceneGridStep(m_document->scene().bounds());
        glm::bvec3 which(true);
        which[axis] = false;
        p = ui::snapToGrid(p, step, which);
    }
    return p;
}

void Viewport::addCurvePoint(const QPointF& position) {
    if (const auto p = onConstructionPlane(position)) {
        m_curvePoints.push_back(*p);
        emit statusMessage(tr("%n point(s); Enter makes the curve", nullptr, int(m_curvePoints.size())));
        update();
    }
}

std::optional<core::NurbsCurve> Viewport::curvePreview() const {
    const size_t n = m_curvePoints.size();
    if (n < 2)
        return std::nullopt;
    core::CurveData d;
    d.degree = int(std::min<size_t>(3, n - 1)); // cubic once there are four points
    d.points = m_curvePoints;
    d.knots = core::clampedUniformKnots(d.degree, int(n));
    return core::NurbsCurve(std::move(d));
}

void Viewport::finishCurve() {
    const auto curve = curvePreview();
    setDrawCurve(false);
    if (!curve) {
        emit statusMessage(tr("A curve needs two points at least: nothing made"));
        return;
    }
    (void)m_editor->addCurve(*curve, tr("Curve %1").arg(m_document->scene().curves.size() + 1));
}

bool Viewport::curveToolKey(QKeyEvent* event) {
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter:
        finishCurve();
        return true;
    case Qt::Key_Backspace:
        if (!m_curvePoints.empty())
            m_curvePoints.pop_back();
        update();
        return true;
    case Qt::Key_Escape:
        setDrawCurve(false);
        emit statusMessage(tr("Curve cancelled"));
        return true;
    default:
        return false;
    }
}

} // namespace ui
