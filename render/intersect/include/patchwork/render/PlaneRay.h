#pragma once
// A ray with the two planes that contain it, computed once per ray: the frame in which both
// the Newton iteration and the Bezier subdivision look for roots.
#include "patchwork/core/Camera.h"

#include <glm/vec3.hpp>

namespace render {

struct PlaneRay {
    glm::dvec3 origin, direction; // direction unit length
    glm::dvec3 n1, n2;            // unit, orthogonal to each other and to direction
    double d1, d2;                // plane offsets: N.x + d = 0 on the ray
    glm::dvec3 inverseDirection;  // 1 / direction per component (inf where it is 0)
    explicit PlaneRay(const core::Ray& ray);
    PlaneRay() = default; // filled in later (packets build eight at once)
};

} // namespace render
