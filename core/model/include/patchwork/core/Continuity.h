#pragma once
// Continuity across patch edges: which edges coincide (within a tolerance; either direction,
// any parametrisation and knot vectors, the seam of one closed patch included), and along each
// the largest position gap (G0), crease angle (G1) and difference of the normal curvatures
// across the edge (G2), measured on the exact surfaces.
#include "patchwork/core/BSplineSurface.h"

#include <atomic>
#include <string>
#include <vector>

namespace core {

// Edge e of a patch: 0 is u = u0, 1 is u = u1, 2 is v = v0, 3 is v = v1.
std::string edgeName(int edge); // "u0", "u1", "v0", "v1"

struct EdgeContinuity {
    size_t a, b;             // patch indices (a == b: a closed patch's seam)
    int edgeA, edgeB;        // as above
    bool reversed;           // b's edge runs the other way
    double gap = 0;          // largest distance between the edges' matched points (G0)
    double angle = 0;        // largest crease angle in radians (G1): 0 where smooth
    double curvatureJump = 0; // largest difference of normal curvature across the edge (G2)
    double relativeCurvatureJump = 0; // the same over max(|k|, 1 / size) there
    int continuity = -1;     // the highest of G0, G1, G2 met (-1: not even G0)
};

struct ContinuityTolerances {
    double match = 1e-3;     // edges closer than this (of the scene's size) are candidates
    double position = 1e-6;  // G0: gap at most this (of the scene's size)
    double angle = 1e-3;     // G1: crease at most this many radians
    double curvature = 1e-2; // G2: jump at most this of max(|k|, 1 / size)
};

// Every pair of coinciding edges among the surfaces, measured at `stations` points along each,
// in the order of the surfaces and their edges. When *cancel turns true (from another thread)
// it stops soon and returns nothing.
std::vector<EdgeContinuity> analyzeContinuity(const std::vector<const BSplineSurface*>& surfaces,
                                              const ContinuityTolerances& tolerances = {},
                                              int stations = 33,
                                              const std::atomic<bool>* cancel = nullptr);

} // namespace core
