#pragma once
// What bounds a Bezier piece's normals (NormalCones.cpp): the cross products of its tangent
// generators, the round cone about their mean that PatchPiece keeps from the build, and the
// tighter fan of their extreme rays that it makes when a ray first needs it.
#include "patchwork/render/PatchPieces.h"

#include <vector>

namespace render {

// The unit cross products of the net's u and v tangent generators (S_u and S_v are
// non-negative combinations of them, so every normal S_u x S_v is one of the products); false
// when two generators are parallel (no normal bound).
bool generatorNormals(int nu, int nv, const glm::dvec3* points, const double* weights,
                      std::vector<glm::dvec3>& normals);

// The round cone about the generator normals' mean, as wide as the widest (sine > 1: none).
PatchPiece::NormalCone normalConeOf(int nu, int nv, const glm::dvec3* points,
                                    const double* weights);

// The fan of a cone's generator normals: their conic hull's extreme rays, or an octagon of
// rays round it when it has more than NormalFan::kRays. count 0 when there is no cone.
PatchPiece::NormalFan normalFanOf(int nu, int nv, const glm::dvec3* points, const double* weights);

} // namespace render
