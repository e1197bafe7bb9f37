#include "patchwork/render/RenderScene.h"

#include "PacketNewton.h"

#include "patchwork/tessellation/PatchTessellation.h"

#include <embree3/rtcore.h>

#include <glm/geometric.hpp>

#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>

namespace render {

RayStats& RayStats::operator+=(const RayStats& o) {
    rays += o.rays;
    primaryRays += o.primaryRays;
    primaryHits += o.primaryHits;
    newtonCalls += o.newtonCalls;
    newtonIterations += o.newtonIterations;
    newtonFailures += o.newtonFailures;
    return *this;
}

namespace {

// What a geometry id stands for.
struct GeometryRecord {
    enum class Kind { MeshTriangles, PatchTriangles, PatchPieces } kind;
    int patchIndex = -1;
    int meshIndex = -1;
    const core::Material* material = nullptr;
    // Triangles: vertex attributes for shading, indexed like Embree's index buffer.
    std::vector<uint32_t> indices;
    const std::vector<glm::dvec3>* normals = nullptr; // per vertex, or null: flat shading
    const std::vector<glm::dvec2>* uvs = nullptr;
    std::vector<glm::dvec3> positions; // double copies for exact flat normals
    // Patch pieces.
    const core::BSplineSurface* surface = nullptr;
    const PatchPieces* pieces = nullptr;
    const core::TrimRegion* region = nullptr;              // trimmed patches only
    const std::vector<uint8_t>* onTrimBoundary = nullptr; // per piece
    core::EvaluatorKind evaluator = core::EvaluatorKind::DeBoor;
    const NewtonSettings* newton = nullptr;
    float boxPadding = 0;
};

// Embree hands our callbacks this context; the double-precision rays and the best patch hits
// live beside Embree's single-precision rays, one entry per lane (one for single rays).
// A packet's eight rays (lanes past `count` repeat the first, so every lane holds a real ray)
// and, once made, their planes in both layouts.
struct PacketPlanes {
    core::Ray rays[8];
    PlaneRay planes[8];
    alignas(64) detail::PacketRays soa;
    PacketPlanes(const core::Ray* in, int count) {
        for (int k = 0; k < 8; ++k)
            rays[k] = in[k < count ? k : 0];
    }
    void make() { detail::makePacketRays(rays, planes, soa); }
};

struct TraceContext {
    RTCIntersectContext embree; // must stay the first member
    const PlaneRay* rays;
    const detail::PacketRays* soa = nullptr; // packets only
    const SurfaceExit* exits = nullptr;      // per lane, or null: rays from no surface
    RayStats* stats;
    double* bestT;
    NewtonResult* best;
    unsigned width; // lanes: 1, or the packet's size
    // A packet's planes are made on its first callback: most packets of a frame (background,
    // triangles only) never reach a patch piece.
    PacketPlanes* unmade = nullptr;
    void makePlanes() {
        if (unmade) {
            unmade->make();
            unmade = nullptr;
        }
    }

    TraceContext(const PlaneRay* planes, RayStats& rayStats, double* bestTs, NewtonResult* bests,
                 unsigned lanes)
        : rays(planes), stats(&rayStats), bestT(bestTs), best(bests), width(lanes) {
        rtcInitIntersectContext(&embree);
        if (lanes > 1)
            embree.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    }
    // Embree calls packet queries' callbacks with the packet's width and a mask.
    unsigned lane(unsigned i, unsigned n) const {
        assert(width == 1 ? n == 1 : n == width);
        (void)n;
        return width == 1 ? 0 : i;
    }
};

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
    for (int tries = 0; r.hit && !g.region->contains(r.u, r.v); ++tries) {
        if (tries == 16) {
            r.hit = false;
            break;
        }
        r = intersectPiece(*g.surface, g.evaluator, g.pieces->pieces[primID], ray, r.t + step,
                           tMax, settings);
        iterations += r.iterations;
    }
    r.iterations = iterations;
}

NewtonResult newtonOn(const GeometryRecord& g, unsigned primID, const PlaneRay& ray,
                      RayStats& stats, double tMin, double tMax, bool anyHit = false) {
    NewtonSettings settings = *g.newton;
    settings.anyHit = anyHit;
    NewtonResult r =
        intersectPiece(*g.surface, g.evaluator, g.pieces->pieces[primID], ray, tMin, tMax, settings);
    keepInsideRegion(g, primID, ray, tMax, settings, r);
    countNewton(r, stats);
    return r;
}

void countNewton(const NewtonResult& r, RayStats& stats) {
    ++stats.newtonCalls;
    stats.newtonIterations += static_cast<uint64_t>(r.iterations);
    stats.newtonFailures += r.failed ? 1 : 0;
}

// The lanes of a packet query meeting one piece, searched together.
// The ray leaves the surface of this piece, or of one it shares a region with, and cannot meet
// it again: nothing to search.
bool leavesPiece(const GeometryRecord& g, unsigned primID, const TraceContext& ctx,
                 unsigned lane) {
    if (!ctx.exits)
        return false;
    const SurfaceExit& e = ctx.exits[lane];
    return e.patchIndex == g.patchIndex && e.pieceIndex >= 0 &&
           g.pieces->cannotMeet(e.pieceIndex, int(primID), ctx.rays[lane].direction, e.side, e.u,
                                e.v);
}

void packetOn(const GeometryRecord& g, unsigned primID, TraceContext& ctx, const int* valid,
              RTCRayN* ray, unsigned n, bool anyHit, detail::LaneResults& out) {
    detail::PacketLanes lanes;
    lanes.rays = ctx.rays;
    lanes.soa = ctx.soa;
    for (unsigned i = 0; i < n; ++i) {
        lanes.active[i] = valid[i] != 0;
        if (lanes.active[i] && leavesPiece(g, primID, ctx, i)) {
            lanes.active[i] = false;
            new (&out.lane[i]) NewtonResult(detail::kCulledResult);
        }
        lanes.tMin[i] = RTCRayN_tnear(ray, n, i);
        const double tfar = RTCRayN_tfar(ray, n, i);
        lanes.tMax[i] = anyHit ? tfar : std::min(ctx.bestT[i], tfar);
    }
    NewtonSettings settings = *g.newton;
    settings.anyHit = anyHit;
    detail::intersectPieceOnPacket(*g.surface, g.evaluator, g.pieces->pieces[primID], lanes,
                                   settings, out);
    for (unsigned i = 0; i < n; ++i)
        if (lanes.active[i]) {
            keepInsideRegion(g, primID, ctx.rays[i], lanes.tMax[i], settings, out.lane[i]);
            countNewton(out.lane[i], *ctx.stats);
        }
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
            new (&results.lane[i]) NewtonResult(
                newtonOn(*g, args->primID, ctx.rays[lane], *ctx.stats,
                         RTCRayN_tnear(ray, args->N, i),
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
        const bool hit = packet ? results.lane[i].hit
                         : leavesPiece(*g, args->primID, ctx, lane)
                             ? false
                             : newtonOn(*g, args->primID, ctx.rays[lane], *ctx.stats,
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

// One Embree device for the process: creating one per scene (per edit, in live rendering) cost
// time and raced inside Embree's thread setup (ThreadSanitizer). Devices are thread-safe.
RTCDevice sharedDevice() {
    static RTCDevice device = rtcNewDevice("verbose=0");
    return device;
}

} // namespace

struct RenderScene::Embree {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<std::unique_ptr<GeometryRecord>> records; // indexed by geometry id
    std::vector<std::vector<uint32_t>> meshIndices;       // triangulated s3d meshes
    ~Embree() {
        if (scene)
            rtcReleaseScene(scene);
        if (device)
            rtcReleaseDevice(device);
    }

    unsigned attach(RTCGeometry geometry, std::unique_ptr<GeometryRecord> record) {
        rtcSetGeometryUserData(geometry, record.get());
        rtcCommitGeometry(geometry);
        const unsigned id = rtcAttachGeometry(scene, geometry);
        rtcReleaseGeometry(geometry);
        if (records.size() <= id)
            records.resize(id + 1);
        records[id] = std::move(record);
        return id;
    }

    void addTriangles(const std::vector<glm::dvec3>& positions, std::vector<uint32_t> indices,
                      std::unique_ptr<GeometryRecord> record) {
        if (indices.empty())
            return;
        RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                              RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                              positions.size()));
        for (size_t i = 0; i < positions.size(); ++i)
            for (int c = 0; c < 3; ++c)
                v[3 * i + c] = static_cast<float>(positions[i][c]);
        auto* idx = static_cast<uint32_t*>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(uint32_t), indices.size() / 3));
        std::copy(indices.begin(), indices.end(), idx);
        record->indices = std::move(indices);
        record->positions = positions;
        attach(geom, std::move(record));
    }
};

namespace {

// Direct method on a trimmed patch: pieces wholly outside the region go, pieces a curve may
// cross are marked for testing their hits.
void applyTrims(PatchGeometry& g) {
    const auto [u0, u1] = g.surface.domain(core::ParamDir::U);
    const auto [v0, v1] = g.surface.domain(core::ParamDir::V);
    g.region = std::make_unique<const core::TrimRegion>(g.trims, u0, u1, v0, v1);
    std::vector<PatchPiece> kept;
    for (PatchPiece& piece : g.pieces.pieces) {
        const bool crossed = g.region->crossedBy(piece.u0, piece.u1, piece.v0, piece.v1);
        if (!crossed &&
            !g.region->contains(0.5 * (piece.u0 + piece.u1), 0.5 * (piece.v0 + piece.v1)))
            continue;
        g.onTrimBoundary.push_back(crossed ? 1 : 0);
        kept.push_back(std::move(piece));
    }
    g.pieces.pieces = std::move(kept);
}

std::shared_ptr<const PatchGeometry> buildPatchGeometry(const core::PatchObject& patch,
                                                        const GeometrySettings& settings) {
    const core::BSplineSurface& surface = patch.surface;
    auto g = std::make_shared<PatchGeometry>();
    g->surface = surface;
    g->trims = patch.trims;
    g->settings = settings;
    if (settings.method == Method::Direct) {
        g->pieces = subdividePatch(surface, settings.subdivision);
        if (!g->trims.empty())
            applyTrims(*g);
    } else
        g->triangles =
            tessellation::tessellatePatch(patch, settings.tessellationLevel, settings.evaluator);
    return g;
}

bool reusable(const PatchGeometry& g, const core::PatchObject& patch, const GeometrySettings& st) {
    const core::BSplineSurface& s = patch.surface;
    if (g.trims != patch.trims)
        return false;
    if (g.settings.method != st.method || g.settings.evaluator != st.evaluator)
        return false;
    if (st.method == Method::Direct ? !(g.settings.subdivision == st.subdivision)
                                    : g.settings.tessellationLevel != st.tessellationLevel)
        return false;
    return g.surface == s;
}

} // namespace

RenderScene::RenderScene(std::shared_ptr<const core::Scene> scene, const GeometrySettings& settings,
                         const RenderScene* previous)
    : RenderScene(std::move(scene), settings, previous, nullptr) {}

core::Result<std::shared_ptr<const RenderScene>>
RenderScene::build(std::shared_ptr<const core::Scene> scene, const GeometrySettings& settings,
                   const RenderScene* previous, const std::atomic<bool>& cancel) {
    std::shared_ptr<const RenderScene> built(
        new RenderScene(std::move(scene), settings, previous, &cancel));
    if (built->m_cancelled)
        return core::Error::cancelled();
    return built;
}

RenderScene::RenderScene(std::shared_ptr<const core::Scene> scene, const GeometrySettings& settings,
                         const RenderScene* previous, const std::atomic<bool>* cancel)
    : m_scene(std::move(scene)), m_settings(settings), m_embree(std::make_unique<Embree>()) {
    const auto start = std::chrono::steady_clock::now();
    m_sceneSize = render::sceneSize(*m_scene);
    m_newton.tolerance = settings.newtonTolerance > 0 ? settings.newtonTolerance
                                                      : kNewtonToleranceFraction * m_sceneSize;

    m_embree->device = sharedDevice();
    if (!m_embree->device)
        throw core::Error::io("Embree could not create a device");
    rtcRetainDevice(m_embree->device);
    m_embree->scene = rtcNewScene(m_embree->device);
    rtcSetSceneFlags(m_embree->scene, RTC_SCENE_FLAG_ROBUST);
    if (cancel)
        rtcSetSceneProgressMonitorFunction(
            m_embree->scene,
            [](void* flag, double) { return !static_cast<const std::atomic<bool>*>(flag)->load(); },
            const_cast<std::atomic<bool>*>(cancel));

    const auto& patches = m_scene->patches;
    m_patchGeometry.resize(patches.size());
    if (settings.method == Method::Reference) { // no Embree geometry: the reference does all
        m_reference = std::make_unique<const ReferenceIntersector>(*m_scene, settings.newtonTolerance);
        rtcCommitScene(m_embree->scene);
        m_buildSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return;
    }
    for (size_t i = 0; i < patches.size(); ++i) {
        if (cancel && cancel->load()) {
            m_cancelled = true;
            return;
        }
        if (previous && i < previous->m_patchGeometry.size() && previous->m_patchGeometry[i] &&
            reusable(*previous->m_patchGeometry[i], patches[i], settings))
            m_patchGeometry[i] = previous->m_patchGeometry[i];
        else
            m_patchGeometry[i] = buildPatchGeometry(patches[i], settings);

        const PatchGeometry& g = *m_patchGeometry[i];
        auto record = std::make_unique<GeometryRecord>();
        record->patchIndex = static_cast<int>(i);
        record->material = &patches[i].material;
        record->evaluator = settings.evaluator;
        if (settings.method == Method::Direct) {
            record->kind = GeometryRecord::Kind::PatchPieces;
            record->surface = &g.surface;
            record->pieces = &g.pieces;
            record->region = g.region.get();
            record->onTrimBoundary = &g.onTrimBoundary;
            record->newton = &m_newton;
            record->boxPadding = static_cast<float>(1e-6 * m_sceneSize);
            RTCGeometry geom = rtcNewGeometry(m_embree->device, RTC_GEOMETRY_TYPE_USER);
            rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(g.pieces.size()));
            rtcSetGeometryBoundsFunction(geom, pieceBounds, record.get());
            rtcSetGeometryIntersectFunction(geom, pieceIntersect);
            rtcSetGeometryOccludedFunction(geom, pieceOccluded);
            m_embree->attach(geom, std::move(record));
        } else {
            record->kind = GeometryRecord::Kind::PatchTriangles;
            record->normals = &g.triangles.normals;
            record->uvs = &g.triangles.uvs;
            m_embree->addTriangles(g.triangles.positions, g.triangles.indices, std::move(record));
        }
    }
    for (size_t i = 0; i < m_scene->meshes.size(); ++i) {
        const core::Mesh& mesh = m_scene->meshes[i].mesh;
        if (mesh.kind == core::Mesh::Kind::Polyline)
            continue; // drawn in the viewport, not ray-traced
        std::vector<uint32_t> triangles = mesh.triangleIndices();
        auto record = std::make_unique<GeometryRecord>();
        record->kind = GeometryRecord::Kind::MeshTriangles;
        record->meshIndex = static_cast<int>(i);
        record->material = &m_scene->meshes[i].material;
        record->normals = mesh.normals.empty() ? nullptr : &mesh.normals;
        m_embree->addTriangles(mesh.positions, std::move(triangles), std::move(record));
    }
    rtcCommitScene(m_embree->scene);
    if (rtcGetDeviceError(m_embree->device) == RTC_ERROR_CANCELLED) {
        m_cancelled = true;
        return;
    }
    m_buildSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

RenderScene::~RenderScene() = default;

size_t RenderScene::boxCount() const {
    size_t n = 0;
    for (const auto& g : m_patchGeometry)
        n += g ? g->pieces.size() : 0;
    return n;
}

size_t RenderScene::triangleCount() const {
    size_t n = 0;
    for (const auto& r : m_embree->records)
        n += r ? r->indices.size() / 3 : 0;
    return n;
}

std::optional<Hit> RenderScene::intersect(const core::Ray& ray, double tMin, double tMax,
                                          RayStats& stats) const {
    if (m_reference)
        return referenceHit(ray, tMin, tMax, stats);
    const PlaneRay planes(ray);
    double bestT = tMax;
    NewtonResult best;
    TraceContext ctx(&planes, stats, &bestT, &best, 1);
    ++stats.rays;
    RTCRayHit rh;
    fillRay(rh.ray, ray, tMin, tMax);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(m_embree->scene, &ctx.embree, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
        return std::nullopt;
    return hitFrom(ray, rh.hit.geomID, rh.hit.primID, rh.ray.tfar, rh.hit.u, rh.hit.v, best);
}

namespace {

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

} // namespace

void RenderScene::intersectPacket(const core::Ray* rays, int count, double tMin, double tMax,
                                  std::optional<Hit>* hits, RayStats& stats) const {
    assert(count >= 0 && count <= kPacketSize);
    if (m_reference || count == 1) {
        for (int k = 0; k < count; ++k)
            hits[k] = intersect(rays[k], tMin, tMax, stats);
        return;
    }
    static_assert(kPacketSize == 8, "the packet is Embree's RTCRayHit8");
    alignas(32) int valid[8];
    alignas(32) RTCRayHit8 rh;
    PacketPlanes lanes(rays, count);
    double bestT[8];
    detail::LaneResults bests; // a lane's is written with its hit, read only then
    NewtonResult* best = bests.lane;
    for (int k = 0; k < 8; ++k) {
        const core::Ray& ray = lanes.rays[k];
        bestT[k] = tMax;
        valid[k] = k < count ? -1 : 0;
        fillLane(rh.ray, k, ray, tMin, tMax);
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    stats.rays += uint64_t(count);
    TraceContext ctx(lanes.planes, stats, bestT, best, 8);
    ctx.soa = &lanes.soa;
    ctx.unmade = &lanes;
    rtcIntersect8(valid, m_embree->scene, &ctx.embree, &rh);
    for (int k = 0; k < count; ++k)
        hits[k] = rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID
                      ? std::nullopt
                      : hitFrom(rays[k], rh.hit.geomID[k], rh.hit.primID[k], rh.ray.tfar[k],
                                rh.hit.u[k], rh.hit.v[k], best[k]);
}

void RenderScene::occludedPacket(const core::Ray* rays, const double* tMin, const double* tMax,
                                 int count, bool* occluded, RayStats& stats,
                                 const SurfaceExit* exits) const {
    assert(count >= 0 && count <= kPacketSize);
    if (m_reference || count == 1) {
        for (int k = 0; k < count; ++k)
            occluded[k] =
                this->occluded(rays[k], tMin[k], tMax[k], stats, exits ? exits + k : nullptr);
        return;
    }
    SurfaceExit laneExits[8];
    alignas(32) int valid[8];
    alignas(32) RTCRay8 packet;
    PacketPlanes lanes(rays, count);
    double bestT[8];
    detail::LaneResults best; // unused by shadow rays
    for (int k = 0; k < 8; ++k) {
        const int from = k < count ? k : 0;
        bestT[k] = tMax[from];
        valid[k] = k < count ? -1 : 0;
        fillLane(packet, k, rays[from], tMin[from], tMax[from]);
        if (exits)
            laneExits[k] = exits[from];
    }
    stats.rays += uint64_t(count);
    TraceContext ctx(lanes.planes, stats, bestT, best.lane, 8);
    ctx.soa = &lanes.soa;
    ctx.unmade = &lanes;
    ctx.exits = exits ? laneExits : nullptr;
    rtcOccluded8(valid, m_embree->scene, &ctx.embree, &packet);
    for (int k = 0; k < count; ++k)
        occluded[k] = packet.tfar[k] < 0;
}

std::optional<Hit> RenderScene::hitFrom(const core::Ray& ray, unsigned geomID, unsigned primID,
                                        float tfar, float bu, float bv,
                                        const NewtonResult& best) const {
    const GeometryRecord& g = *m_embree->records[geomID];
    Hit hit{};
    hit.patchIndex = g.patchIndex;
    hit.meshIndex = g.meshIndex;
    hit.material = g.material;
    if (g.kind == GeometryRecord::Kind::PatchPieces) {
        const NewtonResult& r = best;
        hit.t = r.t;
        hit.u = r.u;
        hit.v = r.v;
        hit.position = r.point.position;
        hit.pieceIndex = int(primID);
        hit.normal = core::unitNormal(g.evaluator, *g.surface, r.u, r.v, r.point);
        hit.geometricNormal = hit.normal;
        return hit;
    }
    // Triangles: Embree's (u, v) are the barycentric weights of the second and third vertex.
    const uint32_t* tri = &g.indices[3 * primID];
    const glm::dvec3& p0 = g.positions[tri[0]];
    const glm::dvec3& p1 = g.positions[tri[1]];
    const glm::dvec3& p2 = g.positions[tri[2]];
    // Embree works in float: its t is off by about 6e-8 t, which from a far camera exceeds
    // any offset for secondary rays (acne). The hit again in double, on the triangle found.
    double b1 = bu, b2 = bv;
    hit.t = tfar;
    {
        const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
        const glm::dvec3 p = glm::cross(ray.direction, e2);
        const double det = glm::dot(e1, p);
        if (det != 0) {
            const glm::dvec3 s = ray.origin - p0, q = glm::cross(s, e1);
            b1 = glm::dot(s, p) / det;
            b2 = glm::dot(ray.direction, q) / det;
            hit.t = glm::dot(e2, q) / det;
        }
    }
    const double b0 = 1.0 - b1 - b2;
    hit.b1 = b1;
    hit.b2 = b2;
    hit.position = b0 * p0 + b1 * p1 + b2 * p2;
    glm::dvec3 ng = glm::cross(p1 - p0, p2 - p0);
    const double lng = glm::length(ng);
    hit.geometricNormal = lng > 0 ? ng / lng : -ray.direction;
    hit.normal = hit.geometricNormal;
    if (g.normals) {
        const glm::dvec3 n =
            b0 * (*g.normals)[tri[0]] + b1 * (*g.normals)[tri[1]] + b2 * (*g.normals)[tri[2]];
        if (glm::length(n) > 0)
            hit.normal = glm::normalize(n);
    }
    if (g.uvs) {
        const glm::dvec2 uv = b0 * (*g.uvs)[tri[0]] + b1 * (*g.uvs)[tri[1]] + b2 * (*g.uvs)[tri[2]];
        hit.u = uv.x;
        hit.v = uv.y;
        hit.onTriangle = true;
        for (int k = 0; k < 3; ++k)
            hit.triangleUv[k] = (*g.uvs)[tri[k]];
    }
    return hit;
}

std::optional<Hit> RenderScene::referenceHit(const core::Ray& ray, double tMin, double tMax,
                                             RayStats& stats) const {
    ++stats.rays;
    const auto r = m_reference->nearest(ray, tMin, tMax);
    if (!r)
        return std::nullopt;
    Hit hit{};
    hit.t = r->t;
    hit.patchIndex = r->patchIndex;
    hit.meshIndex = r->meshIndex;
    hit.u = r->u;
    hit.v = r->v;
    if (r->patchIndex >= 0) {
        const core::PatchObject& patch = m_scene->patches[r->patchIndex];
        const core::SurfacePoint p = core::evaluate(m_settings.evaluator, patch.surface, r->u, r->v);
        hit.position = p.position;
        hit.normal = core::unitNormal(m_settings.evaluator, patch.surface, r->u, r->v, p);
        hit.material = &patch.material;
    } else {
        hit.position = ray.origin + r->t * ray.direction;
        hit.normal = r->normal;
        hit.material = &m_scene->meshes[r->meshIndex].material;
    }
    hit.geometricNormal = hit.normal;
    return hit;
}

bool RenderScene::occluded(const core::Ray& ray, double tMin, double tMax, RayStats& stats,
                           const SurfaceExit* exit) const {
    if (m_reference) {
        ++stats.rays;
        return m_reference->nearest(ray, tMin, tMax).has_value();
    }
    const PlaneRay planes(ray);
    double bestT = tMax;
    NewtonResult best;
    TraceContext ctx(&planes, stats, &bestT, &best, 1);
    ctx.exits = exit;
    ++stats.rays;
    RTCRay r;
    fillRay(r, ray, tMin, tMax);
    rtcOccluded1(m_embree->scene, &ctx.embree, &r);
    return r.tfar < 0;
}

} // namespace render
