#include "patchwork/render/RenderScene.h"

#include "EmbreeCallbacks.h"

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

using detail::fillLane;
using detail::fillRay;
using detail::GeometryRecord;
using detail::PacketPlanes;
using detail::pieceBounds;
using detail::pieceIntersect;
using detail::pieceOccluded;
using detail::TraceContext;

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
