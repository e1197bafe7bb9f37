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
// The lanes' first Newton runs: in, the start (the piece's local s, t) and whether the lane
// runs; out, how it ended, its root and, at a root, the 3D point and partials (finishOnNet's
// evaluation). Numbers as doubles so the kernel keeps them in vectors.
struct LaneNewton {
    static constexpr double kRunning = 0, kIdle = -1, kRoot = 1, kFailed = 2;
    alignas(64) double s[kPacketLanes], t[kPacketLanes], status[kPacketLanes];
    alignas(64) double iterations[kPacketLanes], closest[kPacketLanes];
    alignas(64) double position[3][kPacketLanes], du[3][kPacketLanes], dv[3][kPacketLanes];
};
// The lanes' rays, structure of arrays (PlaneRay's fields).
struct LaneRays {
    alignas(64) double ox[kPacketLanes], oy[kPacketLanes], oz[kPacketLanes];
    alignas(64) double dx[kPacketLanes], dy[kPacketLanes], dz[kPacketLanes];
    alignas(64) double ix[kPacketLanes], iy[kPacketLanes], iz[kPacketLanes];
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

// A packet's rays in both layouts, made once per packet: the scalar code reads PlaneRays, the
// kernels the structure of arrays.
struct PacketRays {
    LanePlanes planes;
    LaneRays rays;
};
// PlaneRay(rays[l]) for the packet's eight rays, to the bit, into both layouts.
void makePacketRays(const core::Ray* rays, PlaneRay* planes, PacketRays& soa);

// The lanes meeting one piece: every lane holds a real ray of the packet (active or not, so
// the kernels compute on real numbers); only active lanes are searched.
// Left uninitialised on purpose (a zeroing `rep stos` per callback cost more than the
// callback's culling): the caller fills every field.
struct PacketLanes {
    const PlaneRay* rays; // kPacketLanes of them
    const PacketRays* soa;
    bool active[kPacketLanes];
    double tMin[kPacketLanes], tMax[kPacketLanes];
};

// intersectPiece for every active lane: the same results, with the culling, the first Newton
// run and the quarters shared by the lanes.
void intersectPieceOnPacket(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                            const PatchPiece& piece, PacketLanes lanes,
                            const NewtonSettings& settings, LaneResults& out);

} // namespace render::detail
