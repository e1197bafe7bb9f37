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

namespace core {

namespace {

constexpr int kMaxOrder = kMaxDegree + 1;

// Weights of the de Boor levels 1..degree-1 for span k at t: alpha[r][c] for c = r..degree.
struct LevelWeights {
    double alpha[kMaxOrder][kMaxOrder];
    double last;    // weight of the final level, (t - t_k) / (t_k+1 - t_k)
    double invSpan; // degree / (t_k+1 - t_k), the derivative factor
};

inline void levelWeights(const double* knots, int degree, int k, double t, LevelWeights& w) {
    for (int r = 1; r < degree; ++r)
        for (int c = r; c <= degree; ++c) {
            const int i = k - degree + c;
            w.alpha[r][c] = (t - knots[i]) / (knots[i + degree + 1 - r] - knots[i]);
        }
    const double span = knots[k + 1] - knots[k];
    w.last = (t - knots[k]) / span;
    w.invSpan = degree / span;
}

// Reduces pts[0..degree] in place to levels degree-1: the two results are pts[degree-1, degree].
template <class Vec> inline void reduce(Vec* pts, int degree, const LevelWeights& w) {
    for (int r = 1; r < degree; ++r)
        for (int c = degree; c >= r; --c) {
            const double a = w.alpha[r][c];
            pts[c] = pts[c - 1] + a * (pts[c] - pts[c - 1]);
        }
}

template <class Vec, bool Rational> struct NetPoint;
template <> struct NetPoint<glm::dvec3, false> {
    static glm::dvec3 get(const BSplineSurface& s, int idx) { return s.points()[idx]; }
};
template <> struct NetPoint<glm::dvec4, true> {
    static glm::dvec4 get(const BSplineSurface& s, int idx) {
        const double w = s.weights()[idx];
        return glm::dvec4(s.points()[idx] * w, w);
    }
};

template <class Vec, bool Rational>
void deBoorHomogeneous(const BSplineSurface& s, double u, double v, Vec& S, Vec& Su, Vec& Sv) {
    const int p = s.degree(ParamDir::U), q = s.degree(ParamDir::V);
    const int nu = s.count(ParamDir::U), nv = s.count(ParamDir::V);
    const auto& uk = s.knots(ParamDir::U);
    const auto& vk = s.knots(ParamDir::V);
    u = std::clamp(u, uk[p], uk[nu]);
    v = std::clamp(v, vk[q], vk[nv]);
    const int ku = findSpan(uk, p, nu, u);
    const int kv = findSpan(vk, q, nv, v);

    LevelWeights wu, wv;
    levelWeights(uk.data(), p, ku, u, wu);
    levelWeights(vk.data(), q, kv, v, wv);

    Vec colA[kMaxOrder], colB[kMaxOrder];
    Vec row[kMaxOrder];
    for (int j = 0; j <= q; ++j) {
        const int base = (ku - p) + (kv - q + j) * nu;
        for (int c = 0; c <= p; ++c)
            row[c] = NetPoint<Vec, Rational>::get(s, base + c);
        reduce(row, p, wu);
        colA[j] = row[p - 1];
        colB[j] = row[p];
    }
    reduce(colA, q, wv);
    reduce(colB, q, wv);
    const Vec& A0 = colA[q - 1];
    const Vec& A1 = colA[q];
    const Vec& B0 = colB[q - 1];
    const Vec& B1 = colB[q];
    const Vec A = A0 + wv.last * (A1 - A0);
    const Vec B = B0 + wv.last * (B1 - B0);
    S = A + wu.last * (B - A);
    Su = wu.invSpan * (B - A);
    const Vec dA = A1 - A0, dB = B1 - B0;
    Sv = wv.invSpan * (dA + wu.last * (dB - dA));
}

} // namespace

SurfacePoint evaluateDeBoor(const BSplineSurface& surface, double u, double v) {
    if (!surface.isRational()) {
        glm::dvec3 S, Su, Sv;
        deBoorHomogeneous<glm::dvec3, false>(surface, u, v, S, Su, Sv);
        return {S, Su, Sv};
    }
    glm::dvec4 S, Su, Sv;
    deBoorHomogeneous<glm::dvec4, true>(surface, u, v, S, Su, Sv);
    const double invW = 1.0 / S.w;
    const glm::dvec3 P = glm::dvec3(S) * invW;
    return {P, (glm::dvec3(Su) - P * Su.w) * invW, (glm::dvec3(Sv) - P * Sv.w) * invW};
}

} // namespace core
