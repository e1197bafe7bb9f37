// How far a trimmed tessellation's flat triangles stray from the surface (see Internal.h).
#include "Internal.h"

#include "patchwork/core/Evaluator.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <climits>
#include <cmath>

namespace tessellation {
namespace {

// The index of the grid line at exactly `x`, or -1: a vertex the triangulation took from the
// grid, not from a trim curve.
long lineAt(const std::vector<double>& lines, double x) {
    const auto it = std::lower_bound(lines.begin(), lines.end(), x);
    return it != lines.end() && *it == x ? long(it - lines.begin()) : -1;
}

// Three corners of one grid cell: a triangle the grid's proven bound already covers (either
// diagonal: the bilinear patch strays from both by the same quarter twist).
bool cellTriangle(const glm::dvec2 (&uv)[3], const std::vector<double>& us, const std::vector<double>& vs) {
    long iLo = LONG_MAX, iHi = -1, jLo = LONG_MAX, jHi = -1;
    for (const glm::dvec2& p : uv) {
        const long i = lineAt(us, p.x), j = lineAt(vs, p.y);
        if (i < 0 || j < 0)
            return false;
        iLo = std::min(iLo, i), iHi = std::max(iHi, i);
        jLo = std::min(jLo, j), jHi = std::max(jHi, j);
    }
    return iHi - iLo <= 1 && jHi - jLo <= 1;
}

} // namespace

Straying strayingPoints(const core::BSplineSurface& surface, const PlaneTriangulation& plane,
                        const std::vector<core::SurfacePoint>& at, const std::vector<double>& us,
                        const std::vector<double>& vs, double tolerance, core::EvaluatorKind evaluator) {
    // The centroid, the points halfway from it to each corner and points just inside the
    // edges' midpoints: a triangle laid straight across a curved surface strays most inside and
    // along its long edges, where no vertex sees it. Inside, not on the edges: a vertex on a
    // loop's chord would not split it (the chord is a constraint; how far it strays is the
    // loop sampling's to bound), one beside it does split the triangles there.
    static constexpr double kSamples[7][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3}, {2.0 / 3, 1.0 / 6, 1.0 / 6},
                                              {1.0 / 6, 2.0 / 3, 1.0 / 6}, {1.0 / 6, 1.0 / 6, 2.0 / 3},
                                              {0.45, 0.45, 0.1},           {0.1, 0.45, 0.45},
                                              {0.45, 0.1, 0.45}};
    Straying out;
    for (size_t t = 0; t + 2 < plane.indices.size(); t += 3) {
        const uint32_t k[3] = {plane.indices[t], plane.indices[t + 1], plane.indices[t + 2]};
        const glm::dvec2 uv[3] = {plane.vertices[k[0]], plane.vertices[k[1]], plane.vertices[k[2]]};
        if (cellTriangle(uv, us, vs))
            continue;
        double worst = 0;
        glm::dvec2 worstAt{};
        for (const auto& w : kSamples) {
            const glm::dvec2 p = w[0] * uv[0] + w[1] * uv[1] + w[2] * uv[2];
            const glm::dvec3 flat =
                w[0] * at[k[0]].position + w[1] * at[k[1]].position + w[2] * at[k[2]].position;
            const double d = glm::length(core::evaluate(evaluator, surface, p.x, p.y).position - flat);
            if (d > worst)
                worst = d, worstAt = p;
        }
        out.deviation = std::max(out.deviation, worst);
        if (worst > tolerance)
            out.points.push_back(worstAt);
    }
    return out;
}

} // namespace tessellation
