#pragma once
// A surface's fundamental forms at a point of one of its edges, from positions alone: one-sided
// stencils into the patch across the edge, five points along it, each exact for the cubic
// pieces it stays within, so what is left is rounding. Tests judge a join between two patches
// with these, not with the analyser that measured it nor the evaluator's own derivatives.
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/Evaluator.h"

#include <glm/geometric.hpp>

#include <utility>

namespace test_support {

struct EdgeForms {
    glm::dvec3 position, across, along, n; // the partials across and along the edge
    double E, F, G, L, M, N;               // in (across, along)
    // The normal curvature along tangent t (in the tangent plane), signed for normal `up`.
    double normalCurvature(const glm::dvec3& t, const glm::dvec3& up) const {
        const double p = glm::dot(t, across), q = glm::dot(t, along), det = E * G - F * F;
        const double a = (G * p - F * q) / det, b = (E * q - F * p) / det;
        const double k = (L * a * a + 2 * M * a * b + N * b * b) / (E * a * a + 2 * F * a * b + G * b * b);
        return glm::dot(n, up) > 0 ? k : -k;
    }
};

// The point at `along` (the parameter along the edge) of edge 0 (u0), 1 (u1), 2 (v0) or 3 (v1).
inline glm::dvec3 edgePoint(const core::BSplineSurface& s, int edge, double along) {
    const bool uEdge = edge < 2;
    const auto [a0, a1] = s.domain(uEdge ? core::ParamDir::U : core::ParamDir::V);
    const double at = edge % 2 == 0 ? a0 : a1;
    return core::evaluateDeBoor(s, uEdge ? at : along, uEdge ? along : at).position;
}

// The forms there.
inline EdgeForms edgeForms(const core::BSplineSurface& s, int edge, double along) {
    const bool uEdge = edge < 2;
    const auto [a0, a1] = s.domain(uEdge ? core::ParamDir::U : core::ParamDir::V);
    const auto [b0, b1] = s.domain(uEdge ? core::ParamDir::V : core::ParamDir::U);
    const double at = edge % 2 == 0 ? a0 : a1;
    const double ha = 1e-3 * (a1 - a0) * (edge % 2 == 0 ? 1 : -1), hb = 1e-3 * (b1 - b0);
    auto S = [&](double da, double db) {
        const double x = at + da, y = along + db;
        return core::evaluateDeBoor(s, uEdge ? x : y, uEdge ? y : x).position;
    };
    auto acrossAt = [&](double db) { // d/da and d2/da2, one-sided into the patch
        const glm::dvec3 f0 = S(0, db), f1 = S(ha, db), f2 = S(2 * ha, db), f3 = S(3 * ha, db);
        return std::pair((-11.0 * f0 + 18.0 * f1 - 9.0 * f2 + 2.0 * f3) / (6 * ha),
                         (2.0 * f0 - 5.0 * f1 + 4.0 * f2 - f3) / (ha * ha));
    };
    auto alongOf = [&](auto f) { return (f(-2 * hb) - 8.0 * f(-hb) + 8.0 * f(hb) - f(2 * hb)) / (12 * hb); };
    EdgeForms e;
    e.position = S(0, 0);
    const auto [sa, saa] = acrossAt(0);
    e.across = sa;
    e.along = alongOf([&](double db) { return S(0, db); });
    const glm::dvec3 sbb = (S(0, hb) - 2.0 * S(0, 0) + S(0, -hb)) / (hb * hb);
    const glm::dvec3 sab = alongOf([&](double db) { return acrossAt(db).first; });
    e.n = glm::normalize(glm::cross(e.across, e.along));
    e.E = glm::dot(e.across, e.across), e.F = glm::dot(e.across, e.along), e.G = glm::dot(e.along, e.along);
    e.L = glm::dot(saa, e.n), e.M = glm::dot(sab, e.n), e.N = glm::dot(sbb, e.n);
    return e;
}

// How two patches meet at a point of a's edge: the angle between their tangent planes and the
// largest relative difference of normal curvature along the edge, across it and at 45 degrees.
// b's edge point is found by a search along b's edge (nearest of 2,000, then golden section).
struct JoinMeasure {
    double gap, angle, curvature;
};
inline JoinMeasure measureJoin(const core::BSplineSurface& a, int edgeA, double along,
                               const core::BSplineSurface& b, int edgeB) {
    const EdgeForms fa = edgeForms(a, edgeA, along);
    const auto [c0, c1] = b.domain(edgeB < 2 ? core::ParamDir::V : core::ParamDir::U);
    auto distance = [&](double w) { return glm::length(edgePoint(b, edgeB, w) - fa.position); };
    double best = c0;
    for (int k = 0; k <= 2000; ++k)
        if (const double w = c0 + (c1 - c0) * k / 2000; distance(w) < distance(best))
            best = w;
    double lo = std::max(c0, best - (c1 - c0) / 2000), hi = std::min(c1, best + (c1 - c0) / 2000);
    for (int k = 0; k < 100; ++k) {
        const double m1 = lo + 0.382 * (hi - lo), m2 = lo + 0.618 * (hi - lo);
        if (distance(m1) < distance(m2))
            hi = m2;
        else
            lo = m1;
    }
    const EdgeForms fb = edgeForms(b, edgeB, 0.5 * (lo + hi));
    JoinMeasure m{glm::length(fb.position - fa.position),
                  std::acos(std::min(1.0, std::abs(glm::dot(fa.n, fb.n)))), 0};
    const glm::dvec3 t1 = glm::normalize(fa.along), t2 = glm::normalize(glm::cross(fa.n, t1));
    for (const glm::dvec3& t : {t1, t2, glm::normalize(t1 + t2)}) {
        const double ka = fa.normalCurvature(t, fa.n), kb = fb.normalCurvature(t, fa.n);
        m.curvature = std::max(m.curvature, std::abs(ka - kb) / std::max(1.0, std::abs(ka)));
    }
    return m;
}

} // namespace test_support
