#include "patchwork/modeling/MatchEdge.h"

#include "patchwork/modeling/PatchOperations.h"

#include "patchwork/core/Evaluator.h"
#include "patchwork/core/SurfaceEdits.h"
#include "patchwork/core/Text.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <cmath>
#include <functional>
#include <vector>

namespace modeling {

using core::BSplineSurface;
using core::ParamDir;

namespace {

// Reorientations that bring an edge to a chosen place, and their inverse.
struct Oriented {
    BSplineSurface surface;
    std::vector<std::function<BSplineSurface(const BSplineSurface&)>> undo;
};

// The patch turned so that `edge` is its u = u1 edge (toHigh) or its u = u0 edge.
Oriented orient(const BSplineSurface& s, int edge, bool toHigh) {
    Oriented o{s, {}};
    if (edge >= 2) { // a v edge: swap, then it is the same u edge
        o.surface = swapped(o.surface);
        o.undo.push_back([](const BSplineSurface& x) { return swapped(x); });
        edge -= 2;
    }
    if ((edge == 1) != toHigh) {
        o.surface = reversed(o.surface, ParamDir::U);
        o.undo.push_back([](const BSplineSurface& x) { return reversed(x, ParamDir::U); });
    }
    return o;
}

BSplineSurface restore(const Oriented& o, BSplineSurface s) {
    for (auto it = o.undo.rbegin(); it != o.undo.rend(); ++it)
        s = (*it)(s);
    return s;
}

glm::dvec4 homogeneous(const BSplineSurface& s, int i, int j) {
    const double w = s.weight(i, j);
    return {s.point(i, j) * w, w};
}

} // namespace

MatchedEdge matchEdge(const BSplineSurface& surface, int edge, const BSplineSurface& target,
                      int targetEdge, int level) {
    if (level < 0 || level > 2)
        throw core::Error::refused("match to G0, G1 or G2");
    // The moved patch with its edge at u = u1, the target with its edge at u = u0; both edges
    // then run along v, in the same direction once the target is reversed if need be.
    Oriented a = orient(surface, edge, true);
    Oriented b = orient(target, targetEdge, false);
    const double size = std::max(glm::length(a.surface.points().front() - a.surface.points().back()), 1e-300);
    auto edgePoint = [](const BSplineSurface& s, bool high, double f) {
        const auto [u0, u1] = s.domain(ParamDir::U);
        const auto [v0, v1] = s.domain(ParamDir::V);
        return core::evaluateDeBoor(s, high ? u1 : u0, v0 + f * (v1 - v0)).position;
    };
    const double same = glm::length(edgePoint(a.surface, true, 0) - edgePoint(b.surface, false, 0)) +
                        glm::length(edgePoint(a.surface, true, 1) - edgePoint(b.surface, false, 1));
    const double opposite = glm::length(edgePoint(a.surface, true, 0) - edgePoint(b.surface, false, 1)) +
                            glm::length(edgePoint(a.surface, true, 1) - edgePoint(b.surface, false, 0));
    BSplineSurface t = opposite < same ? reversed(b.surface, ParamDir::V) : b.surface;
    if (std::min(same, opposite) > 2e-2 * size)
        throw core::Error::refused(core::cat("the edges' ends are ", std::min(same, opposite) / 2,
                                             " apart: they are not the same edge"));
    // Compatible along the edge (exact), clamped across it.
    auto [A, B] = compatibleAlong(core::clamped(a.surface), core::clamped(t), ParamDir::V);
    const int p = A.degree(ParamDir::U), q = B.degree(ParamDir::U);
    const int n = A.count(ParamDir::U) - 1, m = A.count(ParamDir::V);
    if (n < level + 1)
        throw core::Error::refused(core::cat("the patch has ", n + 1, " rows of control points across the edge; G", level,
                                             " moves ", level + 1, " and must leave the far edge alone (refine it first)"));
    if (level == 2 && (p < 2 || q < 2))
        throw core::Error::refused("curvature continuity needs degree 2 or more across the edge on both patches");
    const auto& U = A.knots(ParamDir::U);
    const auto& V = B.knots(ParamDir::U);
    // End derivatives across the edge (clamped): first Q, second C2, per column j.
    const double a1 = U[size_t(n + p)] - U[size_t(n)], b1 = V[size_t(q + 1)] - V[1];
    const size_t rows = static_cast<size_t>(m);
    std::vector<glm::dvec4> P(static_cast<size_t>(n + 1) * rows), targetRow0(rows), targetQ(rows), targetC2(rows);
    double speedA = 0, speedB = 0;
    for (int j = 0; j < m; ++j) {
        for (int i = 0; i <= n; ++i)
            P[size_t(i) + size_t(j) * size_t(n + 1)] = homogeneous(A, i, j);
        const glm::dvec4 R0 = homogeneous(B, 0, j), R1 = homogeneous(B, 1, j);
        targetRow0[size_t(j)] = R0;
        targetQ[size_t(j)] = double(q) * (R1 - R0) / b1;
        if (q >= 2) {
            const glm::dvec4 R2 = homogeneous(B, 2, j);
            const double b2 = V[size_t(q + 2)] - V[2], c = V[size_t(q + 1)] - V[2];
            const glm::dvec4 Q0 = targetQ[size_t(j)], Q1 = double(q) * (R2 - R1) / b2;
            targetC2[size_t(j)] = double(q - 1) * (Q1 - Q0) / c;
        }
        speedA += glm::length(double(p) * (P[size_t(n) + size_t(j) * size_t(n + 1)] - P[size_t(n - 1) + size_t(j) * size_t(n + 1)]) / a1);
        speedB += glm::length(targetQ[size_t(j)]);
    }
    // One factor for the whole edge: A leaves the edge at its own average speed, in B's
    // direction (a constant reparametrisation, so the join stays in the spline space).
    const double lambda = speedB > 0 ? speedA / speedB : 1.0;
    for (int j = 0; j < m; ++j) {
        auto at = [&](int i) -> glm::dvec4& { return P[size_t(i) + size_t(j) * size_t(n + 1)]; };
        at(n) = targetRow0[size_t(j)];
        if (level >= 1) {
            const glm::dvec4 Qend = lambda * targetQ[size_t(j)]; // A runs towards the edge, B away
            at(n - 1) = at(n) - Qend * (a1 / double(p));
        }
        if (level >= 2) {
            const glm::dvec4 Qend = (at(n) - at(n - 1)) * (double(p) / a1);
            const double c = U[size_t(n + p - 1)] - U[size_t(n)], a2 = U[size_t(n + p - 1)] - U[size_t(n - 1)];
            const glm::dvec4 Qprev = Qend - lambda * lambda * targetC2[size_t(j)] * (c / double(p - 1));
            at(n - 2) = at(n - 1) - Qprev * (a2 / double(p));
        }
    }
    core::SurfaceData d = A.data();
    const bool rational = A.isRational() || B.isRational();
    if (rational && d.weights.empty())
        d.weights.assign(d.points.size(), 1.0);
    for (int j = 0; j < m; ++j)
        for (int i = 0; i <= n; ++i) {
            const glm::dvec4 h = P[size_t(i) + size_t(j) * size_t(n + 1)];
            const size_t idx = size_t(i) + size_t(j) * size_t(n + 1);
            if (rational) {
                if (!(h.w > 0))
                    throw core::Error::refused("matching would make a weight non-positive");
                d.points[idx] = glm::dvec3(h) / h.w;
                d.weights[idx] = h.w;
            } else {
                d.points[idx] = glm::dvec3(h);
            }
        }
    MatchedEdge out{restore(a, BSplineSurface(std::move(d))), {}};
    const auto joins = core::analyzeContinuity({&out.surface, &target});
    for (const auto& e : joins)
        if (e.a == 0 && e.b == 1 && e.edgeA == edge && e.edgeB == targetEdge)
            out.measured = e;
    return out;
}

} // namespace modeling
