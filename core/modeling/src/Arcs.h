#pragma once
// The control net of a circular arc as rational quadratic pieces of at most 90 degrees: shared
// by circleArc and revolve (each profile point turns on such an arc).
#include <glm/vec3.hpp>

#include <vector>

namespace modeling::detail {

struct ArcNet {
    std::vector<glm::dvec3> points; // 2 n + 1
    std::vector<double> weights;    // 1, cos(half a piece), 1, ...
    std::vector<double> knots;      // 0 0 0, 1/n 1/n, ..., 1 1 1
};

// The arc about `centre` of `radius` in the plane of the unit vectors x, y, from angle a0 to a1.
ArcNet arcNet(glm::dvec3 centre, glm::dvec3 x, glm::dvec3 y, double radius, double a0, double a1);

// A unit vector perpendicular to the unit vector a.
glm::dvec3 perpendicular(glm::dvec3 a);

} // namespace modeling::detail
