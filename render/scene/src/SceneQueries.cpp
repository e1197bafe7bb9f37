// A RenderScene's queries: nearest hits and occlusion for single rays and packets through
// Embree (the direct method's pieces answer in EmbreeCallbacks.cpp), the reference method's
// search, and the hit record a shader reads.
#include "patchwork/render/RenderScene.h"

#include "EmbreeCallbacks.h"
#include "SceneEmbree.h"

#include <embree3/rtcore.h>

#include <glm/geometric.hpp>

#include <cassert>
#include <cmath>
#include <limits>

namespace render {

using detail::fillLane;
using detail::fillRay;
using detail::PacketPlanes;
using detail::TraceContext;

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
