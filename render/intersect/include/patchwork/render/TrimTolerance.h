#pragma once
// How near a trim curve a hit counts as inside its patch, for every intersection method.
#include "patchwork/core/Scene.h"

#include <algorithm>

namespace render {

// The patch's edge tolerance (a CAD file's trims are only that close to the true edges), and
// never less than ten times the intersection's own tolerance: a hit on a curve two patches
// share must go to one of them, whatever the half-open rule says on the curve itself.
inline double trimTolerance(const core::PatchObject& patch, double intersectionTolerance) {
    return std::max(patch.edgeTolerance, 10 * intersectionTolerance);
}

} // namespace render
