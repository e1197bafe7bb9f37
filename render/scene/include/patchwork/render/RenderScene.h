#pragma once
// An immutable snapshot of a scene, ready to trace: Embree holds triangles (s3d polygons and
// meshes, tessellated patches) and, for the direct method, a user geometry whose primitives are
// patch pieces intersected by Newton iteration. Safe to trace from many threads at once.
#include "patchwork/render/NewtonIntersector.h"
#include "patchwork/render/ReferenceIntersector.h"
#include "patchwork/render/RenderSettings.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Scene.h"
#include "patchwork/core/Tessellator.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace render {

// Counters one thread fills; summed when its work is done.
struct RayStats {
    uint64_t rays = 0;
    uint64_t primaryRays = 0;
    uint64_t primaryHits = 0;
    uint64_t newtonCalls = 0;
    uint64_t newtonIterations = 0;
    uint64_t newtonFailures = 0;
    RayStats& operator+=(const RayStats& o);
};

struct Hit {
    double t;
    int patchIndex; // index of the T block, -1 for plain meshes
    int meshIndex;  // -1 for patches
    double u, v;    // patch parameters (patches only)
    int pieceIndex = -1; // direct method: the box (patch piece) whose search found the hit
    glm::dvec3 position;
    glm::dvec3 normal;          // unit shading normal (not yet turned towards the ray)
    glm::dvec3 geometricNormal; // unit, for offsetting secondary rays
    const core::Material* material;
    // Hits on a patch's triangles: its vertices' parameters and the barycentric weights of the
    // second and third, for analysis per vertex as a mesh shows it (onTriangle false otherwise).
    bool onTriangle = false;
    glm::dvec2 triangleUv[3]{};
    double b1 = 0, b2 = 0;
};

// Derived geometry of one patch, reusable across snapshots while the patch is unchanged.
struct PatchGeometry {
    core::BSplineSurface surface; // the copies it was built from, to detect changes
    std::vector<core::TrimLoop> trims;
    GeometrySettings settings;
    PatchPieces pieces;             // direct method
    core::TriangleMesh triangles;   // tessellated method
    // Trimmed patches, direct method: the region, and per piece whether a trim curve may cross
    // it (hits there are tested; pieces wholly outside the region were dropped).
    std::unique_ptr<const core::TrimRegion> region;
    std::vector<uint8_t> onTrimBoundary;
};

class RenderScene {
public:
    // `previous` (may be null) donates patch geometry whose surface and settings are unchanged.
    RenderScene(std::shared_ptr<const core::Scene> scene, const GeometrySettings& settings,
                const RenderScene* previous = nullptr);
    // The same, stopping early when `cancel` is set: then the result is Error::cancelled(),
    // never a half-built scene.
    static core::Result<std::shared_ptr<const RenderScene>>
    build(std::shared_ptr<const core::Scene> scene, const GeometrySettings& settings,
          const RenderScene* previous, const std::atomic<bool>& cancel);
    ~RenderScene();
    RenderScene(const RenderScene&) = delete;
    RenderScene& operator=(const RenderScene&) = delete;

    std::optional<Hit> intersect(const core::Ray& ray, double tMin, double tMax,
                                 RayStats& stats) const;
    // `exit` (may be null): where the ray leaves a patch, so the search can pass over its piece.
    bool occluded(const core::Ray& ray, double tMin, double tMax, RayStats& stats,
                  const SurfaceExit* exit = nullptr) const;
    // Up to kPacketSize coherent rays (a block of primary rays) at once: Embree traverses them
    // as a packet. The same hits as intersect() per ray.
    static constexpr int kPacketSize = 8;
    void intersectPacket(const core::Ray* rays, int count, double tMin, double tMax,
                         std::optional<Hit>* hits, RayStats& stats) const;
    // The same for shadow rays, each over its own (tMin[k], tMax[k]); exits (may be null) as
    // for occluded().
    void occludedPacket(const core::Ray* rays, const double* tMin, const double* tMax, int count,
                        bool* occluded, RayStats& stats,
                        const SurfaceExit* exits = nullptr) const;

    const core::Scene& scene() const { return *m_scene; }
    const GeometrySettings& settings() const { return m_settings; }
    double sceneSize() const { return m_sceneSize; } // bounding-box diagonal (>= tiny)
    double buildSeconds() const { return m_buildSeconds; }
    size_t boxCount() const;      // patch pieces (direct method)
    size_t triangleCount() const; // all triangles given to Embree
    const std::vector<std::shared_ptr<const PatchGeometry>>& patchGeometry() const {
        return m_patchGeometry;
    }
private:
    RenderScene(std::shared_ptr<const core::Scene> scene, const GeometrySettings& settings,
                const RenderScene* previous, const std::atomic<bool>* cancel);
    std::optional<Hit> hitFrom(const core::Ray& ray, unsigned geomID, unsigned primID, float tfar,
                               float bu, float bv, const NewtonResult& best) const;
    std::optional<Hit> referenceHit(const core::Ray& ray, double tMin, double tMax,
                                    RayStats& stats) const;
    struct Embree;
    std::shared_ptr<const core::Scene> m_scene;
    std::unique_ptr<const ReferenceIntersector> m_reference; // Method::Reference only
    GeometrySettings m_settings;
    NewtonSettings m_newton;
    double m_sceneSize = 1;
    double m_buildSeconds = 0;
    bool m_cancelled = false;
    std::vector<std::shared_ptr<const PatchGeometry>> m_patchGeometry; // per patch
    std::unique_ptr<Embree> m_embree;
};

} // namespace render
