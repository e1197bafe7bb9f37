#pragma once
// The first stage of the piece search (hull test, Newton from the starting point) for up to
// eight rays of a packet at once: the projection of the net and the Bezier sums run SIMD
// across the rays (Highway), the rest per ray with the single-ray code. Each ray gets exactly
// what the single-ray search would give it.
#include "PieceSearch.h"

#include <glm/vec3.hpp>

namespace render::detail {

inline constexpr int kPacketLanes = 8;

// Per control point k, per lane l: X[k * 8 + l], Y[k * 8 + l].
struct LaneNet {
    static constexpr int kMaxPoints = 64; // nets above degree 7 go the single-ray way
    alignas(64) double x[kMaxPoints * kPacketLanes];
    alignas(64) double y[kMaxPoints * kPacketLanes];
};
struct LaneSamples {
    alignas(64) double s[kPacketLanes], t[kPacketLanes];
    alignas(64) double f1[kPacketLanes], f2[kPacketLanes];
    alignas(64) double ds1[kPacketLanes], dt1[kPacketLanes], ds2[kPacketLanes], dt2[kPacketLanes];
};
// The lanes' rays, structure of arrays (PlaneRay's fields).
struct LaneRays {
    alignas(64) double ox[kPacketLanes], oy[kPacketLanes], oz[kPacketLanes];
    alignas(64) double dx[kPacketLanes], dy[kPacketLanes], dz[kPacketLanes];
    alignas(64) double ix[kPacketLanes], iy[kPacketLanes], iz[kPacketLanes];
    alignas(64) double tMin[kPacketLanes], tMax[kPacketLanes];
};
// Per-lane answers of the culling tests and the starting points (1.0: culled).
struct LaneTests {
    alignas(64) double culled[kPacketLanes];
    alignas(64) double s[kPacketLanes], t[kPacketLanes];
};
struct LanePlanes {
    alignas(64) double n1x[kPacketLanes], n1y[kPacketLanes], n1z[kPacketLanes], d1[kPacketLanes];
    alignas(64) double n2x[kPacketLanes], n2y[kPacketLanes], n2z[kPacketLanes], d2[kPacketLanes];
};

// Results per lane, left unconstructed until a lane needs one (a packet callback runs per
// candidate piece: zeroing eight results each time cost more than the search).
struct LaneResults {
    union {
        NewtonResult lane[kPacketLanes];
    };
    LaneResults() {}
};

struct PacketLanes {
    const PlaneRay* rays[kPacketLanes];
    bool active[kPacketLanes];
    double tMin[kPacketLanes], tMax[kPacketLanes];
};

// For each active lane: culled[l] when the net's hull misses the ray, otherwise first[l] is
// the first Newton run's result; `net` receives the projection. The piece must have a net (usesNet).
void firstStageOnPacket(const PatchPiece& piece, const PacketLanes& lanes,
                        const NewtonSettings& settings, LaneNet& net, LaneResults& first,
                        bool* culled);

// intersectPiece for every active lane: the same results, with the first stage shared.
void intersectPieceOnPacket(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                            const PatchPiece& piece, PacketLanes lanes,
                            const NewtonSettings& settings, LaneResults& out);

} // namespace render::detail
