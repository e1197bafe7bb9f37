#include "patchwork/ui/views/DisplayMeshCache.h"

#include "patchwork/editor/Document.h"
#include "patchwork/ui/views/Overlays.h"
#include "patchwork/tessellation/PatchTessellation.h"

#include <algorithm>

namespace ui {

void DisplayMeshCache::invalidate(core::ObjectId id) {
    m_dirty.insert(id);
    m_boxes.erase(id);
    m_edges.erase(id);
}

void DisplayMeshCache::invalidateAll() {
    m_allDirty = true;
    m_boxes.clear();
    m_edges.clear();
}

void DisplayMeshCache::setSteps(int stepsPerSpan) {
    stepsPerSpan = std::clamp(stepsPerSpan, 1, kMaxDisplaySteps);
    if (stepsPerSpan == m_steps)
        return;
    m_steps = stepsPerSpan;
    m_allDirty = true;
}

void DisplayMeshCache::setSubdivision(const render::SubdivisionSettings& settings) {
    if (settings == m_subdivision)
        return;
    m_subdivision = settings;
    m_boxes.clear();
}

uint64_t DisplayMeshCache::version(core::ObjectId id) const {
    const auto it = m_versions.find(id);
    return it == m_versions.end() ? 0 : it->second;
}

const std::map<core::ObjectId, core::TriangleMesh>&
DisplayMeshCache::meshes(const editor::Document& document) {
    if (m_allDirty) {
        m_meshes.clear();
        for (const auto& p : document.scene().patches)
            m_dirty.insert(p.id);
        m_allDirty = false;
    }
    for (core::ObjectId id : m_dirty) {
        const core::PatchObject* p = document.patch(id);
        if (p && document.isVisible(id)) {
            m_meshes[id] = tessellation::tessellatePatch(*p, m_steps);
            m_versions[id] = m_nextVersion++;
        } else {
            m_meshes.erase(id);
            m_versions.erase(id);
        }
    }
    m_dirty.clear();
    // Drop tessellations of patches that are gone or hidden.
    auto gone = [&](const auto& entry) {
        return !document.patch(entry.first) || !document.isVisible(entry.first);
    };
    std::erase_if(m_meshes, gone);
    std::erase_if(m_versions, gone);
    return m_meshes;
}

const render::PatchPieces& DisplayMeshCache::boxes(const core::PatchObject& patch) {
    auto it = m_boxes.find(patch.id);
    if (it == m_boxes.end()) {
        // The boxes are the same whatever the refinement below them: do not build it here.
        render::SubdivisionSettings boxesOnly = m_subdivision;
        boxesOnly.refinementLevels = 0;
        it = m_boxes
                 .emplace(patch.id, render::subdividePatch(patch.surface, boxesOnly))
                 .first;
    }
    return it->second;
}

const std::vector<glm::vec3>& DisplayMeshCache::edge(const core::PatchObject& patch, int edge) {
    edge = std::clamp(edge, 0, 3); // the slot and the polyline are the same edge
    std::vector<glm::vec3>& points = m_edges[patch.id][size_t(edge)];
    if (points.empty())
        points = patchEdgePolyline(patch.surface, edge);
    return points;
}

} // namespace ui
