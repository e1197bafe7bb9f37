#include "patchwork/tessellation/PatchTessellation.h"

#include "Internal.h"

#include "patchwork/core/Trim.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <optional>
#include <cmath>

namespace tessellation {

double patchSize(const core::BSplineSurface& surface) {
    const auto& points = surface.points();
    if (points.empty())
        return 0;
    glm::dvec3 lo = points.front(), hi = points.front();
    for (const glm::dvec3& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return glm::length(hi - lo);
}

namespace {

// Rounds of measuring the triangles and adding vertices where they stray (each round halves
// what strays, or better: a triangle across a half cylinder needs four or five).
constexpr size_t kMaxRefinements = 24;
// Seven points measure a triangle, not all of it: between them it has been seen to stray 11%
// further (a 91-point grid, tests/tessellation). Refined to this share of the tolerance, what
// lies between the points stays within it.
constexpr double kMeasuredShare = 0.8;

// How much longer the surface is per unit of u than per unit of v (the mean speeds |Su|, |Sv|
// over a grid of points), as a scale for u against v rounded to a power of two.
glm::dvec2 isotropicScale(const core::BSplineSurface& surface, core::EvaluatorKind evaluator) {
    const auto [u0, u1] = surface.domain(core::ParamDir::U);
    const auto [v0, v1] = surface.domain(core::ParamDir::V);
    double su = 0, sv = 0;
    constexpr int n = 5;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const core::SurfacePoint p =
                core::evaluate(evaluator, surface, u0 + (u1 - u0) * (i + 0.5) / n, v0 + (v1 - v0) * (j + 0.5) / n);
            su += glm::length(p.du);
            sv += glm::length(p.dv);
        }
    if (!(su > 0) || !(sv > 0) || !std::isfinite(su / sv))
        return glm::dvec2(1.0);
    const int exponent = std::clamp(int(std::lround(std::log2(su / sv))), -60, 60);
    return {std::ldexp(1.0, exponent), 1.0};
}

// The width of the narrower grid cell beside line i.
double spacingAt(const std::vector<double>& lines, size_t i) {
    double w = 1e300;
    if (i > 0)
        w = std::min(w, lines[i] - lines[i - 1]);
    if (i + 1 < lines.size())
        w = std::min(w, lines[i + 1] - lines[i]);
    return w;
}

double distanceToSegment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 ab = b - a;
    const double l2 = glm::dot(ab, ab);
    const double t = l2 > 0 ? std::clamp(glm::dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * ab));
}

// Grid points closer to a trim edge than a quarter of their cell would make slivers: they are
// left out, the edge's own points stand in for them.
std::vector<char> nearTheCurves(const std::vector<double>& us, const std::vector<double>& vs,
                                const std::vector<std::vector<glm::dvec2>>& loops) {
    std::vector<char> near(us.size() * vs.size(), 0);
    for (const auto& loop : loops)
        for (size_t k = 0; k < loop.size(); ++k) {
            const glm::dvec2 a = loop[k], b = loop[(k + 1) % loop.size()];
            const glm::dvec2 lo = glm::min(a, b), hi = glm::max(a, b);
            // The widest cell any candidate can have bounds the search box.
            auto range = [](const std::vector<double>& lines, double from, double to) {
                size_t i0 = size_t(std::lower_bound(lines.begin(), lines.end(), from) - lines.begin());
                size_t i1 = size_t(std::upper_bound(lines.begin(), lines.end(), to) - lines.begin());
                return std::pair{i0 > 0 ? i0 - 1 : 0, std::min(i1 + 1, lines.size())};
            };
            const auto [i0, i1] = range(us, lo.x, hi.x);
            const auto [j0, j1] = range(vs, lo.y, hi.y);
            for (size_t j = j0; j < j1; ++j)
                for (size_t i = i0; i < i1; ++i) {
                    const double reach = 0.25 * std::min(spacingAt(us, i), spacingAt(vs, j));
                    if (distanceToSegment({us[i], vs[j]}, a, b) < reach)
                        near[i + j * us.size()] = 1;
                }
        }
    return near;
}

} // namespace

TrimmedTessellation tessellateTrimmed(const core::BSplineSurface& surface,
                                      const std::vector<core::TrimLoop>& loops,
                                      const std::vector<double>& us, const std::vector<double>& vs,
                                      double tolerance, core::EvaluatorKind evaluator,
                                      Refinement refinement) {
    TrimmedTessellation result;
    if (loops.empty() || us.size() < 2 || vs.size() < 2) {
        result.mesh = core::tessellateGrid(surface, us, vs, evaluator);
        return result;
    }
    std::optional<double> gridBound; // measured once, and only when needed: it costs
    if (!(tolerance > 0)) {
        gridBound = core::deviationBound(surface, us, vs);
        tolerance = std::max(*gridBound, 1e-4 * patchSize(surface));
    }
    SampledLoops sampled = sampleTrimLoops(surface, loops, us, vs, tolerance, 0.5, evaluator);
    result.boundaryDeviation = sampled.deviation;

    const auto [u0, u1] = surface.domain(core::ParamDir::U);
    const auto [v0, v1] = surface.domain(core::ParamDir::V);
    const bool domainCounts = std::none_of(loops.begin(), loops.end(), [](const core::TrimLoop& l) {
        return l.kind == core::TrimLoop::Kind::Outer;
    });
    const std::vector<char> near = nearTheCurves(us, vs, sampled.loops);
    std::vector<std::vector<glm::dvec2>> constraints = std::move(sampled.loops);
    if (domainCounts) { // the domain's rectangle is the outer loop: through the grid's edge points
        std::vector<glm::dvec2> rim;
        for (size_t i = 0; i + 1 < us.size(); ++i)
            rim.push_back({us[i], v0});
        for (size_t j = 0; j + 1 < vs.size(); ++j)
            rim.push_back({u1, vs[j]});
        for (size_t i = us.size() - 1; i > 0; --i)
            rim.push_back({us[i], v1});
        for (size_t j = vs.size() - 1; j > 0; --j)
            rim.push_back({u0, vs[j]});
        constraints.push_back(std::move(rim));
    }
    const core::TrimRegion region(loops, u0, u1, v0, v1);
    std::vector<glm::dvec2> inside;
    for (size_t j = 0; j < vs.size(); ++j)
        for (size_t i = 0; i < us.size(); ++i)
            if (!near[i + j * us.size()] && region.contains(us[i], vs[j]))
                inside.push_back({us[i], vs[j]});

    // Triangles the triangulation lays across several cells (between trim points, over a
    // curved surface the grid is coarse on) are measured inside; where one strays past the
    // tolerance a vertex goes where it strays most, until none does. A tolerance finer than the
    // grid's own bound is not refined to (its triangles with grid corners cannot get closer
    // than the cells: the caller chose the grid, as an area integration does).
    const double target = kMeasuredShare * tolerance;
    // Delaunay in (u, v) makes triangles that are well shaped there: on a surface whose u is an
    // angle (radians) and v a length (mm) they are slivers in space, standing across the
    // surface (a cylinder's wall of radius 655 triangulated to 8.7 times its area). Triangulated
    // in (u, v) scaled by the surface's speeds instead, by a power of two (exact both ways).
    const glm::dvec2 metric = isotropicScale(surface, evaluator);
    for (glm::dvec2& p : inside)
        p *= metric;
    for (auto& loop : constraints)
        for (glm::dvec2& p : loop)
            p *= metric;
    PlaneTriangulation plane;
    std::vector<core::SurfacePoint> points; // at plane.vertices: positions, then normals from them
    size_t budget = 0; // vertices added at most: a few times the first triangulation's
    for (size_t added = 0, round = 0;; ++round) {
        plane = triangulateRegion(inside, constraints);
        points.clear();
        for (glm::dvec2& uv : plane.vertices) {
            uv /= metric;
            // A crossing CGAL constructed may round a hair outside the domain.
            uv = {std::clamp(uv.x, u0, u1), std::clamp(uv.y, v0, v1)};
            points.push_back(core::evaluate(evaluator, surface, uv.x, uv.y));
        }
        if (refinement == Refinement::None)
            break;
        const Straying straying = strayingPoints(surface, plane, points, us, vs, target, evaluator);
        result.interiorDeviation = straying.deviation;
        if (straying.points.empty())
            break;
        if (round == 0) {
            if (!gridBound)
                gridBound = core::deviationBound(surface, us, vs);
            if (tolerance < *gridBound) // not to be had on this grid: left, as measured
                break;
            budget = 8 * plane.vertices.size() + 4096;
        }
        if (round == kMaxRefinements || added >= budget)
            break;
        for (const glm::dvec2& p : straying.points)
            inside.push_back(p * metric);
        added += straying.points.size();
    }
    core::TriangleMesh& mesh = result.mesh;
    mesh.indices = std::move(plane.indices);
    mesh.positions.reserve(points.size());
    mesh.normals.reserve(points.size());
    for (size_t k = 0; k < points.size(); ++k) {
        const glm::dvec2 uv = plane.vertices[k];
        mesh.positions.push_back(points[k].position);
        mesh.normals.push_back(core::unitNormal(evaluator, surface, uv.x, uv.y, points[k]));
    }
    mesh.uvs = std::move(plane.vertices);
    return result;
}

core::TriangleMesh tessellateGridTrimmed(const core::BSplineSurface& surface,
                                         const std::vector<core::TrimLoop>& loops,
                                         const std::vector<double>& us,
                                         const std::vector<double>& vs, double tolerance,
                                         core::EvaluatorKind evaluator, Refinement refinement) {
    if (loops.empty())
        return core::tessellateGrid(surface, us, vs, evaluator);
    return tessellateTrimmed(surface, loops, us, vs, tolerance, evaluator, refinement).mesh;
}

core::TriangleMesh tessellatePatch(const core::PatchObject& patch, int stepsPerSpan,
                                   core::EvaluatorKind evaluator) {
    const int steps = std::max(1, stepsPerSpan);
    return tessellateGridTrimmed(patch.surface, patch.trims,
                                 core::uniformParameters(patch.surface, core::ParamDir::U, steps),
                                 core::uniformParameters(patch.surface, core::ParamDir::V, steps),
                                 0, evaluator);
}

} // namespace tessellation
