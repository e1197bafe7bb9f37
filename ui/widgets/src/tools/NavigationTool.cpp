#include "patchwork/ui/tools/NavigationTool.h"

#include "patchwork/editor/Picking.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace ui {

bool NavigationTool::press(const ToolInput& in) {
    if (in.button == Qt::MiddleButton || (in.button == Qt::LeftButton && in.alt())) {
        const bool perspective = host().kind() == editor::StandardView::Perspective;
        m_mode = in.shift() || !perspective ? Mode::Pan : Mode::Orbit;
        return true;
    }
    if (in.button == Qt::RightButton) {
        m_mode = Mode::Pan;
        return true;
    }
    return false;
}

void NavigationTool::move(const ToolInput& in) {
    const QPointF delta = in.position - in.previous;
    if (m_mode == Mode::Orbit)
        host().setCamera(editor::orbit(host().camera(), -kOrbitRadiansPerPixel * delta.x(),
                                       -kOrbitRadiansPerPixel * delta.y()));
    else if (m_mode == Mode::Pan)
        host().setCamera(editor::pan(host().camera(), delta.x(), delta.y(), host().viewSize().height()));
}

bool NavigationTool::wheel(const QPointF& position, double steps) {
    if (steps == 0)
        return false;
    const core::Camera& camera = host().camera();
    const core::Ray ray = host().cursorRay(position);
    glm::dvec3 focus = ray.origin + ray.direction * glm::length(camera.target - camera.eye);
    if (const auto pick = editor::pickSurface(host().displayMeshes(), ray))
        focus = ray.origin + ray.direction * pick->t;
    host().setCamera(editor::zoomToward(camera, focus, std::pow(kZoomPerWheelStep, steps)));
    return true;
}

} // namespace ui
