#include "NewtonIntersector.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace render {

PlaneRay::PlaneRay(const core::Ray& ray) : origin(ray.origin), direction(ray.direction) {
    const glm::dvec3& d = direction;
    // Any unit vector orthogonal to d: drop the smallest component's axis.
    n1 = std::abs(d.x) > std::abs(d.y) ? glm::normalize(glm::dvec3(d.z, 0, -d.x))
                                       : glm::normalize(glm::dvec3(0, d.z, -d.y));
    n2 = glm::normalize(glm::cross(d, n1));
    d1 = -glm::dot(n1, origin);
    d2 = -glm::dot(n2, origin);
}

NewtonResult intersectPiece(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                            const PatchPiece& piece, const PlaneRay& ray, double tMin, double tMax,
                            const NewtonSettings& settings) {
    NewtonResult result;
    const auto [du0, du1] = surface.domain(core::ParamDir::U);
    const auto [dv0, dv1] = surface.domain(core::ParamDir::V);
    const double pu = piece.u1 - piece.u0, pv = piece.v1 - piece.v0;
    double u = piece.u0 + 0.5 * pu, v = piece.v0 + 0.5 * pv;
    double previousError = INFINITY;
    bool perturbed = false;
    bool wasOutside = false;
    for (;;) {
        if (result.iterations == settings.maxIterations) {
            result.failed = true;
            return result;
        }
        ++result.iterations;
        const core::SurfacePoint sp = core::evaluate(evaluator, surface, u, v);
        const double f1 = glm::dot(ray.n1, sp.position) + ray.d1;
        const double f2 = glm::dot(ray.n2, sp.position) + ray.d2;
        const double error = std::sqrt(f1 * f1 + f2 * f2);
        if (error < settings.tolerance) {
            result.point = sp;
            result.u = u;
            result.v = v;
            break;
        }
        if (error > previousError) { // diverging
            result.failed = true;
            return result;
        }
        previousError = error;
        const double j11 = glm::dot(ray.n1, sp.du), j12 = glm::dot(ray.n1, sp.dv);
        const double j21 = glm::dot(ray.n2, sp.du), j22 = glm::dot(ray.n2, sp.dv);
        const double det = j11 * j22 - j12 * j21;
        const double scale = (std::abs(j11) + std::abs(j22)) * (std::abs(j12) + std::abs(j21)) +
                             j11 * j11 + j22 * j22;
        if (!(std::abs(det) > 1e-14 * scale)) {
            if (perturbed) {
                result.failed = true;
                return result;
            }
            // Singular: move a little off the degenerate spot once and try again.
            perturbed = true;
            u += 0.1 * pu;
            v += 0.1 * pv;
            previousError = INFINITY;
            continue;
        }
        u -= (j22 * f1 - j12 * f2) / det;
        v -= (j11 * f2 - j21 * f1) / det;
        if (!std::isfinite(u) || !std::isfinite(v)) {
            result.failed = true;
            return result;
        }
        // A step past the domain edge is pulled back onto it: near an edge the linearisation
        // often overshoots although the root is inside. Pulled back twice in a row means the
        // root lies outside the patch: the ray leaves the domain, a failure.
        const double cu = std::clamp(u, du0, du1), cv = std::clamp(v, dv0, dv1);
        const bool outside = cu != u || cv != v;
        if (outside && wasOutside) {
            result.failed = true;
            return result;
        }
        wasOutside = outside;
        u = cu;
        v = cv;
    }
    const double mu = settings.pieceMargin * pu, mv = settings.pieceMargin * pv;
    if (u < piece.u0 - mu || u > piece.u1 + mu || v < piece.v0 - mv || v > piece.v1 + mv)
        return result; // converged onto a neighbour's part: that piece reports it
    result.t = glm::dot(result.point.position - ray.origin, ray.direction);
    result.hit = result.t > tMin && result.t < tMax;
    return result;
}

} // namespace render
