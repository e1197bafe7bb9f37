#pragma once
// The Bezier sums behind core::evaluateBezier, for nets of points of any dimension (the direct
// method runs them on nets projected into a ray's two planes). DU, DV >= 0: the degrees are
// known when compiling and the loops unroll; -1: they are du, dv.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace core::bezier {

inline constexpr int kMaxOrder = 32; // degree + 1

// Bernstein polynomials of degree n at x, and their derivatives: degree n - 1 first (the
// derivative is n (B[i-1, n-1] - B[i, n-1])), then raised once.
template <int N>
inline void bernstein(int n, double x, double* b, double* d) {
    if constexpr (N >= 0)
        n = N;
    double lower[kMaxOrder];
    const double y = 1.0 - x;
    lower[0] = 1.0;
    for (int k = 1; k < n; ++k) {
        double saved = 0.0;
        for (int i = 0; i < k; ++i) {
            const double term = lower[i];
            lower[i] = saved + y * term;
            saved = x * term;
        }
        lower[k] = saved;
    }
    if (n == 0) {
        b[0] = 1.0;
        d[0] = 0.0;
        return;
    }
    b[0] = y * lower[0];
    d[0] = -n * lower[0];
    for (int i = 1; i < n; ++i) {
        b[i] = x * lower[i - 1] + y * lower[i];
        d[i] = n * (lower[i - 1] - lower[i]);
    }
    b[n] = x * lower[n - 1];
    d[n] = n * lower[n - 1];
}

template <class Vec>
struct Sample {
    Vec position, ds, dt;
};

// Point and partials at (s, t) of a (du + 1) x (dv + 1) net, u fastest; weights may be null.
template <int DU, int DV, class Vec>
Sample<Vec> evaluate(int du, int dv, const Vec* points, const double* weights, double s,
                     double t) {
    if constexpr (DU >= 0)
        du = DU;
    if constexpr (DV >= 0)
        dv = DV;
    double bu[kMaxOrder], dbu[kMaxOrder], bv[kMaxOrder], dbv[kMaxOrder];
    bernstein<DU>(du, s, bu, dbu);
    bernstein<DV>(dv, t, bv, dbv);
    const int nu = du + 1;
    if (!weights) {
        Sample<Vec> p{Vec(0.0), Vec(0.0), Vec(0.0)};
        for (int j = 0; j <= dv; ++j) {
            Vec row(0.0), rowU(0.0);
            const Vec* line = points + j * nu;
            for (int i = 0; i < nu; ++i) {
                row += bu[i] * line[i];
                rowU += dbu[i] * line[i];
            }
            p.position += bv[j] * row;
            p.ds += bv[j] * rowU;
            p.dt += dbv[j] * row;
        }
        return p;
    }
    // Rational: the same sums on (x w, ..., w), then the quotient rule.
    using H = glm::vec<Vec::length() + 1, double>;
    H h(0.0), hu(0.0), hv(0.0);
    for (int j = 0; j <= dv; ++j) {
        H row(0.0), rowU(0.0);
        for (int i = 0; i < nu; ++i) {
            const int k = i + j * nu;
            const H q(points[k] * weights[k], weights[k]);
            row += bu[i] * q;
            rowU += dbu[i] * q;
        }
        h += bv[j] * row;
        hu += bv[j] * rowU;
        hv += dbv[j] * row;
    }
    constexpr int L = Vec::length();
    const Vec position = Vec(h) / h[L];
    return {position, (Vec(hu) - hu[L] * position) / h[L], (Vec(hv) - hv[L] * position) / h[L]};
}

// Bicubic, biquadratic and bilinear nets unrolled; the rest at run time.
template <class Vec>
Sample<Vec> evaluateAny(int du, int dv, const Vec* points, const double* weights, double s,
                        double t) {
    if (du == 3 && dv == 3)
        return evaluate<3, 3>(du, dv, points, weights, s, t);
    if (du == 2 && dv == 2)
        return evaluate<2, 2>(du, dv, points, weights, s, t);
    if (du == 1 && dv == 1)
        return evaluate<1, 1>(du, dv, points, weights, s, t);
    return evaluate<-1, -1>(du, dv, points, weights, s, t);
}

} // namespace core::bezier
