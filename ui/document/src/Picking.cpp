#include "patchwork/editor/Picking.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec4.hpp>

#include "patchwork/core/Evaluator.h"

#include <algorithm>
#include <tuple>
#include <limits>

namespace editor {

std::optional<glm::dvec2> projectToWindow(const core::Camera& camera, const glm::dvec3& p,
                                          int width, int height) {
    // Inverse of Camera::ray: position along right and true up at unit forward distance.
    const glm::dvec3 d = p - camera.eye;
    const double z = glm::dot(d, camera.forward());
    if (z <= 0)
        return std::nullopt;
    const double a = double(width) / height;
    // Perspective: divided by the distance; orthographic: the image plane's half height.
    const double scale = 0.5 * camera.viewHeightAt(z);
    const double sx = glm::dot(d, camera.right()) / (a * scale);
    const double sy = glm::dot(d, camera.trueUp()) / scale;
    return glm::dvec2((sx + 1.0) * 0.5 * width, (1.0 - sy) * 0.5 * height);
}

namespace {

// Calls f(ref, windowPosition, worldPosition) for every control point of the visible patches
// and curves that lies in front of the eye.
template <class F>
void forEachVisiblePoint(const Document& document, const core::Camera& camera, int width,
                         int height, F&& f) {
    for (const auto& patch : document.scene().patches) {
        if (!document.isVisible(patch.id))
            continue;
        const auto& s = patch.surface;
        for (int j = 0; j < s.count(core::ParamDir::V); ++j)
            for (int i = 0; i < s.count(core::ParamDir::U); ++i)
                if (const auto w = projectToWindow(camera, s.point(i, j), width, height))
                    f(ControlPointRef{patch.id, i, j}, *w, s.point(i, j));
    }
    for (const auto& c : document.scene().curves) {
        if (!document.isVisible(c.id))
            continue;
        const auto& points = c.curve.points();
        for (size_t i = 0; i < points.size(); ++i)
            if (const auto w = projectToWindow(camera, points[i], width, height))
                f(ControlPointRef{c.id, int(i), 0}, *w, points[i]);
    }
}

} // namespace

std::optional<ControlPointRef> pickControlPoint(const Document& document,
                                                const core::Camera& camera,
                                                const glm::dvec2& cursor, int width, int height,
                                                double radius) {
    std::optional<ControlPointRef> best;
    double bestDistance = radius;
    double bestDepth = std::numeric_limits<double>::infinity();
    forEachVisiblePoint(
        document, camera, width, height,
        [&](const ControlPointRef& ref, const glm::dvec2& w, const glm::dvec3& p) {
            const double distance = glm::length(w - cursor);
            const double depth = glm::dot(p - camera.eye, camera.forward());
            // Nearest on screen; among (nearly) coincident ones, nearest the eye.
            if (distance < bestDistance - 0.5 ||
                (distance <= bestDistance + 0.5 && depth < bestDepth && distance <= radius)) {
                bestDistance = std::min(distance, bestDistance);
                bestDepth = depth;
                best = ref;
            }
        });
    return best;
}

std::vector<ControlPointRef> pointsInRectangle(const Document& document,
                                               const core::Camera& camera, const glm::dvec2& a,
                                               const glm::dvec2& b, int width, int height) {
    const glm::dvec2 lo = glm::min(a, b), hi = glm::max(a, b);
    std::vector<ControlPointRef> out;
    forEachVisiblePoint(document, camera, width, height,
                        [&](const ControlPointRef& ref, const glm::dvec2& w, const glm::dvec3&) {
                            if (w.x >= lo.x && w.x <= hi.x && w.y >= lo.y && w.y <= hi.y)
                                out.push_back(ref);
                        });
    return out;
}

std::optional<SnapTarget> pickSnapTarget(const Document& document, const core::Camera& camera,
                                         const glm::dvec2& cursor, int width, int height,
                                         double radius,
                                         const std::vector<ControlPointRef>& skip) {
    std::optional<SnapTarget> best;
    double bestDistance = radius;
    auto consider = [&](const glm::dvec3& p, auto describe) {
        if (const auto w = projectToWindow(camera, p, width, height))
            if (const double d = glm::length(*w - cursor); d <= bestDistance)
                bestDistance = d, best = SnapTarget{p, describe()};
    };
    for (const auto& patch : document.scene().patches) {
        if (!document.isVisible(patch.id))
            continue;
        const QString name = QString::fromStdString(patch.name);
        const auto& s = patch.surface;
        for (int j = 0; j < s.count(core::ParamDir::V); ++j)
            for (int i = 0; i < s.count(core::ParamDir::U); ++i)
                if (std::find(skip.begin(), skip.end(), ControlPointRef{patch.id, i, j}) == skip.end())
                    consider(s.point(i, j), [&] {
                        return QStringLiteral("point (%1, %2) of %3").arg(i).arg(j).arg(name);
                    });
        // Corners (on an unclamped patch they are not control points). A corner being dragged
        // stays out: it would snap to itself.
        const auto [u0, u1] = s.domain(core::ParamDir::U);
        const auto [v0, v1] = s.domain(core::ParamDir::V);
        const int nu = s.count(core::ParamDir::U) - 1, nv = s.count(core::ParamDir::V) - 1;
        for (const auto& [u, v, ci, cj] : {std::tuple(u0, v0, 0, 0), std::tuple(u1, v0, nu, 0),
                                           std::tuple(u0, v1, 0, nv), std::tuple(u1, v1, nu, nv)})
            if (std::find(skip.begin(), skip.end(), ControlPointRef{patch.id, ci, cj}) == skip.end())
                consider(core::evaluateDeBoor(s, u, v).position,
                         [&] { return QStringLiteral("corner of %1").arg(name); });
    }
    return best;
}

std::optional<SurfacePick> pickSurface(core::ObjectId id, const core::TriangleMesh& mesh,
                                       const core::Ray& ray) {
    std::optional<SurfacePick> best;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        const glm::dvec3 &p0 = mesh.positions[i0], &p1 = mesh.positions[i1], &p2 = mesh.positions[i2];
        // Moller-Trumbore.
        const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
        const glm::dvec3 pv = glm::cross(ray.direction, e2);
        const double det = glm::dot(e1, pv);
        if (std::abs(det) < 1e-300)
            continue;
        const double inv = 1.0 / det;
        const glm::dvec3 tv = ray.origin - p0;
        const double b1 = glm::dot(tv, pv) * inv;
        if (b1 < 0 || b1 > 1)
            continue;
        const glm::dvec3 qv = glm::cross(tv, e1);
        const double b2 = glm::dot(ray.direction, qv) * inv;
        if (b2 < 0 || b1 + b2 > 1)
            continue;
        const double dist = glm::dot(e2, qv) * inv;
        if (dist <= 0 || (best && dist >= best->t))
            continue;
        const glm::dvec2 uv = (1 - b1 - b2) * mesh.uvs[i0] + b1 * mesh.uvs[i1] + b2 * mesh.uvs[i2];
        best = SurfacePick{id, dist, uv.x, uv.y};
    }
    return best;
}

std::optional<SurfacePick> pickSurface(const std::map<core::ObjectId, core::TriangleMesh>& meshes,
                                       const core::Ray& ray) {
    std::optional<SurfacePick> best;
    for (const auto& [id, mesh] : meshes)
        if (const auto pick = pickSurface(id, mesh, ray); pick && (!best || pick->t < best->t))
            best = pick;
    return best;
}

} // namespace editor
