#pragma once
// Point and both first partials of a surface, by either of two exact schemes.
#include "patchwork/core/BSplineSurface.h"

#include <optional>
#include <string_view>

namespace core {

struct SurfacePoint {
    glm::dvec3 position;
    glm::dvec3 du; // dS/du
    glm::dvec3 dv; // dS/dv
};

enum class EvaluatorKind {
    DeBoor, // de Boor's triangle stopped one level short in u and v: 4 points give S, Su, Sv
    Basis,  // Cox-de Boor basis functions and their derivatives, then the tensor sum
};

std::string_view toString(EvaluatorKind kind);
std::optional<EvaluatorKind> evaluatorFromString(std::string_view text);

// (u, v) outside the domain is clamped to it; the span convention is half-open [t_i, t_i+1)
// with the last non-empty span at the upper end.
SurfacePoint evaluateDeBoor(const BSplineSurface& surface, double u, double v);
SurfacePoint evaluateBasis(const BSplineSurface& surface, double u, double v);

inline SurfacePoint evaluate(EvaluatorKind kind, const BSplineSurface& surface, double u,
                             double v) {
    return kind == EvaluatorKind::DeBoor ? evaluateDeBoor(surface, u, v)
                                         : evaluateBasis(surface, u, v);
}

// A unit normal that stays defined where Su x Sv vanishes (poles, collapsed edges): it then
// takes the normal a little way towards the domain centre, where the surface is regular.
glm::dvec3 unitNormal(EvaluatorKind kind, const BSplineSurface& surface, double u, double v,
                      const SurfacePoint& at);

} // namespace core
