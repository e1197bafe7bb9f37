#include "patchwork/core/SharedEdges.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace core {

namespace {

struct Edge {
    std::vector<glm::dvec3> points;
    std::vector<double> weights;
    std::vector<double> knots; // along the edge, normalised to [0, 1] over the domain
};

// Edges 0, 1 run along v (u fixed), edges 2, 3 along u.
ParamDir along(int edge) {
    return edge < 2 ? ParamDir::V : ParamDir::U;
}

Edge edgeOf(const BSplineSurface& s, int edge) {
    Edge e;
    const int nu = s.count(ParamDir::U), nv = s.count(ParamDir::V);
    const ParamDir dir = along(edge);
    const int n = dir == ParamDir::V ? nv : nu;
    for (int k = 0; k < n; ++k) {
        const int i = dir == ParamDir::V ? (edge == 0 ? 0 : nu - 1) : k;
        const int j = dir == ParamDir::V ? k : (edge == 2 ? 0 : nv - 1);
        e.points.push_back(s.point(i, j));
        e.weights.push_back(s.weight(i, j));
    }
    const auto [lo, hi] = s.domain(dir);
    for (double t : s.knots(dir))
        e.knots.push_back((t - lo) / (hi - lo));
    return e;
}

// Only clamped edges are the curve of their boundary points alone.
bool clampedAt(const BSplineSurface& s, int edge) {
    const ParamDir across = edge < 2 ? ParamDir::U : ParamDir::V;
    const auto& k = s.knots(across);
    const int p = s.degree(across);
    const bool low = edge == 0 || edge == 2;
    for (int m = 0; m <= p; ++m)
        if ((low ? k[m] : k[k.size() - 1 - m]) != (low ? k[0] : k.back()))
            return false;
    return true;
}

bool sameEdge(const Edge& a, const Edge& b, bool reversed, double tolerance) {
    if (a.points.size() != b.points.size() || a.knots.size() != b.knots.size())
        return false;
    const size_t n = a.points.size(), m = a.knots.size();
    for (size_t k = 0; k < n; ++k) {
        const size_t l = reversed ? n - 1 - k : k;
        if (glm::length(a.points[k] - b.points[l]) > tolerance ||
            std::abs(a.weights[k] * b.weights[0] - b.weights[l] * a.weights[0]) >
                1e-12 * a.weights[k] * b.weights[0])
            return false;
    }
    for (size_t k = 0; k < m; ++k) {
        const double kb = reversed ? 1.0 - b.knots[m - 1 - k] : b.knots[k];
        if (std::abs(a.knots[k] - kb) > 1e-12)
            return false;
    }
    return true;
}

std::vector<double>& linesAlong(PatchGrid& g, int edge) {
    return along(edge) == ParamDir::V ? g.vs : g.us;
}

} // namespace

std::vector<SharedEdge> findSharedEdges(const std::vector<PatchGrid>& grids, double tolerance) {
    std::vector<SharedEdge> shared;
    for (size_t a = 0; a < grids.size(); ++a)
        for (size_t b = a + 1; b < grids.size(); ++b)
            for (int ea = 0; ea < 4; ++ea) {
                if (!clampedAt(*grids[a].surface, ea))
                    continue;
                const Edge edgeA = edgeOf(*grids[a].surface, ea);
                for (int eb = 0; eb < 4; ++eb) {
                    if (!clampedAt(*grids[b].surface, eb))
                        continue;
                    const Edge edgeB = edgeOf(*grids[b].surface, eb);
                    for (bool reversed : {false, true})
                        if (sameEdge(edgeA, edgeB, reversed, tolerance)) {
                            shared.push_back({a, b, ea, eb, reversed});
                            break;
                        }
                }
            }
    return shared;
}

void mergeSharedEdgeLines(std::vector<PatchGrid>& grids, const std::vector<SharedEdge>& edges) {
    // Lines spread along chains of patches: repeat until nothing changes.
    for (bool changed = true; changed;) {
        changed = false;
        for (const SharedEdge& e : edges)
            for (int side = 0; side < 2; ++side) {
                PatchGrid& from = grids[side == 0 ? e.a : e.b];
                PatchGrid& to = grids[side == 0 ? e.b : e.a];
                const int edgeFrom = side == 0 ? e.edgeA : e.edgeB;
                const int edgeTo = side == 0 ? e.edgeB : e.edgeA;
                const auto [f0, f1] = from.surface->domain(along(edgeFrom));
                const auto [t0, t1] = to.surface->domain(along(edgeTo));
                std::vector<double>& target = linesAlong(to, edgeTo);
                for (double t : linesAlong(from, edgeFrom)) {
                    double x = (t - f0) / (f1 - f0);
                    if (e.reversed)
                        x = 1.0 - x;
                    const double mapped = std::clamp(t0 + x * (t1 - t0), t0, t1);
                    // Already there (to rounding): keep the grid's own value.
                    const auto near = std::lower_bound(target.begin(), target.end(),
                                                       mapped - 1e-12 * (t1 - t0));
                    if (near != target.end() && std::abs(*near - mapped) <= 1e-12 * (t1 - t0))
                        continue;
                    target.insert(near, mapped);
                    changed = true;
                }
            }
    }
}

} // namespace core
