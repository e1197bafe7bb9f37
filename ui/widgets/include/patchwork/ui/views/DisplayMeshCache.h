#pragma once
// The viewport's display tessellations and box overlays, per patch, rebuilt only for patches
// that changed. No GL: a version number per mesh tells the GL side what to upload again.
#include "patchwork/core/Tessellator.h"
#include "patchwork/render/PatchPieces.h"
#include "patchwork/render/RenderSettings.h"

#include "patchwork/core/Scene.h"

#include <glm/vec3.hpp>

#include <array>
#include <map>
#include <set>

namespace editor {
class Document;
}

namespace ui {

inline constexpr int kDefaultDisplaySteps = 8; // display tessellation, steps per knot span
inline constexpr int kMaxDisplaySteps = 128;

class DisplayMeshCache {
public:
    void invalidate(core::ObjectId id);
    void invalidateAll();
    void setSteps(int stepsPerSpan); // clamped to 1..kMaxDisplaySteps
    int steps() const { return m_steps; }
    void setSubdivision(const render::SubdivisionSettings& settings);
    const render::SubdivisionSettings& subdivision() const { return m_subdivision; }

    // The tessellation of every visible patch of the document, brought up to date.
    const std::map<core::ObjectId, core::TriangleMesh>& meshes(const editor::Document& document);
    // Changes whenever the patch's mesh is rebuilt (0: none).
    uint64_t version(core::ObjectId id) const;
    // The direct method's boxes of one patch under the current subdivision (no refinement).
    const render::PatchPieces& boxes(const core::PatchObject& patch);
    // One edge of the patch as points on the exact surface (patchEdgePolyline): the Analysis
    // overlay draws thousands of them every frame.
    const std::vector<glm::vec3>& edge(const core::PatchObject& patch, int edge);

private:
    std::map<core::ObjectId, core::TriangleMesh> m_meshes;
    std::map<core::ObjectId, uint64_t> m_versions;
    std::set<core::ObjectId> m_dirty;
    bool m_allDirty = true;
    uint64_t m_nextVersion = 1;
    int m_steps = kDefaultDisplaySteps;
    render::SubdivisionSettings m_subdivision;
    std::map<core::ObjectId, render::PatchPieces> m_boxes;
    std::map<core::ObjectId, std::array<std::vector<glm::vec3>, 4>> m_edges; // empty: not made
};

} // namespace ui
