#include "patchwork/modeling/SurfaceTools.h"

#include "Arcs.h"

#include "patchwork/core/Text.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace modeling {

core::BSplineSurface revolve(const core::NurbsCurve& profile, glm::dvec3 axisPoint,
                             glm::dvec3 axisDirection, double angle) {
    if (!(angle > 0 && angle <= 2 * glm::pi<double>() + 1e-12))
        throw core::Error::refused(core::cat("the angle of revolution is ", angle,
                                             " radians; it must be in (0, 2 pi]"));
    if (!(glm::length(axisDirection) > 0))
        throw core::Error::refused("the axis of revolution has no direction");
    const glm::dvec3 a = glm::normalize(axisDirection);
    core::SurfaceData d;
    const size_t m = profile.points().size();
    std::vector<detail::ArcNet> arcs;
    for (size_t j = 0; j < m; ++j) {
        const glm::dvec3 p = profile.points()[j];
        const glm::dvec3 onAxis = axisPoint + glm::dot(p - axisPoint, a) * a;
        const double r = glm::length(p - onAxis);
        const glm::dvec3 x = r > 0 ? (p - onAxis) / r : detail::perpendicular(a);
        arcs.push_back(detail::arcNet(onAxis, x, glm::cross(a, x), r, 0.0, angle));
        arcs.back().points.front() = p; // exactly the profile's point
    }
    const size_t nu = arcs.front().points.size();
    d.degree[0] = 2;
    d.degree[1] = profile.degree();
    d.count[0] = int(nu);
    d.count[1] = int(m);
    d.knots[0] = arcs.front().knots;
    d.knots[1] = profile.knots();
    for (size_t j = 0; j < m; ++j)
        for (size_t i = 0; i < nu; ++i) {
            d.points.push_back(arcs[j].points[i]);
            d.weights.push_back(arcs[j].weights[i] * profile.weight(j));
        }
    return core::BSplineSurface(std::move(d));
}

} // namespace modeling
