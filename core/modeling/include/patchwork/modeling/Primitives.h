#pragma once
// Exact primitives as rational NURBS (the quadrics and the torus by revolution of a line or a
// circle), placed by a centre or base point and an axis. Normals (Su x Sv) point outward.
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/NurbsCurve.h"

#include <glm/vec3.hpp>

namespace modeling {

// The circular arc from angle a0 to a1 (radians, a0 < a1 <= a0 + 2 pi) in the plane through
// `centre` spanned by the unit vectors x and y: rational quadratic pieces of at most 90 degrees.
core::NurbsCurve circleArc(glm::dvec3 centre, glm::dvec3 x, glm::dvec3 y, double radius,
                           double a0, double a1);
core::NurbsCurve lineSegment(glm::dvec3 a, glm::dvec3 b);

core::BSplineSurface plane(glm::dvec3 corner, glm::dvec3 uEdge, glm::dvec3 vEdge);
core::BSplineSurface sphere(glm::dvec3 centre, double radius);
core::BSplineSurface cylinder(glm::dvec3 base, glm::dvec3 axis, double radius, double height);
// Radii r0 at the base and r1 at base + height * axis (one of them may be 0: a pointed cone).
core::BSplineSurface cone(glm::dvec3 base, glm::dvec3 axis, double r0, double r1, double height);
core::BSplineSurface torus(glm::dvec3 centre, glm::dvec3 axis, double majorRadius,
                           double minorRadius);

} // namespace modeling
