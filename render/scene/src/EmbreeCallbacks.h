#pragma once
// What RenderScene.cpp gives Embree and what Embree hands back: the record behind each
// geometry id, the context of a query, and the user-geometry callbacks of the direct method's
// patch pieces (EmbreeCallbacks.cpp). Only those two files include it (Embree's header).
#include "patchwork/render/PacketNewton.h"

#include "patchwork/render/PatchPieces.h"
#include "patchwork/render/RenderScene.h"

#include "patchwork/core/Trim.h"

#include <embree3/rtcore.h>

#include <cassert>
#include <cstdint>
#include <vector>

namespace render::detail {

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
    const core::TrimRegion* region = nullptr;             // trimmed patches only
    const std::vector<uint8_t>* onTrimBoundary = nullptr; // per piece
    double trimTolerance = 0; // world units: a hit this near the region counts as in it
    core::EvaluatorKind evaluator = core::EvaluatorKind::DeBoor;
    const NewtonSettings* newton = nullptr;
    float boxPadding = 0;
};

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

// Embree hands our callbacks this context; the double-precision rays and the best patch hits
// live beside Embree's single-precision rays, one entry per lane (one for single rays).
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

// The patch pieces' callbacks: bounds, nearest hit and any hit (packets through the SIMD
// search where eight lanes come).
void pieceBounds(const RTCBoundsFunctionArguments* args);
void pieceIntersect(const RTCIntersectFunctionNArguments* args);
void pieceOccluded(const RTCOccludedFunctionNArguments* args);

// Embree's single-precision ray from a double one over (tMin, tMax); lane k of a packet the
// same way.
void fillRay(RTCRay& r, const core::Ray& ray, double tMin, double tMax);
void fillLane(RTCRay8& packet, int k, const core::Ray& ray, double tMin, double tMax);

} // namespace render::detail
