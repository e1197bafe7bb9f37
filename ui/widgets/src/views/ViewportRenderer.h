#pragma once
// The viewport's GL side: shaders (from the resources), per-patch and per-mesh GPU buffers,
// the scene's lights in a texture buffer (as many as it has), and line/point drawing. Every
// call needs the viewport's context current.
#include "patchwork/ui/views/DisplayMeshCache.h"
#include "patchwork/ui/views/Overlays.h"

#include "patchwork/core/Lighting.h"

#include <QOpenGLFunctions_3_3_Core>

#include <glm/mat4x4.hpp>

#include <functional>
#include <map>
#include <set>
#include <memory>

namespace ui {

struct GpuMesh;

class ViewportRenderer {
public:
    explicit ViewportRenderer(QOpenGLFunctions_3_3_Core& gl);
    ~ViewportRenderer();
    ViewportRenderer(const ViewportRenderer&) = delete;
    ViewportRenderer& operator=(const ViewportRenderer&) = delete;

    // Compiles the shaders; false (with the log in `problem`) when that fails.
    bool initialize(QString& problem);

    // The camera gives the view direction of the highlights: from the eye, or along forward
    // everywhere in an orthographic view (as the ray tracer's parallel rays see them).
    void beginSurfaces(const glm::mat4& viewProjection, const core::Camera& camera,
                       const core::Lighting& lighting);
    // `version` tells whether the mesh (or its per-vertex analysis values) changed since it
    // was uploaded; `values` (one per vertex, or empty) feed the curvature maps.
    void drawPatch(core::ObjectId id, const core::TriangleMesh& mesh, uint64_t version,
                   const core::Material& material, bool current,
                   const std::vector<float>& values = {});
    // 0 lighting, 1 curvature over +-range, 2 zebra, 3 isophotes, 4 normals (between
    // beginSurfaces and endSurfaces).
    void setAnalysis(int mode, double range, int stripes);
    // s3d P/M geometry, uploaded once per scene (after forgetMeshes()).
    void drawMeshes(const core::Scene& scene, const std::function<bool(core::ObjectId)>& visible);
    void forgetMeshes();
    void endSurfaces();

    void drawLines(const glm::mat4& viewProjection, const LineList& lines,
                   const std::vector<ColoredVertex>& points,
                   const std::vector<ColoredVertex>& selected);

private:
    struct Programs;
    void setMaterial(const core::Material& m, bool current);
    void upload(GpuMesh& gpu, const std::vector<glm::dvec3>& positions,
                const std::vector<glm::dvec3>& normals, const std::vector<uint32_t>& indices,
                const std::vector<float>& values = {});

    QOpenGLFunctions_3_3_Core& m_gl;
    std::unique_ptr<Programs> m_programs;
    std::map<core::ObjectId, std::unique_ptr<GpuMesh>> m_patches;
    std::map<core::ObjectId, uint64_t> m_patchVersions;
    std::set<core::ObjectId> m_drawn; // this frame's patches
    std::map<core::ObjectId, std::unique_ptr<GpuMesh>> m_meshes;
    bool m_meshesUploaded = false;
    GLuint m_lightBuffer = 0, m_lightTexture = 0;
};

} // namespace ui
