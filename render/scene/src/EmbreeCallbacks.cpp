// The direct method's user-geometry callbacks: Embree calls them for every box a ray (or a
// packet of rays) reaches; each runs the piece search and writes back what it found.
#include "EmbreeCallbacks.h"

#include <cmath>
#include <limits>
#include <new>

namespace render::detail {

namespace {

void countNewton(const NewtonResult& r, RayStats& stats);

// A hit outside a trimmed patch's region is no hit: the search goes on along the ray in the
// same piece (behind a hole the patch may be met again), root after root.
void keepInsideRegion(const GeometryRecord& g, unsigned primID, const PlaneRay& ray, double tMax,
                      const NewtonSettings& settings, NewtonResult& r) {
    if (!r.hit || !g.region || !(*g.onTrimBoundary)[primID])
        return;
    // Past the rejected root by more than its distance can be off (grazing rays included).
    const double step = 64 * settings.tolerance;
    int iterations = r.iterations;
    auto inside = [&](const NewtonResult& hit) {
        return g.region->containsWithin(hit.u, hit.v, hit.point.du, hit.point.dv, g.trimTolerance);
    };
    for (int tries = 0; r.hit && !inside(r); ++tries) {
        if (tries == 16) {
            r.hit = false;
            break;
        }
        r = intersectPiece(*g.surface, g.evaluator, g.pieces->pieces[primID], ray, r.t + step, tMax,
                           settings);
        iterations += r.iterations;
    }
    r.iterations = iterations;
}

NewtonResult newtonOn(const GeometryRecord& g, unsigned primID, const PlaneRay& ray,
                      const SurfaceExit* exit, RayStats& stats, double tMin, double tMax,
                      bool anyHit = false) {
    NewtonSettings settings = *g.newton;
    settings.anyHit = anyHit;
    settings.exit = exit;
    settings.patchIndex = g.patchIndex;
    NewtonResult r = intersectPiece(*g.surface, g.evaluator, g.pieces->pieces[primID], ray, tMin,
                                    tMax, settings);
    keepInsideRegion(g, primID, ray, tMax, settings, r);
    countNewton(r, stats);
    return r;
}

void countNewton(const NewtonResult& r, RayStats& stats) {
    ++stats.newtonCalls;
    stats.newtonIterations += static_cast<uint64_t>(r.iterations);
    stats.newtonFailures += r.failed ? 1 : 0;
}

// Where the lane's ray leaves a patch's surface, or null.
const SurfaceExit* exitOf(const TraceContext& ctx, unsigned lane) {
    return ctx.exits && ctx.exits[lane].patchIndex >= 0 ? &ctx.exits[lane] : nullptr;
}

// The ray leaves the surface of this piece, or of one it shares a region with, and cannot meet
// it again: nothing to search.
bool leavesPiece(const GeometryRecord& g, unsigned primID, const SurfaceExit* e,
                 const glm::dvec3& direction) {
    return e && e->patchIndex == g.patchIndex && e->pieceIndex >= 0 &&
           g.pieces->cannotMeet(e->pieceIndex, int(primID), direction, e->side, e->u, e->v);
}

// The lanes of a packet query meeting one piece, searched together.
void packetOn(const GeometryRecord& g, unsigned primID, TraceContext& ctx, const int* valid,
              RTCRayN* ray, unsigned n, bool anyHit, detail::LaneResults& out) {
    detail::PacketLanes lanes;
    lanes.rays = ctx.rays;
    lanes.soa = ctx.soa;
    for (unsigned i = 0; i < n; ++i) {
        lanes.active[i] = valid[i] != 0;
        lanes.exits[i] = exitOf(ctx, i);
        if (lanes.active[i] && leavesPiece(g, primID, lanes.exits[i], ctx.rays[i].direction)) {
            lanes.active[i] = false;
            new (&out.lane[i]) NewtonResult(detail::kCulledResult);
        }
        lanes.tMin[i] = RTCRayN_tnear(ray, n, i);
        const double tfar = RTCRayN_tfar(ray, n, i);
        lanes.tMax[i] = anyHit ? tfar : std::min(ctx.bestT[i], tfar);
    }
    NewtonSettings settings = *g.newton;
    settings.anyHit = anyHit;
    settings.patchIndex = g.patchIndex;
    detail::intersectPieceOnPacket(*g.surface, g.evaluator, g.pieces->pieces[primID], lanes,
                                   settings, out);
    for (unsigned i = 0; i < n; ++i)
        if (lanes.active[i]) {
            settings.exit = lanes.exits[i]; // as newtonOn gives it
            keepInsideRegion(g, primID, ctx.rays[i], lanes.tMax[i], settings, out.lane[i]);
            countNewton(out.lane[i], *ctx.stats);
        }
}

} // namespace

void pieceBounds(const RTCBoundsFunctionArguments* args) {
    const auto* g = static_cast<const GeometryRecord*>(args->geometryUserPtr);
    const core::Bounds& b = g->pieces->pieces[args->primID].bounds;
    const float pad = g->boxPadding;
    // Round outwards so the float box still contains the double one.
    auto lo = [&](double x) {
        return std::nextafter(static_cast<float>(x) - pad, -std::numeric_limits<float>::max());
    };
    auto hi = [&](double x) {
        return std::nextafter(static_cast<float>(x) + pad, std::numeric_limits<float>::max());
    };
    RTCBounds* o = args->bounds_o;
    o->lower_x = lo(b.lo.x);
    o->lower_y = lo(b.lo.y);
    o->lower_z = lo(b.lo.z);
    o->upper_x = hi(b.hi.x);
    o->upper_y = hi(b.hi.y);
    o->upper_z = hi(b.hi.z);
}

void pieceIntersect(const RTCIntersectFunctionNArguments* args) {
    const auto* g = static_cast<const GeometryRecord*>(args->geometryUserPtr);
    auto& ctx = *reinterpret_cast<TraceContext*>(args->context);
    ctx.makePlanes();
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
    detail::LaneResults results;
    const bool packet = args->N == unsigned(detail::kPacketLanes) && ctx.soa;
    if (packet)
        packetOn(*g, args->primID, ctx, args->valid, ray, args->N, false, results);
    for (unsigned i = 0; i < args->N; ++i) {
        if (!args->valid[i])
            continue;
        const unsigned lane = ctx.lane(i, args->N);
        float& tfar = RTCRayN_tfar(ray, args->N, i);
        if (!packet)
            new (&results.lane[i])
                NewtonResult(newtonOn(*g, args->primID, ctx.rays[lane], exitOf(ctx, lane),
                                      *ctx.stats, RTCRayN_tnear(ray, args->N, i),
                                      std::min(ctx.bestT[lane], static_cast<double>(tfar))));
        const NewtonResult& r = results.lane[i];
        if (!r.hit)
            continue;
        ctx.bestT[lane] = r.t;
        ctx.best[lane] = r;
        tfar = static_cast<float>(r.t);
        RTCHitN_u(hit, args->N, i) = static_cast<float>(r.u);
        RTCHitN_v(hit, args->N, i) = static_cast<float>(r.v);
        RTCHitN_Ng_x(hit, args->N, i) = RTCHitN_Ng_y(hit, args->N, i) = 0;
        RTCHitN_Ng_z(hit, args->N, i) = 1;
        RTCHitN_primID(hit, args->N, i) = args->primID;
        RTCHitN_geomID(hit, args->N, i) = args->geomID;
        RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
    }
}

void pieceOccluded(const RTCOccludedFunctionNArguments* args) {
    const auto* g = static_cast<const GeometryRecord*>(args->geometryUserPtr);
    auto& ctx = *reinterpret_cast<TraceContext*>(args->context);
    ctx.makePlanes();
    detail::LaneResults results;
    const bool packet = args->N == unsigned(detail::kPacketLanes) && ctx.soa;
    if (packet)
        packetOn(*g, args->primID, ctx, args->valid, args->ray, args->N, true, results);
    for (unsigned i = 0; i < args->N; ++i) {
        if (!args->valid[i])
            continue;
        const unsigned lane = ctx.lane(i, args->N);
        float& tfar = RTCRayN_tfar(args->ray, args->N, i);
        const SurfaceExit* exit = packet ? nullptr : exitOf(ctx, lane);
        const bool hit = packet ? results.lane[i].hit
                         : leavesPiece(*g, args->primID, exit, ctx.rays[lane].direction)
                             ? false
                             : newtonOn(*g, args->primID, ctx.rays[lane], exit, *ctx.stats,
                                        RTCRayN_tnear(args->ray, args->N, i), tfar,
                                        /*anyHit=*/true)
                                   .hit;
        if (hit)
            tfar = -std::numeric_limits<float>::infinity();
    }
}

void fillRay(RTCRay& r, const core::Ray& ray, double tMin, double tMax) {
    r.org_x = static_cast<float>(ray.origin.x);
    r.org_y = static_cast<float>(ray.origin.y);
    r.org_z = static_cast<float>(ray.origin.z);
    r.dir_x = static_cast<float>(ray.direction.x);
    r.dir_y = static_cast<float>(ray.direction.y);
    r.dir_z = static_cast<float>(ray.direction.z);
    r.tnear = static_cast<float>(tMin);
    r.tfar = tMax >= std::numeric_limits<float>::max() ? std::numeric_limits<float>::infinity()
                                                       : static_cast<float>(tMax);
    r.time = 0;
    r.mask = 0xFFFFFFFF;
    r.id = 0;
    r.flags = 0;
}

// Lane k of an Embree packet from a double ray (as fillRay does for single rays).
void fillLane(RTCRay8& packet, int k, const core::Ray& ray, double tMin, double tMax) {
    RTCRay single;
    fillRay(single, ray, tMin, tMax);
    packet.org_x[k] = single.org_x;
    packet.org_y[k] = single.org_y;
    packet.org_z[k] = single.org_z;
    packet.dir_x[k] = single.dir_x;
    packet.dir_y[k] = single.dir_y;
    packet.dir_z[k] = single.dir_z;
    packet.tnear[k] = single.tnear;
    packet.tfar[k] = single.tfar;
    packet.time[k] = 0;
    packet.mask[k] = 0xFFFFFFFF;
    packet.id[k] = unsigned(k);
    packet.flags[k] = 0;
}

} // namespace render::detail
