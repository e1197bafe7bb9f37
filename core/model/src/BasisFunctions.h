#pragma once
// What every evaluator does first: clamp (u, v) into the domain and find the knot spans; and the
// triangular table of Cox-de Boor values both basis-function evaluators build (Piegl & Tiller
// A2.2), from which each takes the derivatives it needs (A2.3).
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/Evaluator.h"

#include <algorithm>

namespace core::detail {

constexpr int kMaxSplineOrder = kMaxDegree + 1;

// (u, v) clamped into the surface's domain and the knot spans that hold them.
struct SpanLocation {
    double u, v;
    int ku, kv;
};
inline SpanLocation locateSpans(const BSplineSurface& s, double u, double v) {
    const int p = s.degree(ParamDir::U), q = s.degree(ParamDir::V);
    const int nu = s.count(ParamDir::U), nv = s.count(ParamDir::V);
    const auto& uk = s.knots(ParamDir::U);
    const auto& vk = s.knots(ParamDir::V);
    u = std::clamp(u, uk[size_t(p)], uk[size_t(nu)]);
    v = std::clamp(v, vk[size_t(q)], vk[size_t(nv)]);
    return {u, v, findSpan(uk, p, nu, u), findSpan(vk, q, nv, v)};
}

// ndu[r][j] (r <= j): the basis values of degree j at t on span k; ndu[j][r] (j > r): the knot
// differences A2.3 divides by. Degree p, so ndu[r][p] = N_{k-p+r,p}(t).
inline void basisTable(const double* knots, int p, int k, double t, double ndu[kMaxSplineOrder][kMaxSplineOrder]) {
    double left[kMaxSplineOrder], right[kMaxSplineOrder];
    ndu[0][0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = t - knots[k + 1 - j];
        right[j] = knots[k + j] - t;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];
            const double temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
}

} // namespace core::detail
