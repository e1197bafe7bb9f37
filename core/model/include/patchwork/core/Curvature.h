#pragma once
// Second partial derivatives of a surface, by either exact scheme, and the curvature they
// give. Sign convention (docs/analysis.md): the normal is n = Su x Sv / |Su x Sv|; a principal
// curvature is positive where the surface bends towards n. So a sphere whose normals point out
// has K = 1/r^2 and H = -1/r; turn its normals (reverse u) and H = +1/r.
#include "patchwork/core/Evaluator.h"

namespace core {

struct SurfaceDerivatives {
    glm::dvec3 position, du, dv;
    glm::dvec3 duu, duv, dvv;
};

// Piegl & Tiller A2.3 (basis functions and their first two derivatives) and the tensor sum;
// rational surfaces by the quotient rule in full.
SurfaceDerivatives evaluateDerivativesBasis(const BSplineSurface& surface, double u, double v);
// de Boor's triangle stopped two levels short in each direction: the 3 x 3 points left are a
// biquadratic in blossom form, whose divided differences give every partial up to second order.
SurfaceDerivatives evaluateDerivativesDeBoor(const BSplineSurface& surface, double u, double v);

inline SurfaceDerivatives evaluateDerivatives(EvaluatorKind kind, const BSplineSurface& surface,
                                              double u, double v) {
    return kind == EvaluatorKind::DeBoor ? evaluateDerivativesDeBoor(surface, u, v)
                                         : evaluateDerivativesBasis(surface, u, v);
}

struct Curvature {
    double gaussian = 0, mean = 0;  // K = k1 k2, H = (k1 + k2) / 2
    double maximum = 0, minimum = 0; // principal curvatures k1 >= k2
    glm::dvec3 normal{0.0};         // unit, Su x Sv
    bool regular = false;           // false where Su x Sv vanishes (then all zero)
};

// From the fundamental forms: K = (LN - M^2) / (EG - F^2), H = (EN - 2FM + GL) / (2 (EG - F^2)).
Curvature curvature(const SurfaceDerivatives& d);

} // namespace core
