// The piece search for the lanes of a packet that meet one piece: the same decisions as the
// single-ray search, made for all lanes at once with the kernels of PacketKernels.cpp.
#include "patchwork/render/PacketNewton.h"

#include <new>

namespace render::detail {

namespace {

// intersectPieceOnPacket for lanes that all meet the piece's box and slab.
void searchPiece(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                 const PatchPiece& piece, const PacketLanes& lanes, const NewtonSettings& settings,
                 NewtonResult* out);

// missesBoxOrSlab for the active lanes: those that miss are no longer active (missed[l] set).
// False when no lane is left.
bool keepMeetingBoxOrSlab(const PatchPiece& piece, PacketLanes& lanes, double tolerance,
                          bool* missed) {
    LaneTests tests;
    boxOrSlabOnLanes(piece, lanes.soa->rays, lanes.tMin, lanes.tMax, tolerance, tests);
    bool any = false;
    for (int l = 0; l < kPacketLanes; ++l) {
        missed[l] = lanes.active[l] && tests.culled[l] != 0;
        lanes.active[l] = lanes.active[l] && !missed[l];
        any |= lanes.active[l];
    }
    return any;
}

// rootCountByWinding for the lanes in `counted` (-1 for the others): the kernel for a
// polynomial net, the scalar count for a rational one.
void rootCountsOnPacket(const PatchPiece& piece, const PacketLanes& lanes, const bool* counted,
                        const LaneNet& net, double tolerance, int* roots) {
    for (int l = 0; l < kPacketLanes; ++l)
        roots[l] = -1;
    if (!countsByWinding(piece))
        return;
    if (piece.net.weights) {
        for (int l = 0; l < kPacketLanes; ++l)
            if (counted[l])
                roots[l] = rootCountByWinding(piece, net.x + l, net.y + l, kPacketLanes,
                                              lanes.rays[l].direction, tolerance);
        return;
    }
    alignas(64) double single[kPacketLanes];
    for (int l = 0; l < kPacketLanes; ++l)
        single[l] = counted[l] && piece.singleRootFor(lanes.rays[l].direction) ? 1.0 : 0.0;
    LaneRoots found;
    windingOnLanes(net, piece.net.du + 1, piece.net.dv + 1, single, tolerance, found);
    for (int l = 0; l < kPacketLanes; ++l)
        if (counted[l])
            roots[l] = int(found.roots[l]);
}

// The first run of every active lane, then the hull test where intersectPiece makes it
// (culled[l] says which lanes it culled).
void firstStageOnPacket(const PatchPiece& piece, const PacketLanes& lanes,
                        const NewtonSettings& settings, LaneNet& net, NewtonResult* first,
                        bool* culled) {
    LaneTests tests;
    projectNetOnLanes(lanes.soa->planes, piece.hull, piece.hullSize, net);
    startsOnLanes(piece, lanes.soa->rays, tests);

    LaneNewton newton;
    const double pu = piece.u1 - piece.u0, pv = piece.v1 - piece.v0;
    for (int l = 0; l < kPacketLanes; ++l) {
        culled[l] = false;
        newton.status[l] = LaneNewton::kIdle;
        newton.s[l] = newton.t[l] = 0.5;
        if (!lanes.active[l])
            continue;
        newton.status[l] = LaneNewton::kRunning;
        newton.s[l] = tests.s[l];
        newton.t[l] = tests.t[l];
    }
    newtonOnLanes(piece, net, settings, newton);
    bool tested[kPacketLanes] = {}, hullTest = false;
    for (int l = 0; l < kPacketLanes; ++l) {
        tests.culled[l] = 1.0; // the hull kernel skips these lanes
        if (!lanes.active[l])
            continue;
        NewtonResult& r = *new (&first[l]) NewtonResult(kFreshResult);
        r.iterations = int(newton.iterations[l]);
        r.closest = newton.closest[l];
        if (newton.status[l] == LaneNewton::kRoot) {
            r.u = piece.u0 + newton.s[l] * pu; // as finishOnNet
            r.v = piece.v0 + newton.t[l] * pv;
            r.point.position = {newton.position[0][l], newton.position[1][l],
                                newton.position[2][l]};
            r.point.du = {newton.du[0][l], newton.du[1][l], newton.du[2][l]};
            r.point.dv = {newton.dv[0][l], newton.dv[1][l], newton.dv[2][l]};
            finishRoot(piece, lanes.rays[l], lanes.tMin[l], lanes.tMax[l], settings, r);
        } else {
            r.failed = true;
        }
        if (needsHullTest(piece, lanes.rays[l], settings, r)) {
            tests.culled[l] = 0.0;
            tested[l] = hullTest = true;
        }
    }
    if (!hullTest)
        return;
    // missesAfterFirstRun for the lanes tested: the boundary's count, and the hull test for
    // the lanes it cannot count.
    int roots[kPacketLanes];
    rootCountsOnPacket(piece, lanes, tested, net, settings.tolerance, roots);
    hullTest = false;
    for (int l = 0; l < kPacketLanes; ++l) {
        tests.culled[l] = 1.0;
        if (tested[l] && roots[l] < 0) {
            tests.culled[l] = 0.0;
            hullTest = true;
        }
    }
    if (hullTest)
        hullOnLanes(net, piece.hullSize, settings.tolerance, tests);
    for (int l = 0; l < kPacketLanes; ++l)
        if (tested[l] && (roots[l] == 0 || (roots[l] < 0 && tests.culled[l] != 0))) {
            culled[l] = true;
            first[l] = culledAfter(first[l]);
        }
}

// searchAfter's quarters for the lanes in `pending`, a packet at a time: each lane meets the
// quarters in the same order with the same tMax as its single ray would.
void quartersOnPacket(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                      const PatchPiece* quarters, const PacketLanes& lanes, const bool* pending,
                      const NewtonSettings& settings, NewtonResult* out) {
    PacketLanes sub = lanes;
    int iterations[kPacketLanes] = {};
    for (int l = 0; l < kPacketLanes; ++l) {
        sub.active[l] = pending[l];
        if (!pending[l])
            continue;
        if (out[l].hit)
            sub.tMax[l] = out[l].t;
        iterations[l] = out[l].iterations;
    }
    for (int q = 0; q < 4; ++q) {
        bool any = false;
        for (int l = 0; l < kPacketLanes; ++l)
            any |= sub.active[l];
        if (!any)
            break;
        // Most lanes here passed through the parent's hull beside the surface and miss every
        // quarter's box or slab: a quarter no lane meets is passed over without the search
        // (a culled result changes nothing below).
        PacketLanes meeting = sub;
        bool missed[kPacketLanes];
        if (!keepMeetingBoxOrSlab(quarters[q], meeting, settings.tolerance, missed))
            continue;
        LaneResults found;
        searchPiece(surface, evaluator, quarters[q], meeting, settings, found.lane);
        for (int l = 0; l < kPacketLanes; ++l) {
            if (!meeting.active[l])
                continue;
            const NewtonResult& r = found.lane[l];
            iterations[l] += r.iterations;
            if (r.hit && (!out[l].hit || r.t < out[l].t)) {
                out[l] = r;
                sub.tMax[l] = r.t;
            }
            if (out[l].hit && settings.anyHit)
                sub.active[l] = false;
        }
    }
    for (int l = 0; l < kPacketLanes; ++l)
        if (pending[l]) {
            out[l].iterations = iterations[l];
            out[l].failed = !out[l].hit && out[l].failed;
        }
}

void searchPiece(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                 const PatchPiece& piece, const PacketLanes& lanes, const NewtonSettings& settings,
                 NewtonResult* out) {
    int active = 0; // out's lanes are constructed as their answer is known
    for (int l = 0; l < kPacketLanes; ++l)
        active += lanes.active[l];
    const bool packet =
        active >= 2 && usesNet(piece, evaluator) && piece.hullSize <= LaneNet::kMaxPoints;
    if (!packet) {
        NewtonSettings single = settings;
        for (int l = 0; l < kPacketLanes; ++l)
            if (lanes.active[l]) {
                single.exit = lanes.exits[l];
                new (&out[l]) NewtonResult(intersectPiece(surface, evaluator, piece, lanes.rays[l],
                                                          lanes.tMin[l], lanes.tMax[l], single));
            }
        return;
    }
    bool culled[kPacketLanes] = {};
    thread_local LaneNet net; // large: one per thread (quarters reuse it after their parent)
    firstStageOnPacket(piece, lanes, settings, net, out, culled);
    // What searchAfter does after the first run: settled lanes are done; the quarters, as a
    // packet, or at the finest level each lane on its own.
    bool pending[kPacketLanes] = {};
    int unsettled = 0;
    for (int l = 0; l < kPacketLanes; ++l) {
        if (!lanes.active[l])
            continue;
        if (culled[l])
            continue; // firstStageOnPacket made it a culled result
        pending[l] = !settles(piece, lanes.rays[l], settings, out[l]) &&
                     !provedBelow(piece, lanes.rays[l], lanes.tMin[l], lanes.exits[l],
                                  settings.patchIndex, out[l]);
        unsettled += pending[l];
    }
    if (unsettled == 0)
        return;
    if (const PatchPiece* quarters = piece.quarters())
        return quartersOnPacket(surface, evaluator, quarters, lanes, pending, settings, out);
    for (int l = 0; l < kPacketLanes; ++l)
        if (pending[l]) {
            const ProjectedNet projected(piece.hullSize, net.x + l, net.y + l, kPacketLanes);
            out[l] = searchAfter(surface, evaluator, piece, projected, lanes.rays[l], lanes.tMin[l],
                                 lanes.tMax[l], settings, out[l]); // provedBelow was asked above
        }
}

} // namespace

void intersectPieceOnPacket(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                            const PatchPiece& piece, PacketLanes lanes,
                            const NewtonSettings& settings, LaneResults& results) {
    if (piece.hullSize > 0) { // as intersectPiece tests it
        bool missed[kPacketLanes];
        keepMeetingBoxOrSlab(piece, lanes, settings.tolerance, missed);
        for (int l = 0; l < kPacketLanes; ++l)
            if (missed[l])
                new (&results.lane[l]) NewtonResult(kCulledResult);
    }
    searchPiece(surface, evaluator, piece, lanes, settings, results.lane);
}

} // namespace render::detail
