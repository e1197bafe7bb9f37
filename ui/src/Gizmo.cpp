#include "patchwork/ui/Gizmo.h"

#include "patchwork/editor/Picking.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace ui {

namespace {
const glm::vec3 kAxisColours[3] = {{0.95f, 0.3f, 0.3f}, {0.35f, 0.85f, 0.35f}, {0.35f, 0.55f, 1.0f}};
const glm::vec3 kHighlight{1.0f, 0.9f, 0.2f};

double distanceToSegment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 ab = b - a;
    const double t = glm::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-300), 0.0, 1.0);
    return glm::length(p - (a + t * ab));
}
} // namespace

Gizmo gizmoFor(const core::Camera& camera, const glm::dvec3& pivot, int viewHeight) {
    const double depth = std::max(glm::dot(pivot - camera.eye, camera.forward()), 1e-9);
    return {pivot, kGizmoPixels * camera.worldPerPixel(depth, viewHeight)};
}

int pickGizmoAxis(const Gizmo& g, const core::Camera& camera, const glm::dvec2& cursor, int width,
                  int height, double radius) {
    const auto origin = editor::projectToWindow(camera, g.pivot, width, height);
    if (!origin)
        return -1;
    int best = -1;
    double bestDistance = radius;
    for (int k = 0; k < 3; ++k) {
        glm::dvec3 tip = g.pivot;
        tip[k] += g.length;
        const auto end = editor::projectToWindow(camera, tip, width, height);
        if (!end || glm::length(*end - *origin) < 0.25 * kGizmoPixels)
            continue;
        // The handle is the outer two thirds: near the pivot the arrows crowd together.
        const glm::dvec2 from = *origin + (*end - *origin) / 3.0;
        if (const double d = distanceToSegment(cursor, from, *end); d <= bestDistance)
            bestDistance = d, best = k;
    }
    return best;
}

void addGizmo(LineList& lines, const Gizmo& g, const core::Camera& camera, int highlighted) {
    for (int k = 0; k < 3; ++k) {
        const glm::vec3 colour = k == highlighted ? kHighlight : kAxisColours[k];
        glm::dvec3 axis(0.0);
        axis[k] = 1;
        const glm::dvec3 tip = g.pivot + g.length * axis;
        addSegment(lines, g.pivot, tip, colour);
        // A head: two short strokes back from the tip, across the axis as the camera sees it.
        glm::dvec3 side = glm::cross(axis, camera.forward());
        if (glm::length(side) < 1e-9)
            side = camera.right();
        side = glm::normalize(side) * (0.08 * g.length);
        addSegment(lines, tip, tip - 0.2 * g.length * axis + side, colour);
        addSegment(lines, tip, tip - 0.2 * g.length * axis - side, colour);
    }
}

glm::dvec3 snapToGrid(const glm::dvec3& p, double step, const glm::bvec3& which) {
    glm::dvec3 out = p;
    for (int k = 0; k < 3; ++k)
        if (which[k])
            out[k] = std::round(p[k] / step) * step;
    return out;
}

void addSnapCue(LineList& lines, const glm::dvec3& p, const core::Camera& camera, double size) {
    const glm::dvec3 r = camera.right() * size, u = camera.trueUp() * size;
    const glm::vec3 colour = kHighlight;
    addSegment(lines, p - r - u, p + r - u, colour);
    addSegment(lines, p + r - u, p + r + u, colour);
    addSegment(lines, p + r + u, p - r + u, colour);
    addSegment(lines, p - r + u, p - r - u, colour);
}

} // namespace ui
