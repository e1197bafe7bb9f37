#pragma once
// The piece search for up to eight rays of a packet at once: culling, the first Newton run
// and the quarters shared by the lanes (SIMD kernels in PacketKernels.h), the finest level's
// restarts and subdivision per ray with the single-ray code. Each ray gets exactly what the
// single-ray search would give it.
#include "patchwork/render/PacketKernels.h"

namespace render::detail {

// Results per lane, left unconstructed until a lane needs one (a packet callback runs per
// candidate piece: zeroing eight results each time cost more than the search).
struct LaneResults {
    union {
        NewtonResult lane[kPacketLanes];
    };
    LaneResults() {}
};

// The lanes meeting one piece: every lane holds a real ray of the packet (active or not, so
// the kernels compute on real numbers); only active lanes are searched.
// Left uninitialised on purpose (a zeroing `rep stos` per callback cost more than the
// callback's culling): the caller fills every field.
struct PacketLanes {
    const PlaneRay* rays; // kPacketLanes of them
    const PacketRays* soa;
    bool active[kPacketLanes];
    double tMin[kPacketLanes], tMax[kPacketLanes];
    const SurfaceExit* exits[kPacketLanes]; // NewtonSettings::exit per lane
};

// intersectPiece for every active lane: the same results, with the culling, the first Newton
// run and the quarters shared by the lanes.
void intersectPieceOnPacket(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                            const PatchPiece& piece, PacketLanes lanes,
                            const NewtonSettings& settings, LaneResults& out);

} // namespace render::detail
