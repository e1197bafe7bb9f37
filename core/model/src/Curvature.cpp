#include "patchwork/core/Curvature.h"

#include "BasisFunctions.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace core {

namespace {

using detail::kMaxSplineOrder;

// N[n][r] = the n-th derivative of N_{k-p+r,p} at t, n = 0..2 (Piegl & Tiller A2.3).
void basisDerivatives(const double* knots, int p, int k, double t, double N[3][kMaxSplineOrder]) {
    double ndu[kMaxSplineOrder][kMaxSplineOrder];
    detail::basisTable(knots, p, k, t, ndu);
    for (int r = 0; r <= p; ++r) {
        N[0][r] = ndu[r][p];
        N[1][r] = N[2][r] = 0.0;
    }
    const int n = std::min(2, p);
    double a[2][kMaxSplineOrder];
    for (int r = 0; r <= p; ++r) {
        int s1 = 0, s2 = 1;
        a[0][0] = 1.0;
        for (int m = 1; m <= n; ++m) {
            double d = 0.0;
            const int rk = r - m, pk = p - m;
            if (r >= m) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                d = a[s2][0] * ndu[rk][pk];
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = r - 1 <= pk ? m - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                d += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][m] = -a[s1][m - 1] / ndu[pk + 1][r];
                d += a[s2][m] * ndu[r][pk];
            }
            N[m][r] = d;
            std::swap(s1, s2);
        }
    }
    double factor = p;
    for (int m = 1; m <= n; ++m) {
        for (int r = 0; r <= p; ++r)
            N[m][r] *= factor;
        factor *= p - m;
    }
}

// Homogeneous partials A, Au, Av, Auu, Auv, Avv of the weighted net -> the surface's own.
SurfaceDerivatives fromHomogeneous(const glm::dvec4 h[6], bool rational) {
    const glm::dvec4 &A = h[0], &Au = h[1], &Av = h[2], &Auu = h[3], &Auv = h[4], &Avv = h[5];
    if (!rational)
        return {glm::dvec3(A), glm::dvec3(Au), glm::dvec3(Av), glm::dvec3(Auu), glm::dvec3(Auv), glm::dvec3(Avv)};
    // S = A / w, differentiated twice (the quotient rule in full).
    const double iw = 1.0 / A.w;
    const glm::dvec3 S = glm::dvec3(A) * iw;
    const glm::dvec3 Su = (glm::dvec3(Au) - Au.w * S) * iw;
    const glm::dvec3 Sv = (glm::dvec3(Av) - Av.w * S) * iw;
    const glm::dvec3 Suu = (glm::dvec3(Auu) - 2.0 * Au.w * Su - Auu.w * S) * iw;
    const glm::dvec3 Suv = (glm::dvec3(Auv) - Au.w * Sv - Av.w * Su - Auv.w * S) * iw;
    const glm::dvec3 Svv = (glm::dvec3(Avv) - 2.0 * Av.w * Sv - Avv.w * S) * iw;
    return {S, Su, Sv, Suu, Suv, Svv};
}

glm::dvec4 weighted(const BSplineSurface& s, int idx) {
    const double w = s.isRational() ? s.weights()[size_t(idx)] : 1.0;
    return glm::dvec4(s.points()[size_t(idx)] * w, w);
}

// One direction of de Boor stopped two levels short: the curve of `pts` (p + 1 points of span
// k, degree p) reduced to level p - 2, then value, first and second derivative at t from the
// three points left (for p < 2 the missing orders are zero).
struct CurveJet {
    glm::dvec4 c, d1, d2;
};
CurveJet deBoorJet(glm::dvec4* pts, const double* U, int p, int k, double t) {
    // Levels 1..p-2 in place (pts is overwritten): pts[c] for c = r..p.
    for (int r = 1; r <= p - 2; ++r)
        for (int c = p; c >= r; --c) {
            const int i = k - p + c;
            const double a = (t - U[i]) / (U[i + p + 1 - r] - U[i]);
            pts[size_t(c)] = (1.0 - a) * pts[size_t(c - 1)] + a * pts[size_t(c)];
        }
    if (p == 0)
        return {pts[0], glm::dvec4(0.0), glm::dvec4(0.0)};
    if (p == 1) {
        const double a = (t - U[k]) / (U[k + 1] - U[k]);
        return {(1.0 - a) * pts[0] + a * pts[1], (pts[1] - pts[0]) / (U[k + 1] - U[k]), glm::dvec4(0.0)};
    }
    // Level p-2 leaves R0, R1, R2 = pts[p-2..p]; the last two levels are a quadratic in t over
    // the knots t_{k-1}, t_k, t_{k+1}, t_{k+2}.
    const glm::dvec4 R0 = pts[size_t(p - 2)], R1 = pts[size_t(p - 1)], R2 = pts[size_t(p)];
    const double a0 = (t - U[k - 1]) / (U[k + 1] - U[k - 1]);
    const double a1 = (t - U[k]) / (U[k + 2] - U[k]);
    const glm::dvec4 Q0 = (1.0 - a0) * R0 + a0 * R1, Q1 = (1.0 - a1) * R1 + a1 * R2;
    const double b = (t - U[k]) / (U[k + 1] - U[k]);
    const glm::dvec4 D0 = (R1 - R0) / (U[k + 1] - U[k - 1]), D1 = (R2 - R1) / (U[k + 2] - U[k]);
    return {(1.0 - b) * Q0 + b * Q1, double(p) * (Q1 - Q0) / (U[k + 1] - U[k]),
            double(p) * double(p - 1) * (D1 - D0) / (U[k + 1] - U[k])};
}

} // namespace

SurfaceDerivatives evaluateDerivativesBasis(const BSplineSurface& s, double u, double v) {
    const int p = s.degree(ParamDir::U), q = s.degree(ParamDir::V);
    const int nu = s.count(ParamDir::U);
    const auto [cu, cv, ku, kv] = detail::locateSpans(s, u, v);
    u = cu, v = cv;
    const auto& uk = s.knots(ParamDir::U);
    const auto& vk = s.knots(ParamDir::V);
    double Nu[3][kMaxSplineOrder], Nv[3][kMaxSplineOrder];
    basisDerivatives(uk.data(), p, ku, u, Nu);
    basisDerivatives(vk.data(), q, kv, v, Nv);
    glm::dvec4 h[6] = {};
    for (int j = 0; j <= q; ++j) {
        glm::dvec4 row[3] = {};
        for (int i = 0; i <= p; ++i) {
            const glm::dvec4 P = weighted(s, (ku - p + i) + (kv - q + j) * nu);
            for (int m = 0; m < 3; ++m)
                row[m] += Nu[m][i] * P;
        }
        h[0] += Nv[0][j] * row[0];
        h[1] += Nv[0][j] * row[1];
        h[2] += Nv[1][j] * row[0];
        h[3] += Nv[0][j] * row[2];
        h[4] += Nv[1][j] * row[1];
        h[5] += Nv[2][j] * row[0];
    }
    return fromHomogeneous(h, s.isRational());
}

SurfaceDerivatives evaluateDerivativesDeBoor(const BSplineSurface& s, double u, double v) {
    const int p = s.degree(ParamDir::U), q = s.degree(ParamDir::V);
    const int nu = s.count(ParamDir::U);
    const auto [cu, cv, ku, kv] = detail::locateSpans(s, u, v);
    u = cu, v = cv;
    const auto& uk = s.knots(ParamDir::U);
    const auto& vk = s.knots(ParamDir::V);
    // Along u, each row of the span's q + 1 rows to its value and two derivatives; then along v,
    // each of those three columns the same way.
    // Fixed arrays: no allocation per call (this runs per pixel in analysis renders).
    glm::dvec4 values[kMaxSplineOrder], firsts[kMaxSplineOrder], seconds[kMaxSplineOrder], row[kMaxSplineOrder];
    for (int j = 0; j <= q; ++j) {
        for (int i = 0; i <= p; ++i)
            row[i] = weighted(s, (ku - p + i) + (kv - q + j) * nu);
        const CurveJet jet = deBoorJet(row, uk.data(), p, ku, u);
        values[j] = jet.c, firsts[j] = jet.d1, seconds[j] = jet.d2;
    }
    const CurveJet c0 = deBoorJet(values, vk.data(), q, kv, v);
    const CurveJet c1 = deBoorJet(firsts, vk.data(), q, kv, v);
    const CurveJet c2 = deBoorJet(seconds, vk.data(), q, kv, v);
    const glm::dvec4 h[6] = {c0.c, c1.c, c0.d1, c2.c, c1.d1, c0.d2};
    return fromHomogeneous(h, s.isRational());
}

Curvature curvature(const SurfaceDerivatives& d) {
    Curvature c;
    const glm::dvec3 cross = glm::cross(d.du, d.dv);
    const double length = glm::length(cross);
    if (!(length > 1e-14 * glm::length(d.du) * glm::length(d.dv)) || length == 0)
        return c;
    c.regular = true;
    c.normal = cross / length;
    const double E = glm::dot(d.du, d.du), F = glm::dot(d.du, d.dv), G = glm::dot(d.dv, d.dv);
    const double L = glm::dot(d.duu, c.normal), M = glm::dot(d.duv, c.normal), N = glm::dot(d.dvv, c.normal);
    const double det = E * G - F * F;
    c.gaussian = (L * N - M * M) / det;
    c.mean = (E * N - 2 * F * M + G * L) / (2 * det);
    const double spread = std::sqrt(std::max(0.0, c.mean * c.mean - c.gaussian));
    c.maximum = c.mean + spread;
    c.minimum = c.mean - spread;
    return c;
}

} // namespace core
