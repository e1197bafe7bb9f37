#pragma once
// The packet search's SIMD kernels over eight lanes (PacketKernels.cpp, Google Highway): the
// lanes' data in structure-of-arrays form and one entry point per kernel. Each kernel repeats
// the single-ray code's arithmetic operation for operation.
#include "patchwork/render/PieceSearch.h"

#include "patchwork/core/Camera.h"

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
// Per-lane root counts from the boundary's winding (rootCountByWinding; -1: no count).
struct LaneRoots {
    alignas(64) double roots[kPacketLanes];
};
struct LanePlanes {
    alignas(64) double n1x[kPacketLanes], n1y[kPacketLanes], n1z[kPacketLanes], d1[kPacketLanes];
    alignas(64) double n2x[kPacketLanes], n2y[kPacketLanes], n2z[kPacketLanes], d2[kPacketLanes];
};

// A packet's rays in both layouts, made once per packet: the scalar code reads PlaneRays, the
// kernels the structure of arrays.
struct PacketRays {
    LanePlanes planes;
    LaneRays rays;
};
// PlaneRay(rays[l]) for the packet's eight rays, to the bit, into both layouts.
void makePacketRays(const core::Ray* rays, PlaneRay* planes, PacketRays& soa);

// The net's points seen along every lane's ray: (f1, f2) per point and lane.
void projectNetOnLanes(const LanePlanes& planes, const glm::dvec3* points, int count, LaneNet& net);
// missesBoxOrSlab per lane: culled[l] = 1 when lane l's part in (tMin, tMax) misses.
void boxOrSlabOnLanes(const PatchPiece& piece, const LaneRays& rays, const double* tMin,
                      const double* tMax, double tolerance, LaneTests& out);
// missesHull per lane on the projected net; lanes with culled[l] != 0 stay culled.
void hullOnLanes(const LaneNet& net, int count, double tolerance, LaneTests& out);
// startingPoint per lane, into s and t.
void startsOnLanes(const PatchPiece& piece, const LaneRays& rays, LaneTests& out);
// rootCountByWinding per lane for a polynomial net of nu x nv points (WindingKernel.cpp), on
// the lanes whose ray the piece meets at most once (single[l] != 0, as singleRootFor says);
// -1 on the others.
void windingOnLanes(const LaneNet& net, int nu, int nv, const double* single, double tolerance,
                    LaneRoots& out);
// The first Newton run of every running lane (LaneNewton says which), in lockstep.
void newtonOnLanes(const PatchPiece& piece, const LaneNet& net, const NewtonSettings& settings,
                   LaneNewton& io);

} // namespace render::detail
