// de Boor's triangle, stopped one level short in each direction. Along u, each of the q+1
// relevant rows reduces to two points A_j, B_j (level p-1); along v, the columns A and B reduce
// to A0, A1 and B0, B1. With the last-level weights a (u) and b (v):
//   S    = lerp(lerp(A0, A1, b), lerp(B0, B1, b), a)
//   S_u  = p / du_span * (lerp(B0, B1, b) - lerp(A0, A1, b))
//   S_v  = q / dv_span * lerp(A1 - A0, B1 - B0, a)
// Rational surfaces run in homogeneous coordinates, then the quotient rule.
#include "Evaluator.h"

#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <utility>

namespace core {

namespace {

constexpr int kMaxOrder = kMaxDegree + 1;

// Weights of the de Boor levels 1..P-1 for span k at t: alpha[r][c] for c = r..P, plus the
// final level's weight and the derivative factor P / (t_k+1 - t_k).
template <int P> struct LevelWeights {
    double alpha[P > 1 ? P : 1][P + 1];
    double last;
    double derivativeFactor;
};

// `recip` holds 1 / (knots[i + L] - knots[i]) at (L - 1) * m + i: no division per evaluation.
template <int P>
[[gnu::always_inline]] inline void levelWeights(const double* knots, const double* recip, size_t m,
                                                int k, double t, LevelWeights<P>& w) {
#pragma GCC unroll 8
    for (int r = 1; r < P; ++r)
#pragma GCC unroll 8
        for (int c = r; c <= P; ++c) {
            const int i = k - P + c;
            w.alpha[r][c] = (t - knots[i]) * recip[(P - r) * m + i];
        }
    w.last = (t - knots[k]) * recip[k];
    w.derivativeFactor = P * recip[k];
}

// Reduces pts[0..P] to level P-1; the two results are pts[P-1] and pts[P]. The degree is a
// template parameter so the loops unroll and the points stay in registers: with a run-time
// degree the in-place updates went through memory and stalled on store forwarding (2x slower).
template <int P, class Vec>
[[gnu::always_inline]] inline void reduce(Vec* pts, const LevelWeights<P>& w) {
#pragma GCC unroll 8
    for (int r = 1; r < P; ++r)
#pragma GCC unroll 8
        for (int c = P; c >= r; --c)
            pts[c] = pts[c - 1] + w.alpha[r][c] * (pts[c] - pts[c - 1]);
}

template <bool Rational> struct Net;
template <> struct Net<false> {
    using Vec = glm::dvec3;
    static Vec get(const glm::dvec3* points, const double*, int idx) { return points[idx]; }
};
template <> struct Net<true> {
    using Vec = glm::dvec4;
    static Vec get(const glm::dvec3* points, const double* weights, int idx) {
        const double w = weights[idx];
        return Vec(points[idx] * w, w);
    }
};

template <bool Rational> struct Homogeneous { typename Net<Rational>::Vec S, Su, Sv; };

template <int P, int Q, bool Rational>
Homogeneous<Rational> deBoorFixed(const BSplineSurface& s, double u, double v) {
    using Vec = typename Net<Rational>::Vec;
    const int nu = s.count(ParamDir::U), nv = s.count(ParamDir::V);
    const double* uk = s.knots(ParamDir::U).data();
    const double* vk = s.knots(ParamDir::V).data();
    u = std::clamp(u, uk[P], uk[nu]);
    v = std::clamp(v, vk[Q], vk[nv]);
    const int ku = findSpan(s.knots(ParamDir::U), P, nu, u);
    const int kv = findSpan(s.knots(ParamDir::V), Q, nv, v);

    LevelWeights<P> wu;
    LevelWeights<Q> wv;
    levelWeights<P>(uk, s.knotReciprocals(ParamDir::U).data(), s.knots(ParamDir::U).size(), ku, u,
                    wu);
    levelWeights<Q>(vk, s.knotReciprocals(ParamDir::V).data(), s.knots(ParamDir::V).size(), kv, v,
                    wv);

    const glm::dvec3* points = s.points().data();
    const double* weights = s.weights().data();
    Vec colA[Q + 1], colB[Q + 1];
#pragma GCC unroll 8
    for (int j = 0; j <= Q; ++j) {
        Vec row[P + 1];
        const int base = (ku - P) + (kv - Q + j) * nu;
#pragma GCC unroll 8
        for (int c = 0; c <= P; ++c)
            row[c] = Net<Rational>::get(points, weights, base + c);
        reduce<P>(row, wu);
        colA[j] = row[P - 1];
        colB[j] = row[P];
    }
    reduce<Q>(colA, wv);
    reduce<Q>(colB, wv);
    const Vec& A0 = colA[Q - 1];
    const Vec& A1 = colA[Q];
    const Vec& B0 = colB[Q - 1];
    const Vec& B1 = colB[Q];
    const Vec A = A0 + wv.last * (A1 - A0);
    const Vec B = B0 + wv.last * (B1 - B0);
    const Vec dA = A1 - A0, dB = B1 - B0;
    return {A + wu.last * (B - A), wu.derivativeFactor * (B - A),
            wv.derivativeFactor * (dA + wu.last * (dB - dA))};
}

// Dispatch table over both degrees: one fully unrolled instance per (P, Q).
template <bool Rational>
using DeBoorFunction = Homogeneous<Rational> (*)(const BSplineSurface&, double, double);

template <bool Rational, int... Is> constexpr auto makeTable(std::integer_sequence<int, Is...>) {
    return std::array<DeBoorFunction<Rational>, sizeof...(Is)>{
        &deBoorFixed<Is / kMaxDegree + 1, Is % kMaxDegree + 1, Rational>...};
}

template <bool Rational>
constexpr auto
    kTable = makeTable<Rational>(std::make_integer_sequence<int, kMaxDegree * kMaxDegree>{});

template <bool Rational> Homogeneous<Rational> deBoor(const BSplineSurface& s, double u, double v) {
    const int p = s.degree(ParamDir::U), q = s.degree(ParamDir::V);
    return kTable<Rational>[(p - 1) * kMaxDegree + (q - 1)](s, u, v);
}

} // namespace

SurfacePoint evaluateDeBoor(const BSplineSurface& surface, double u, double v) {
    if (!surface.isRational()) {
        const auto h = deBoor<false>(surface, u, v);
        return {h.S, h.Su, h.Sv};
    }
    const auto [S, Su, Sv] = deBoor<true>(surface, u, v);
    const double invW = 1.0 / S.w;
    const glm::dvec3 P = glm::dvec3(S) * invW;
    return {P, (glm::dvec3(Su) - P * Su.w) * invW, (glm::dvec3(Sv) - P * Sv.w) * invW};
}

} // namespace core
