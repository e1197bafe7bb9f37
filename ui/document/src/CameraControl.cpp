#include "patchwork/editor/CameraControl.h"

#include "patchwork/editor/Document.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace editor {

namespace {
glm::dvec3 rotate(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
    return glm::dvec3(glm::rotate(glm::dmat4(1.0), angle, axis) * glm::dvec4(v, 0.0));
}
} // namespace

core::Camera orbit(const core::Camera& c, double yaw, double pitch) {
    core::Camera out = c;
    const glm::dvec3 up = glm::normalize(c.up);
    glm::dvec3 offset = c.eye - c.target;
    offset = rotate(offset, up, yaw);
    const glm::dvec3 right = glm::normalize(glm::cross(-offset, up));
    // Keep at least ~1 degree from the up axis.
    const double current = std::acos(std::clamp(glm::dot(glm::normalize(offset), up), -1.0, 1.0));
    const double limit = glm::radians(1.0);
    pitch = std::clamp(pitch, limit - current, (glm::pi<double>() - limit) - current);
    offset = rotate(offset, right, -pitch);
    out.eye = c.target + offset;
    return out;
}

core::Camera pan(const core::Camera& c, double dx, double dy, int viewHeight) {
    const double worldPerPixel = c.worldPerPixel(glm::length(c.target - c.eye), viewHeight);
    const glm::dvec3 shift = (-dx * c.right() + dy * c.trueUp()) * worldPerPixel;
    core::Camera out = c;
    out.eye += shift;
    out.target += shift;
    return out;
}

core::Camera zoomToward(const core::Camera& c, const glm::dvec3& focus, double factor) {
    core::Camera out = c;
    if (c.orthographic()) { // the view shrinks about the focus; the eye moves in its plane
        const glm::dvec3 f = c.forward(), d = focus - c.eye;
        const glm::dvec3 inPlane = d - glm::dot(d, f) * f;
        out.orthographicHeight = c.orthographicHeight * factor;
        out.eye = c.eye + inPlane * (1.0 - factor);
        out.target = c.target + inPlane * (1.0 - factor);
        return out;
    }
    // Sliding the eye along the line to the focus keeps the focus under the cursor; the orbit
    // centre comes closer by the same factor, along the unchanged view direction.
    out.eye = c.eye + (focus - c.eye) * (1.0 - factor);
    out.target = out.eye + c.forward() * (glm::length(c.target - c.eye) * factor);
    return out;
}

core::Camera frame(const core::Camera& c, const core::Bounds& bounds, double aspect) {
    if (bounds.empty())
        return c;
    const double radius = std::max(0.5 * glm::length(bounds.extent()), 1e-6);
    if (c.orthographic()) { // the bounding sphere fills the shorter side, seen from outside it
        core::Camera out = c;
        out.orthographicHeight = 2.0 * radius * std::max(1.0, 1.0 / aspect) * 1.05;
        out.target = bounds.center();
        out.eye = out.target - c.forward() * 3.0 * radius;
        return out;
    }
    const double halfY = glm::radians(c.fovyDegrees) * 0.5;
    const double halfX = std::atan(std::tan(halfY) * aspect);
    const double distance = radius / std::sin(std::min(halfX, halfY));
    core::Camera out = c;
    out.target = bounds.center();
    out.eye = out.target - c.forward() * distance;
    return out;
}

core::Camera withOrthographic(const core::Camera& c, bool orthographic) {
    core::Camera out = c;
    const double distance = glm::length(c.target - c.eye);
    if (orthographic && !c.orthographic())
        out.orthographicHeight = c.viewHeightAt(distance);
    if (!orthographic && c.orthographic()) { // the fovy that shows the target plane as large
        out.orthographicHeight = 0;
        out.fovyDegrees = glm::degrees(2.0 * std::atan(0.5 * c.orthographicHeight / distance));
        out.fovyDegrees = std::clamp(out.fovyDegrees, 1.0, 150.0);
    }
    return out;
}

core::Bounds selectionBounds(const Document& document) {
    core::Bounds b;
    for (const auto& ref : document.selectedPoints())
        if (const auto q = document.pointPosition(ref))
            b.add(*q);
    if (b.empty())
        if (const auto* p = document.patch(document.currentPatch()))
            for (const auto& q : p->surface.points())
                b.add(q);
    if (b.empty())
        for (core::ObjectId id : document.selectedCurves())
            if (const auto* c = document.curve(id))
                for (const auto& q : c->curve.points())
                    b.add(q);
    if (b.empty())
        return document.scene().bounds();
    if (glm::length(b.extent()) < 1e-9) { // one point: keep some room around it
        const double r = 0.05 * std::max(1e-3, glm::length(document.scene().bounds().extent()));
        b.add(b.lo - glm::dvec3(r));
        b.add(b.hi + glm::dvec3(r));
    }
    return b;
}

const char* viewName(StandardView view) {
    switch (view) {
    case StandardView::Top:
        return "Top";
    case StandardView::Front:
        return "Front";
    case StandardView::Right:
        return "Right";
    case StandardView::Perspective:
        break;
    }
    return "Perspective";
}

core::Camera standardView(StandardView view, const core::Bounds& box, double aspect) {
    core::Bounds bounds = box;
    if (bounds.empty())
        bounds.add(glm::dvec3(-1.0)), bounds.add(glm::dvec3(1.0));
    if (view == StandardView::Perspective)
        return core::frameBounds(bounds, 40.0, aspect);
    core::Camera c;
    glm::dvec3 forward;
    switch (view) {
    case StandardView::Top:
        forward = {0, 0, -1}, c.up = {0, 1, 0};
        break;
    case StandardView::Front:
        forward = {0, 1, 0}, c.up = {0, 0, 1};
        break;
    default:
        forward = {-1, 0, 0}, c.up = {0, 0, 1};
        break;
    }
    c.target = bounds.center();
    c.eye = c.target - forward;
    c.orthographicHeight = 1.0;
    return keepInFront(frame(c, bounds, aspect), bounds);
}

core::Camera keepInFront(const core::Camera& c, const core::Bounds& box) {
    if (!c.orthographic() || box.empty())
        return c;
    const double radius = std::max(0.5 * glm::length(box.extent()), 1e-6);
    const glm::dvec3 f = c.forward();
    core::Camera out = c;
    out.target = c.target + f * glm::dot(box.center() - c.target, f);
    out.eye = out.target - f * (2.0 * radius);
    return out;
}

} // namespace editor
