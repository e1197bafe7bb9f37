#include "patchwork/tessellation/PatchTessellation.h"

#include "Internal.h"

#include "patchwork/core/Trim.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>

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
                                      double tolerance, core::EvaluatorKind evaluator) {
    TrimmedTessellation result;
    if (loops.empty() || us.size() < 2 || vs.size() < 2) {
        result.mesh = core::tessellateGrid(surface, us, vs, evaluator);
        return result;
    }
    if (!(tolerance > 0))
        tolerance = std::max(core::deviationBound(surface, us, vs), 1e-4 * patchSize(surface));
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

    const PlaneTriangulation plane = triangulateRegion(inside, constraints);
    core::TriangleMesh& mesh = result.mesh;
    mesh.indices = plane.indices;
    mesh.positions.reserve(plane.vertices.size());
    mesh.normals.reserve(plane.vertices.size());
    mesh.uvs.reserve(plane.vertices.size());
    for (glm::dvec2 uv : plane.vertices) {
        // A crossing CGAL constructed may round a hair outside the domain.
        uv = {std::clamp(uv.x, u0, u1), std::clamp(uv.y, v0, v1)};
        const core::SurfacePoint sp = core::evaluate(evaluator, surface, uv.x, uv.y);
        mesh.positions.push_back(sp.position);
        mesh.normals.push_back(core::unitNormal(evaluator, surface, uv.x, uv.y, sp));
        mesh.uvs.push_back(uv);
    }
    return result;
}

core::TriangleMesh tessellateGridTrimmed(const core::BSplineSurface& surface,
                                         const std::vector<core::TrimLoop>& loops,
                                         const std::vector<double>& us,
                                         const std::vector<double>& vs, double tolerance,
                                         core::EvaluatorKind evaluator) {
    if (loops.empty())
        return core::tessellateGrid(surface, us, vs, evaluator);
    return tessellateTrimmed(surface, loops, us, vs, tolerance, evaluator).mesh;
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
