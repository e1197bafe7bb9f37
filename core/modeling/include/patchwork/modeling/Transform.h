#pragma once
// Affine maps of control points. A B-spline (rational too) is affinely invariant: mapping the
// control points maps the surface exactly, weights unchanged.
#include "patchwork/core/BSplineSurface.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace modeling {

glm::dmat4 translation(const glm::dvec3& offset);
// Right-handed about the axis through `pivot` along `axis` (any length > 0).
glm::dmat4 rotation(const glm::dvec3& axis, double degrees, const glm::dvec3& pivot);
// Per-axis factors about `pivot` (each non-zero).
glm::dmat4 scaling(const glm::dvec3& factors, const glm::dvec3& pivot);
// Reflection in the plane through `pivot` with this normal.
glm::dmat4 mirror(const glm::dvec3& normal, const glm::dvec3& pivot);

glm::dvec3 apply(const glm::dmat4& m, const glm::dvec3& p);
core::BSplineSurface transformed(const core::BSplineSurface& surface, const glm::dmat4& m);
// A reflection (negative determinant) turns normals inward unless a direction is reversed.
bool reversesOrientation(const glm::dmat4& m);
// Whether the map can be applied: finite and invertible (a zero scale flattens a patch away).
bool isUsable(const glm::dmat4& m);

} // namespace modeling
