#include "patchwork/ui/views/Gizmo.h"

#include "patchwork/editor/Picking.h"
#include "patchwork/modeling/Transform.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <array>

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

namespace {

glm::dvec3 unit(int k) {
    glm::dvec3 e(0.0);
    e[k] = 1;
    return e;
}

// The ring of normal axis k as a closed polygon of 64 points.
std::vector<glm::dvec3> ring(const Gizmo& g, int k) {
    std::vector<glm::dvec3> out;
    const glm::dvec3 a = unit((k + 1) % 3), b = unit((k + 2) % 3);
    for (int s = 0; s < 64; ++s) {
        const double t = 2 * 3.14159265358979323846 * s / 64;
        out.push_back(g.pivot + kRingRadius * g.length * (std::cos(t) * a + std::sin(t) * b));
    }
    return out;
}

// The four corners of a square in the plane of axes a and b around c.
std::array<glm::dvec3, 4> square(const glm::dvec3& c, int a, int b, double half) {
    const glm::dvec3 u = unit(a) * half, v = unit(b) * half;
    return {c - u - v, c + u - v, c + u + v, c - u + v};
}

glm::dvec3 planeCentre(const Gizmo& g, int k) {
    return g.pivot + kPlaneHandleAt * g.length * (unit((k + 1) % 3) + unit((k + 2) % 3));
}

std::optional<glm::dvec3> onPlane(const core::Ray& r, const glm::dvec3& point, const glm::dvec3& n) {
    const double d = glm::dot(r.direction, n);
    if (std::abs(d) < 1e-9)
        return std::nullopt;
    return r.origin + r.direction * (glm::dot(point - r.origin, n) / d);
}

} // namespace

GizmoPick pickGizmo(const Gizmo& g, const core::Camera& camera, const glm::dvec2& cursor,
                    int width, int height) {
    GizmoPick best;
    double bestDistance = kGizmoPickPixels;
    auto consider = [&](GizmoPick pick, double d) {
        if (d <= bestDistance)
            bestDistance = d, best = pick;
    };
    auto project = [&](const glm::dvec3& p) { return editor::projectToWindow(camera, p, width, height); };
    const auto origin = project(g.pivot);
    if (!origin)
        return best;
    const glm::dvec3 f = camera.forward();
    if (const int axis = pickGizmoAxis(g, camera, cursor, width, height); axis >= 0) {
        glm::dvec3 tip = g.pivot;
        tip[axis] += g.length;
        const glm::dvec2 end = *project(tip);
        consider({GizmoPick::Axis, axis},
                 distanceToSegment(cursor, *origin + (end - *origin) / 3.0, end));
    }
    for (int k = 0; k < 3; ++k) {
        // Plane squares face the viewer enough to be seen; inside one counts as on it.
        if (std::abs(glm::dot(f, unit(k))) > 0.2) {
            const auto c = project(planeCentre(g, k));
            const auto corner = project(planeCentre(g, k) + kPlaneHandleSize * g.length * unit((k + 1) % 3));
            if (c && corner && glm::length(cursor - *c) <= std::max(glm::length(*corner - *c), 4.0))
                consider({GizmoPick::Plane, k}, 1.0); // inside: an arrow right under it wins
        }
        if (std::abs(glm::dot(f, unit(k))) < 0.97) { // a scale square along a visible arrow
            if (const auto c = project(g.pivot + kScaleHandleAt * g.length * unit(k)))
                consider({GizmoPick::Scale, k}, std::max(0.0, glm::length(cursor - *c) - 3.0));
        }
        if (std::abs(glm::dot(f, unit(k))) > 0.15) { // a ring not seen edge-on
            const auto points = ring(g, k);
            for (size_t s = 0; s < points.size(); ++s) {
                const auto a = project(points[s]), b = project(points[(s + 1) % points.size()]);
                if (a && b)
                    consider({GizmoPick::Ring, k}, distanceToSegment(cursor, *a, *b));
            }
        }
    }
    return best;
}

void addGizmo(LineList& lines, const Gizmo& g, const core::Camera& camera, GizmoPick highlighted) {
    auto colour = [&](GizmoPick::Kind kind, int k) {
        return highlighted == GizmoPick{kind, k} ? kHighlight : kAxisColours[k];
    };
    for (int k = 0; k < 3; ++k) {
        const glm::vec3 c = colour(GizmoPick::Axis, k);
        const glm::dvec3 axis = unit(k);
        const glm::dvec3 tip = g.pivot + g.length * axis;
        addSegment(lines, g.pivot, tip, c);
        // A head: two short strokes back from the tip, across the axis as the camera sees it.
        glm::dvec3 side = glm::cross(axis, camera.forward());
        if (glm::length(side) < 1e-9)
            side = camera.right();
        side = glm::normalize(side) * (0.08 * g.length);
        addSegment(lines, tip, tip - 0.2 * g.length * axis + side, c);
        addSegment(lines, tip, tip - 0.2 * g.length * axis - side, c);
        // The plane square normal to k, the scale square on arrow k, the ring about k.
        // Handles seen edge-on cannot be dragged (pickGizmo does not offer them): not drawn.
        const double facing = std::abs(glm::dot(camera.forward(), axis));
        const auto plane = square(planeCentre(g, k), (k + 1) % 3, (k + 2) % 3, kPlaneHandleSize * g.length);
        for (int s = 0; s < 4 && facing > 0.2; ++s)
            addSegment(lines, plane[size_t(s)], plane[size_t((s + 1) % 4)], colour(GizmoPick::Plane, k));
        const glm::dvec3 sc = g.pivot + kScaleHandleAt * g.length * axis;
        const glm::dvec3 r = camera.right() * (0.05 * g.length), u = camera.trueUp() * (0.05 * g.length);
        const glm::vec3 scaleColour = colour(GizmoPick::Scale, k);
        addSegment(lines, sc - r - u, sc + r - u, scaleColour);
        addSegment(lines, sc + r - u, sc + r + u, scaleColour);
        addSegment(lines, sc + r + u, sc - r + u, scaleColour);
        addSegment(lines, sc - r + u, sc - r - u, scaleColour);
        if (facing <= 0.15)
            continue;
        const auto points = ring(g, k);
        for (size_t s = 0; s < points.size(); ++s)
            addSegment(lines, points[s], points[(s + 1) % points.size()], colour(GizmoPick::Ring, k));
    }
}

std::optional<glm::dmat4> handleDrag(const GizmoPick& h, const Gizmo& g, const core::Ray& press,
                                     const core::Ray& ray, double snap, double* amount) {
    if (h.kind == GizmoPick::None || h.kind == GizmoPick::Axis)
        return std::nullopt;
    const glm::dvec3 n = unit(h.axis);
    if (h.kind == GizmoPick::Plane) {
        const auto a = onPlane(press, g.pivot, n), b = onPlane(ray, g.pivot, n);
        if (!a || !b)
            return std::nullopt;
        glm::dvec3 to = g.pivot + (*b - *a);
        to[h.axis] = g.pivot[h.axis];
        if (snap > 0) {
            glm::bvec3 which(true);
            which[h.axis] = false;
            to = snapToGrid(to, snap, which);
        }
        if (amount)
            *amount = glm::length(to - g.pivot);
        return modeling::translation(to - g.pivot);
    }
    if (h.kind == GizmoPick::Ring) {
        const auto a = onPlane(press, g.pivot, n), b = onPlane(ray, g.pivot, n);
        if (!a || !b || glm::length(*a - g.pivot) < 1e-12 || glm::length(*b - g.pivot) < 1e-12)
            return std::nullopt;
        const glm::dvec3 da = *a - g.pivot, db = *b - g.pivot;
        double degrees = glm::degrees(std::atan2(glm::dot(glm::cross(da, db), n), glm::dot(da, db)));
        if (snap > 0)
            degrees = std::round(degrees / 15.0) * 15.0;
        if (amount)
            *amount = degrees;
        return modeling::rotation(n, degrees, g.pivot);
    }
    // Scale: how far along the axis the cursor is now against the press, both on the plane
    // through the axis that faces the viewer most.
    glm::dvec3 facing = glm::cross(n, glm::cross(press.direction, n));
    if (glm::length(facing) < 1e-9)
        return std::nullopt;
    const auto a = onPlane(press, g.pivot, glm::normalize(facing)), b = onPlane(ray, g.pivot, glm::normalize(facing));
    if (!a || !b)
        return std::nullopt;
    const double from = glm::dot(*a - g.pivot, n), to = glm::dot(*b - g.pivot, n);
    if (std::abs(from) < 1e-12)
        return std::nullopt;
    double factor = to / from;
    if (snap > 0)
        factor = std::round(factor * 10.0) / 10.0;
    if (std::abs(factor) < 1e-6)
        return std::nullopt; // would flatten the selection
    if (amount)
        *amount = factor;
    glm::dvec3 factors(1.0);
    factors[h.axis] = factor;
    return modeling::scaling(factors, g.pivot);
}

glm::dmat4 typedHandleMap(const GizmoPick& h, const Gizmo& g, double amount) {
    if (h.kind == GizmoPick::Ring)
        return modeling::rotation(unit(h.axis), amount, g.pivot);
    glm::dvec3 factors(1.0);
    factors[h.axis] = amount;
    return modeling::scaling(factors, g.pivot);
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
