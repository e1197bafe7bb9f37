#include "patchwork/modeling/Primitives.h"

#include "Arcs.h"

#include "patchwork/modeling/SurfaceTools.h"

#include "patchwork/core/Text.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace modeling {

namespace {

glm::dvec3 unitAxis(glm::dvec3 axis) {
    if (!(glm::length(axis) > 0))
        throw core::Error::refused("the axis has no direction");
    return glm::normalize(axis);
}

void requirePositive(double value, const char* what) {
    if (!(value > 0))
        throw core::Error::refused(core::cat("the ", what, " is ", value, "; it must be > 0"));
}

} // namespace

core::NurbsCurve circleArc(glm::dvec3 centre, glm::dvec3 x, glm::dvec3 y, double radius,
                           double a0, double a1) {
    requirePositive(radius, "radius");
    if (!(a1 > a0 && a1 - a0 <= 2 * glm::pi<double>() + 1e-12))
        throw core::Error::refused("an arc runs from a0 to a1 > a0, at most a full turn");
    const detail::ArcNet net = detail::arcNet(centre, x, y, radius, a0, a1);
    return core::NurbsCurve({2, net.knots, net.points, net.weights});
}

core::NurbsCurve lineSegment(glm::dvec3 a, glm::dvec3 b) {
    return core::NurbsCurve({1, {0, 0, 1, 1}, {a, b}, {}});
}

core::BSplineSurface plane(glm::dvec3 corner, glm::dvec3 uEdge, glm::dvec3 vEdge) {
    if (!(glm::length(glm::cross(uEdge, vEdge)) > 0))
        throw core::Error::refused("the plane's edges are parallel or empty");
    core::SurfaceData d;
    d.degree[0] = d.degree[1] = 1;
    d.count[0] = d.count[1] = 2;
    d.knots[0] = d.knots[1] = {0, 0, 1, 1};
    d.points = {corner, corner + uEdge, corner + vEdge, corner + uEdge + vEdge};
    return core::BSplineSurface(std::move(d));
}

core::BSplineSurface sphere(glm::dvec3 centre, double radius) {
    requirePositive(radius, "radius");
    const glm::dvec3 a(0, 0, 1), x(1, 0, 0);
    const double half = 0.5 * glm::pi<double>();
    return revolve(circleArc(centre, x, a, radius, -half, half), centre, a, 2 * glm::pi<double>());
}

core::BSplineSurface cylinder(glm::dvec3 base, glm::dvec3 axis, double radius, double height) {
    return cone(base, axis, radius, radius, height);
}

core::BSplineSurface cone(glm::dvec3 base, glm::dvec3 axis, double r0, double r1, double height) {
    const glm::dvec3 a = unitAxis(axis), x = detail::perpendicular(a);
    requirePositive(height, "height");
    if (!(r0 >= 0 && r1 >= 0 && r0 + r1 > 0))
        throw core::Error::refused("a cone's radii are >= 0 and not both 0");
    return revolve(lineSegment(base + r0 * x, base + height * a + r1 * x), base, a,
                   2 * glm::pi<double>());
}

core::BSplineSurface torus(glm::dvec3 centre, glm::dvec3 axis, double majorRadius,
                           double minorRadius) {
    const glm::dvec3 a = unitAxis(axis), x = detail::perpendicular(a);
    requirePositive(minorRadius, "minor radius");
    if (!(majorRadius > minorRadius))
        throw core::Error::refused("a torus's major radius must exceed its minor radius");
    const core::NurbsCurve tube =
        circleArc(centre + majorRadius * x, x, a, minorRadius, 0, 2 * glm::pi<double>());
    return revolve(tube, centre, a, 2 * glm::pi<double>());
}

} // namespace modeling
