// Cox-de Boor basis functions with first derivatives (Piegl & Tiller A2.2 / A2.3), then the
// tensor sum over the (p+1) x (q+1) supporting control points.
#include "patchwork/core/Evaluator.h"

#include "BasisFunctions.h"

#include <glm/vec4.hpp>

#include <algorithm>

namespace core {

namespace {

using detail::kMaxSplineOrder;

// N[0][r] = N_{k-p+r,p}(t), N[1][r] = its derivative.
void basisWithDerivative(const double* knots, int p, int k, double t, double N[2][kMaxSplineOrder]) {
    double ndu[kMaxSplineOrder][kMaxSplineOrder]; // upper triangle: basis values; lower: knot differences
    detail::basisTable(knots, p, k, t, ndu);
    for (int r = 0; r <= p; ++r)
        N[0][r] = ndu[r][p];
    // First derivative (A2.3 with n = 1): p * (N_{r,p-1}/(...) - N_{r+1,p-1}/(...)).
    for (int r = 0; r <= p; ++r) {
        double d = 0.0;
        if (r >= 1)
            d += ndu[r - 1][p - 1] / ndu[p][r - 1];
        if (r <= p - 1)
            d -= ndu[r][p - 1] / ndu[p][r];
        N[1][r] = p * d;
    }
}

} // namespace

SurfacePoint evaluateBasis(const BSplineSurface& s, double u, double v) {
    const int p = s.degree(ParamDir::U), q = s.degree(ParamDir::V);
    const int nu = s.count(ParamDir::U);
    const auto [cu, cv, ku, kv] = detail::locateSpans(s, u, v);
    u = cu, v = cv;
    const auto& uk = s.knots(ParamDir::U);
    const auto& vk = s.knots(ParamDir::V);
    double Nu[2][kMaxSplineOrder], Nv[2][kMaxSplineOrder];
    basisWithDerivative(uk.data(), p, ku, u, Nu);
    basisWithDerivative(vk.data(), q, kv, v, Nv);

    const bool rational = s.isRational();
    glm::dvec4 S(0.0), Su(0.0), Sv(0.0);
    for (int j = 0; j <= q; ++j) {
        glm::dvec4 row(0.0), rowDu(0.0);
        for (int i = 0; i <= p; ++i) {
            const int idx = (ku - p + i) + (kv - q + j) * nu;
            const double w = rational ? s.weights()[idx] : 1.0;
            const glm::dvec4 P(s.points()[idx] * w, w);
            row += Nu[0][i] * P;
            rowDu += Nu[1][i] * P;
        }
        S += Nv[0][j] * row;
        Su += Nv[0][j] * rowDu;
        Sv += Nv[1][j] * row;
    }
    if (!rational)
        return {glm::dvec3(S), glm::dvec3(Su), glm::dvec3(Sv)};
    const double invW = 1.0 / S.w;
    const glm::dvec3 P = glm::dvec3(S) * invW;
    return {P, (glm::dvec3(Su) - P * Su.w) * invW, (glm::dvec3(Sv) - P * Sv.w) * invW};
}

} // namespace core
