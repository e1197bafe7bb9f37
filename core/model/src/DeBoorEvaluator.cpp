// de Boor's triangle, stopped one level short in each direction. Along u, each of the q+1
// relevant rows reduces to two points A_j, B_j (level p-1); along v, the columns A and B reduce
// to A0, A1 and B0, B1. With the last-level weights a (u) and b (v):
//   S    = lerp(lerp(A0, A1, b), lerp(B0, B1, b), a)
//   S_u  = p / du_span * (lerp(B0, B1, b) - lerp(A0, A1, b))
//   S_v  = q / dv_span * lerp(A1 - A0, B1 - B0, a)
// Rational surfaces run in homogeneous coordinates, then the quotient rule.
#include "patchwork/core/Evaluator.h"

#include "BasisFunctions.h"

#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <utility>

namespace core {

namespace {

// (1 - w) a + w b rather than a + w (b - a): exactly a at w = 0 and exactly b at w = 1, so
// patches that share a boundary net give bit-identical points along it.
template <class Vec> [[gnu::always_inline]] inline Vec lerp(const Vec& a, const Vec& b, double w) {
    return (1.0 - w) * a + w * b;
}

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
            pts[c] = lerp(pts[c - 1], pts[c], w.alpha[r][c]);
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

using detail::kMaxSplineOrder;

// Stage u, for degree P: each of the q+1 rows of the span's net reduces to level P-1, giving
// the columns A and B. Rows are independent, so a run-time q costs nothing here.
template <int P, bool Rational> struct RowStage {
    using Vec = typename Net<Rational>::Vec;
    static void run(const BSplineSurface& s, double u, int q, int kv, Vec* colA, Vec* colB,
                    double& last, double& factor) {
        const int nu = s.count(ParamDir::U);
        const double* uk = s.knots(ParamDir::U).data();
        u = std::clamp(u, uk[P], uk[nu]);
        const int ku = findSpan(s.knots(ParamDir::U), P, nu, u);
        LevelWeights<P> w;
        levelWeights<P>(uk, s.knotReciprocals(ParamDir::U).data(), s.knots(ParamDir::U).size(), ku,
                        u, w);
        const glm::dvec3* points = s.points().data();
        const double* weights = s.weights().data();
        for (int j = 0; j <= q; ++j) {
            Vec row[P + 1];
            const int base = (ku - P) + (kv - q + j) * nu;
#pragma GCC unroll 8
            for (int c = 0; c <= P; ++c)
                row[c] = Net<Rational>::get(points, weights, base + c);
            reduce<P>(row, w);
            colA[j] = row[P - 1];
            colB[j] = row[P];
        }
        last = w.last;
        factor = w.derivativeFactor;
    }
};

// Stage v, for degree Q: both columns reduce to level Q-1.
template <int Q, bool Rational> struct ColumnStage {
    using Vec = typename Net<Rational>::Vec;
    static void run(const BSplineSurface& s, double v, int kv, Vec* colA, Vec* colB, double& last,
                    double& factor) {
        LevelWeights<Q> w;
        levelWeights<Q>(s.knots(ParamDir::V).data(), s.knotReciprocals(ParamDir::V).data(),
                        s.knots(ParamDir::V).size(), kv, v, w);
        Vec a[Q + 1], b[Q + 1];
#pragma GCC unroll 8
        for (int j = 0; j <= Q; ++j) {
            a[j] = colA[j];
            b[j] = colB[j];
        }
        reduce<Q>(a, w);
        reduce<Q>(b, w);
        colA[0] = a[Q - 1];
        colA[1] = a[Q];
        colB[0] = b[Q - 1];
        colB[1] = b[Q];
        last = w.last;
        factor = w.derivativeFactor;
    }
};

// The same two stages for a degree only known at run time (above kMaxUnrolledDegree): the
// arithmetic of levelWeights and reduce, operation for operation, in loops.
struct RuntimeWeights {
    double alpha[kMaxSplineOrder][kMaxSplineOrder];
    double last;
    double derivativeFactor;
};

void runtimeLevelWeights(const double* knots, const double* recip, size_t m, int P, int k,
                         double t, RuntimeWeights& w) {
    for (int r = 1; r < P; ++r)
        for (int c = r; c <= P; ++c) {
            const int i = k - P + c;
            w.alpha[r][c] = (t - knots[i]) * recip[(P - r) * m + i];
        }
    w.last = (t - knots[k]) * recip[k];
    w.derivativeFactor = P * recip[k];
}

template <class Vec> void runtimeReduce(Vec* pts, int P, const RuntimeWeights& w) {
    for (int r = 1; r < P; ++r)
        for (int c = P; c >= r; --c)
            pts[c] = lerp(pts[c - 1], pts[c], w.alpha[r][c]);
}

template <bool Rational> struct RuntimeRowStage {
    using Vec = typename Net<Rational>::Vec;
    static void run(const BSplineSurface& s, double u, int q, int kv, Vec* colA, Vec* colB,
                    double& last, double& factor) {
        const int P = s.degree(ParamDir::U), nu = s.count(ParamDir::U);
        const double* uk = s.knots(ParamDir::U).data();
        u = std::clamp(u, uk[P], uk[nu]);
        const int ku = findSpan(s.knots(ParamDir::U), P, nu, u);
        RuntimeWeights w;
        runtimeLevelWeights(uk, s.knotReciprocals(ParamDir::U).data(), s.knots(ParamDir::U).size(),
                            P, ku, u, w);
        const glm::dvec3* points = s.points().data();
        const double* weights = s.weights().data();
        for (int j = 0; j <= q; ++j) {
            Vec row[kMaxSplineOrder];
            const int base = (ku - P) + (kv - q + j) * nu;
            for (int c = 0; c <= P; ++c)
                row[c] = Net<Rational>::get(points, weights, base + c);
            runtimeReduce(row, P, w);
            colA[j] = row[P - 1];
            colB[j] = row[P];
        }
        last = w.last;
        factor = w.derivativeFactor;
    }
};

template <bool Rational> struct RuntimeColumnStage {
    using Vec = typename Net<Rational>::Vec;
    static void run(const BSplineSurface& s, double v, int kv, Vec* colA, Vec* colB, double& last,
                    double& factor) {
        const int Q = s.degree(ParamDir::V);
        RuntimeWeights w;
        runtimeLevelWeights(s.knots(ParamDir::V).data(), s.knotReciprocals(ParamDir::V).data(),
                            s.knots(ParamDir::V).size(), Q, kv, v, w);
        Vec a[kMaxSplineOrder], b[kMaxSplineOrder];
        for (int j = 0; j <= Q; ++j) {
            a[j] = colA[j];
            b[j] = colB[j];
        }
        runtimeReduce(a, Q, w);
        runtimeReduce(b, Q, w);
        colA[0] = a[Q - 1];
        colA[1] = a[Q];
        colB[0] = b[Q - 1];
        colB[1] = b[Q];
        last = w.last;
        factor = w.derivativeFactor;
    }
};

// One instance per unrolled degree and stage (28 in all, rather than one per degree pair: that was as
// fast but took minutes to compile with sanitizers).
template <template <int, bool> class Stage, bool Rational, int... Is>
constexpr auto stageTable(std::integer_sequence<int, Is...>) {
    return std::array{&Stage<Is + 1, Rational>::run...};
}

// Both stages fused for one degree pair, so the whole triangle stays in registers. Used for
// bicubic patches, by far the most common: 25% faster than the two stages.
template <int P, int Q, bool Rational>
Homogeneous<Rational> fused(const BSplineSurface& s, double u, double v) {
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
    const Vec &A0 = colA[Q - 1], &A1 = colA[Q], &B0 = colB[Q - 1], &B1 = colB[Q];
    const Vec A = lerp(A0, A1, wv.last);
    const Vec B = lerp(B0, B1, wv.last);
    const Vec dA = A1 - A0, dB = B1 - B0;
    return {lerp(A, B, wu.last), wu.derivativeFactor * (B - A),
            wv.derivativeFactor * lerp(dA, dB, wu.last)};
}

template <bool Rational> Homogeneous<Rational> deBoor(const BSplineSurface& s, double u, double v) {
    using Vec = typename Net<Rational>::Vec;
    if (s.degree(ParamDir::U) == 3 && s.degree(ParamDir::V) == 3)
        return fused<3, 3, Rational>(s, u, v);
    static constexpr auto rows =
        stageTable<RowStage, Rational>(std::make_integer_sequence<int, kMaxUnrolledDegree>{});
    static constexpr auto columns =
        stageTable<ColumnStage, Rational>(std::make_integer_sequence<int, kMaxUnrolledDegree>{});
    const int p = s.degree(ParamDir::U), q = s.degree(ParamDir::V);
    const int nv = s.count(ParamDir::V);
    const auto& vk = s.knots(ParamDir::V);
    v = std::clamp(v, vk[q], vk[nv]);
    const int kv = findSpan(vk, q, nv, v);
    Vec colA[kMaxSplineOrder], colB[kMaxSplineOrder];
    double a, du, b, dv;
    (p <= kMaxUnrolledDegree ? rows[p - 1] : &RuntimeRowStage<Rational>::run)(s, u, q, kv, colA,
                                                                              colB, a, du);
    (q <= kMaxUnrolledDegree ? columns[q - 1] : &RuntimeColumnStage<Rational>::run)(s, v, kv, colA,
                                                                                   colB, b, dv);
    const Vec &A0 = colA[0], &A1 = colA[1], &B0 = colB[0], &B1 = colB[1];
    const Vec A = lerp(A0, A1, b);
    const Vec B = lerp(B0, B1, b);
    const Vec dA = A1 - A0, dB = B1 - B0;
    return {lerp(A, B, a), du * (B - A), dv * lerp(dA, dB, a)};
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
