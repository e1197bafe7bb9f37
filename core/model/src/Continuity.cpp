#include "patchwork/core/Continuity.h"

#include "patchwork/core/Bounds.h"
#include "patchwork/core/Curvature.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace core {

std::string edgeName(int edge) {
    static const char* names[] = {"u0", "u1", "v0", "v1"};
    return names[std::clamp(edge, 0, 3)];
}

namespace {

// The edge as a curve s in [0, 1] -> (u, v), and the direction pointing into the patch.
struct Edge {
    const BSplineSurface* s;
    int edge;
    glm::dvec2 uv(double t) const {
        const auto [u0, u1] = s->domain(ParamDir::U);
        const auto [v0, v1] = s->domain(ParamDir::V);
        switch (edge) {
        case 0:
            return {u0, v0 + t * (v1 - v0)};
        case 1:
            return {u1, v0 + t * (v1 - v0)};
        case 2:
            return {u0 + t * (u1 - u0), v0};
        default:
            return {u0 + t * (u1 - u0), v1};
        }
    }
    SurfaceDerivatives at(double t) const {
        const glm::dvec2 p = uv(t);
        return evaluateDerivativesDeBoor(*s, p.x, p.y);
    }
    glm::dvec3 point(double t) const { return at(t).position; }
    // d/dt of the edge, and the derivative across it pointing into the patch.
    glm::dvec3 along(const SurfaceDerivatives& d) const {
        const auto [u0, u1] = s->domain(ParamDir::U);
        const auto [v0, v1] = s->domain(ParamDir::V);
        return edge < 2 ? d.dv * (v1 - v0) : d.du * (u1 - u0);
    }
    glm::dvec3 inward(const SurfaceDerivatives& d) const {
        switch (edge) {
        case 0:
            return d.du;
        case 1:
            return -d.du;
        case 2:
            return d.dv;
        default:
            return -d.dv;
        }
    }
};

// The edge's points at t = k / kSamples, k = 0 .. kSamples.
constexpr int kSamples = 32;
using EdgeSamples = std::array<glm::dvec3, kSamples + 1>;

// The parameter on `e` nearest to p: the best of its samples, then Newton on the squared
// distance.
double closest(const Edge& e, const EdgeSamples& samples, const glm::dvec3& p) {
    double best = 0, bestDistance = 1e300;
    for (int k = 0; k <= kSamples; ++k) {
        const double d = glm::length(samples[size_t(k)] - p);
        if (d < bestDistance)
            bestDistance = d, best = k / double(kSamples);
    }
    for (int it = 0; it < 20; ++it) {
        const SurfaceDerivatives d = e.at(best);
        const glm::dvec3 c = d.position - p, t1 = e.along(d);
        const auto [u0, u1] = e.s->domain(ParamDir::U);
        const auto [v0, v1] = e.s->domain(ParamDir::V);
        const glm::dvec3 t2 = e.edge < 2 ? d.dvv * (v1 - v0) * (v1 - v0) : d.duu * (u1 - u0) * (u1 - u0);
        const double g = glm::dot(c, t1), h = glm::dot(t1, t1) + glm::dot(c, t2);
        if (!(h > 0))
            break;
        const double next = std::clamp(best - g / h, 0.0, 1.0);
        if (std::abs(next - best) < 1e-15)
            break;
        best = next;
    }
    return best;
}

// The normal curvature across the edge: in the direction in the tangent plane perpendicular
// to the edge, with the sign taken against `normal`.
double acrossCurvature(const Edge& e, const SurfaceDerivatives& d, const glm::dvec3& normal) {
    const glm::dvec3 t = glm::normalize(e.along(d));
    const glm::dvec3 n = glm::normalize(glm::cross(d.du, d.dv));
    const glm::dvec3 w = glm::normalize(glm::cross(n, t)); // perpendicular to the edge
    // w = a Su + b Sv; the normal curvature is II(w) / I(w) with I(w) = 1.
    const double E = glm::dot(d.du, d.du), F = glm::dot(d.du, d.dv), G = glm::dot(d.dv, d.dv);
    const double wu = glm::dot(w, d.du), wv = glm::dot(w, d.dv), det = E * G - F * F;
    const double a = (G * wu - F * wv) / det, b = (E * wv - F * wu) / det;
    const double k = a * a * glm::dot(d.duu, n) + 2 * a * b * glm::dot(d.duv, n) + b * b * glm::dot(d.dvv, n);
    return glm::dot(n, normal) < 0 ? -k : k;
}

} // namespace

std::vector<EdgeContinuity> analyzeContinuity(const std::vector<const BSplineSurface*>& surfaces,
                                              const ContinuityTolerances& tol, int stations,
                                              const std::atomic<bool>* cancel) {
    auto cancelled = [cancel] { return cancel && cancel->load(std::memory_order_relaxed); };
    Bounds all;
    for (const auto* s : surfaces)
        for (const auto& p : s->points())
            all.add(p);
    const double size = all.empty() ? 1.0 : std::max(glm::length(all.extent()), 1e-300);
    // Every edge sampled once; degenerate ones (a pole, a collapsed side) skipped.
    struct Sampled {
        Edge e;
        size_t patch;
        EdgeSamples samples;
        Bounds box; // of the samples
    };
    std::vector<Sampled> edges;
    for (size_t i = 0; i < surfaces.size(); ++i)
        for (int k = 0; k < 4; ++k) {
            if (cancelled())
                return {};
            Sampled s{{surfaces[i], k}, i, {}, {}};
            for (int j = 0; j <= kSamples; ++j) {
                s.samples[size_t(j)] = s.e.point(j / double(kSamples));
                s.box.add(s.samples[size_t(j)]);
            }
            if (glm::length(s.box.extent()) > tol.match * size)
                edges.push_back(s);
        }
    const double match = tol.match * size;
    // Edges coincide when nine points of each along it lie within `match` of the other.
    auto near = [&](const Sampled& from, const Sampled& to) {
        for (int j = 0; j <= kSamples; j += kSamples / 8) {
            const glm::dvec3& p = from.samples[size_t(j)];
            if (glm::length(to.e.point(closest(to.e, to.samples, p)) - p) > match)
                return false;
        }
        return true;
    };
    // The pairs whose boxes (grown by `match`) overlap, by a sweep along x: sorted by the
    // boxes' low x, an edge meets only those starting before its own box ends. In the order
    // of the edges (then the results keep it).
    std::vector<size_t> byLow(edges.size());
    for (size_t k = 0; k < byLow.size(); ++k)
        byLow[k] = k;
    std::sort(byLow.begin(), byLow.end(),
              [&](size_t a, size_t b) { return edges[a].box.lo.x < edges[b].box.lo.x; });
    const glm::dvec3 slack(match);
    std::vector<std::pair<size_t, size_t>> candidates;
    for (size_t i = 0; i < byLow.size(); ++i) {
        if (cancelled())
            return {};
        for (size_t j = i + 1; j < byLow.size(); ++j) {
            const Bounds &A = edges[byLow[i]].box, &B = edges[byLow[j]].box;
            if (B.lo.x - match > A.hi.x)
                break; // and so does every later one
            if (glm::any(glm::greaterThan(A.lo - slack, B.hi)) ||
                glm::any(glm::greaterThan(B.lo - slack, A.hi)))
                continue;
            candidates.emplace_back(std::min(byLow[i], byLow[j]), std::max(byLow[i], byLow[j]));
        }
    }
    std::sort(candidates.begin(), candidates.end());
    std::vector<EdgeContinuity> out;
    for (const auto& [x, y] : candidates) {
        if (cancelled())
            return {};
        const Sampled &A = edges[x], &B = edges[y];
        if (!near(A, B) || !near(B, A))
            continue;
        EdgeContinuity c{A.patch, B.patch, A.e.edge, B.e.edge,
                         glm::dot(A.samples[kSamples] - A.samples[0],
                                  B.samples[kSamples] - B.samples[0]) < 0};
        for (int k = 0; k < stations; ++k) {
            const double t = (k + 0.5) / stations; // away from the corners, where edges meet others
            const SurfaceDerivatives da = A.e.at(t);
            const double tb = closest(B.e, B.samples, da.position);
            const SurfaceDerivatives db = B.e.at(tb);
            c.gap = std::max(c.gap, glm::length(da.position - db.position));
            // The crease: the directions into each patch, across the edge, should be opposite.
            const glm::dvec3 edge = glm::normalize(A.e.along(da));
            auto across = [&](const Edge& e, const SurfaceDerivatives& d) {
                glm::dvec3 v = e.inward(d);
                v -= glm::dot(v, edge) * edge;
                return glm::normalize(v);
            };
            // atan2, not acos: acos near 1 cannot tell angles below 1e-8 from 0.
            const glm::dvec3 ia = across(A.e, da), ib = -across(B.e, db);
            c.angle = std::max(c.angle, std::atan2(glm::length(glm::cross(ia, ib)), glm::dot(ia, ib)));
            const glm::dvec3 na = glm::normalize(glm::cross(da.du, da.dv));
            const double ka = acrossCurvature(A.e, da, na), kb = acrossCurvature(B.e, db, na);
            c.curvatureJump = std::max(c.curvatureJump, std::abs(ka - kb));
            c.relativeCurvatureJump =
                std::max(c.relativeCurvatureJump,
                         std::abs(ka - kb) / std::max({std::abs(ka), std::abs(kb), 1.0 / size}));
        }
        c.continuity = c.gap > tol.position * size ? -1
                       : c.angle > tol.angle       ? 0
                       : c.relativeCurvatureJump > tol.curvature ? 1
                                                         : 2;
        out.push_back(c);
    }
    return out;
}

} // namespace core
