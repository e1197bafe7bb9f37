#include "patchwork/render/ReferenceIntersector.h"

#include "ReferenceSearch.h"

#include "patchwork/render/RenderSettings.h"
#include "patchwork/render/TrimTolerance.h"

#include "patchwork/core/Evaluator.h"

#include "patchwork/core/SurfaceEdits.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace render {

namespace {

constexpr double kReferenceToleranceFraction = 1e-9; // of the scene size

bool slabHits(const core::Bounds& b, const core::Ray& ray, double tMin, double tMax) {
    double t0 = tMin, t1 = tMax;
    for (int k = 0; k < 3; ++k) {
        const double inv = 1.0 / ray.direction[k];
        double a = (b.lo[k] - ray.origin[k]) * inv, c = (b.hi[k] - ray.origin[k]) * inv;
        if (std::isnan(a) || std::isnan(c)) { // direction 0 and origin on the slab plane
            if (ray.origin[k] < b.lo[k] || ray.origin[k] > b.hi[k])
                return false;
            continue;
        }
        if (a > c)
            std::swap(a, c);
        t0 = std::max(t0, a);
        t1 = std::min(t1, c);
        if (t0 > t1)
            return false;
    }
    return true;
}

// Moeller-Trumbore in double.
std::optional<double> triangleHit(const ReferenceIntersector::Triangle& tri, const core::Ray& ray) {
    const glm::dvec3 e1 = tri.b - tri.a, e2 = tri.c - tri.a;
    const glm::dvec3 p = glm::cross(ray.direction, e2);
    const double det = glm::dot(e1, p);
    if (det == 0)
        return std::nullopt;
    const glm::dvec3 s = ray.origin - tri.a;
    const double u = glm::dot(s, p) / det;
    if (u < 0 || u > 1)
        return std::nullopt;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(ray.direction, q) / det;
    if (v < 0 || u + v > 1)
        return std::nullopt;
    return glm::dot(e2, q) / det;
}

} // namespace

ReferenceIntersector::ReferenceIntersector(const core::Scene& scene, double tolerance)
    : m_tolerance(tolerance > 0 ? tolerance : kReferenceToleranceFraction * sceneSize(scene)) {
    m_surfaces.reserve(scene.patches.size()); // the nets point into it
    for (size_t index = 0; index < scene.patches.size(); ++index) {
        m_surfaces.push_back(core::clamped(scene.patches[index].surface));
        const core::BSplineSurface& surface = m_surfaces.back();
        const auto [u0, u1] = surface.domain(core::ParamDir::U);
        const auto [v0, v1] = surface.domain(core::ParamDir::V);
        m_regions.emplace_back(scene.patches[index].trims, u0, u1, v0, v1);
        m_trimTolerances.push_back(trimTolerance(scene.patches[index], m_tolerance));
        for (reference::Piece& piece : reference::piecesOf(surface, int(index)))
            m_pieces.push_back(std::move(piece));
    }
    const core::Bounds bounds = scene.bounds();
    if (!bounds.empty()) {
        const glm::dvec3 hi = glm::max(glm::abs(bounds.lo), glm::abs(bounds.hi));
        m_magnitude = std::max({hi.x, hi.y, hi.z});
    }
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const core::Mesh& mesh = scene.meshes[m].mesh;
        if (mesh.kind == core::Mesh::Kind::Polyline)
            continue;
        const std::vector<uint32_t> indices = mesh.triangleIndices();
        for (size_t k = 0; k + 2 < indices.size(); k += 3)
            m_triangles.push_back({mesh.positions[indices[k]], mesh.positions[indices[k + 1]],
                                   mesh.positions[indices[k + 2]], int(m)});
        m_triangleBounds.add(mesh.bounds());
    }
}

ReferenceIntersector::~ReferenceIntersector() = default;
size_t ReferenceIntersector::pieceCount() const {
    return m_pieces.size();
}
ReferenceIntersector::ReferenceIntersector(ReferenceIntersector&&) noexcept = default;

std::optional<ReferenceHit> ReferenceIntersector::nearest(const core::Ray& ray, double tMin,
                                                          double tMax,
                                                          ReferenceStats* stats) const {
    std::optional<ReferenceHit> best;
    if (stats)
        ++stats->rays;
    // Plain triangles first: exact in double, and they tighten tMax for the patches.
    if (!m_triangles.empty() && slabHits(m_triangleBounds, ray, tMin, tMax))
        for (const Triangle& tri : m_triangles)
            if (const auto t = triangleHit(tri, ray); t && *t > tMin && *t < tMax) {
                tMax = *t;
                best = ReferenceHit{*t, -1, tri.mesh, 0, 0, true,
                                    glm::normalize(glm::cross(tri.b - tri.a, tri.c - tri.a))};
            }
    std::vector<const reference::Piece*> nets;
    for (const reference::Piece& piece : m_pieces)
        if (slabHits(piece.bounds, ray, tMin - m_tolerance, tMax + m_tolerance))
            nets.push_back(&piece);
    // Far from the origin double cannot resolve the scene-relative tolerance: grow it with
    // the coordinates' magnitude.
    const glm::dvec3 a = glm::abs(ray.origin);
    const double tolerance = std::max(
        m_tolerance, 64 * std::numeric_limits<double>::epsilon() * std::max({a.x, a.y, a.z, m_magnitude}));
    size_t boxes = 0;
    // A root in a trimmed-out part is no hit: look again beyond it (a few tolerances on, so
    // the same root is not found twice).
    double from = tMin;
    for (int attempt = 0; attempt < 256; ++attempt) {
        const auto hit = reference::nearestRoot(nets, ray, from, tMax, tolerance, &boxes);
        if (!hit)
            break;
        const int patch = nets[hit->piece]->patch;
        if (m_regions[size_t(patch)].contains(hit->u, hit->v) || nearTrim(patch, hit->u, hit->v)) {
            best = ReferenceHit{hit->t, patch, -1, hit->u, hit->v, hit->certain, {}};
            break;
        }
        from = hit->t + 4 * tolerance;
    }
    if (stats)
        stats->boxes += boxes;
    return best;
}

bool ReferenceIntersector::nearTrim(int patch, double u, double v) const {
    if (!m_regions[size_t(patch)].trimmed())
        return false;
    const core::SurfacePoint p =
        core::evaluate(core::EvaluatorKind::DeBoor, m_surfaces[size_t(patch)], u, v);
    return m_regions[size_t(patch)].containsWithin(u, v, p.du, p.dv, m_trimTolerances[size_t(patch)]);
}

} // namespace render
