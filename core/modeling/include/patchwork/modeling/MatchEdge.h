#pragma once
// Match an edge (like Rhino's MatchSrf): move the first one, two or three rows of a patch's
// control points at one edge so it joins a neighbour's edge with position (G0), tangent (G1)
// or curvature (G2) continuity. Both are first made compatible along the edge (degrees raised,
// knots united, exact); the other patch does not move. The continuity reached is then measured
// (core/Continuity.h), not assumed.
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/Continuity.h"

namespace modeling {

struct MatchedEdge {
    core::BSplineSurface surface;  // the moved patch
    core::EdgeContinuity measured; // the join as it is now
};

// Moves `surface`'s edge `edge` (core::edgeName numbering) onto `target`'s edge `targetEdge`
// at `level` 0, 1 or 2. The cross-edge derivatives keep the moved patch's own average speed
// (scaled, not copied), so its shape changes no more than the match needs. Refused when the
// edges do not coincide within `match` of their size (the edges must be the same curve up to
// a gap), or the patch has too few rows across the edge for the level (refine it first).
MatchedEdge matchEdge(const core::BSplineSurface& surface, int edge,
                      const core::BSplineSurface& target, int targetEdge, int level);

} // namespace modeling
