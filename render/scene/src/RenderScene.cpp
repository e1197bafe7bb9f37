#include "patchwork/render/TrimTolerance.h"
#include "patchwork/render/RenderScene.h"

#include "EmbreeCallbacks.h"
#include "SceneEmbree.h"

#include "patchwork/tessellation/PatchTessellation.h"

#include <cstdlib>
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
            record->trimTolerance = trimTolerance(patches[i], m_newton.tolerance);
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

} // namespace render
