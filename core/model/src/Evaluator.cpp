#include "patchwork/core/Evaluator.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace core {

std::string_view toString(EvaluatorKind kind) {
    return kind == EvaluatorKind::DeBoor ? "deboor" : "basis";
}

std::optional<EvaluatorKind> evaluatorFromString(std::string_view text) {
    if (text == "deboor")
        return EvaluatorKind::DeBoor;
    if (text == "basis")
        return EvaluatorKind::Basis;
    return std::nullopt;
}

glm::dvec3 unitNormal(EvaluatorKind kind, const BSplineSurface& surface, double u, double v,
                      const SurfacePoint& at) {
    // Relative threshold: the cross product is degenerate compared to its factors.
    constexpr double kDegenerate = 1e-10;
    glm::dvec3 n = glm::cross(at.du, at.dv);
    const double scale = glm::length(at.du) * glm::length(at.dv);
    if (glm::length(n) > kDegenerate * scale && scale > 0)
        return glm::normalize(n);
    const auto [u0, u1] = surface.domain(ParamDir::U);
    const auto [v0, v1] = surface.domain(ParamDir::V);
    const double uc = 0.5 * (u0 + u1), vc = 0.5 * (v0 + v1);
    // Step towards the centre in growing fractions until the normal is defined.
    for (double f : {1e-6, 1e-4, 1e-2, 0.1}) {
        const double un = u + f * (uc - u), vn = v + f * (vc - v);
        const SurfacePoint near = evaluate(kind, surface, un, vn);
        glm::dvec3 nn = glm::cross(near.du, near.dv);
        const double s = glm::length(near.du) * glm::length(near.dv);
        if (s > 0 && glm::length(nn) > kDegenerate * s)
            return glm::normalize(nn);
    }
    return {0.0, 0.0, 1.0}; // the whole neighbourhood is degenerate: any fixed choice is fine
}

} // namespace core
