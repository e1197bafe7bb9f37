#pragma once
// A view's analysis shading (View > Analysis), the ray tracer's colour maps: curvature per
// vertex of the display tessellation from the exact surface at the vertex (kept per patch until
// its mesh changes), zebra and isophotes per fragment from the interpolated normal; and the
// colour map's legend in real units.
#include "patchwork/render/Analysis.h"

#include "patchwork/core/Scene.h"
#include "patchwork/core/Tessellator.h"

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

class QPainter;

namespace editor {
class Document;
}

namespace ui {

class DisplayMeshCache;

class AnalysisShading {
public:
    void set(std::optional<render::AnalysisMode> mode, int stripes);
    const std::optional<render::AnalysisMode>& mode() const { return m_mode; }
    bool curvature() const { return m_mode && render::isCurvature(*m_mode); }
    int stripes() const { return m_stripes; }
    double range() const { return m_range; } // the 98th percentile of |value|, as the ray tracer's
    // The shader's mode: 1 curvature, 2 zebra, 3 isophotes, 4 normals.
    int shaderMode() const;

    // Curvature at the vertices of meshes whose version changed, and the range anew.
    void update(const editor::Document& document, const DisplayMeshCache& cache,
                const std::map<core::ObjectId, core::TriangleMesh>& meshes);
    // The values of a patch's vertices (empty without curvature), and the version to upload
    // them under (the mesh's, with the mode's epoch when there are values).
    const std::vector<float>& values(core::ObjectId id) const;
    uint64_t uploadVersion(uint64_t meshVersion) const;

    // The colour map in real units at the bottom left of a view of this height.
    void paintLegend(QPainter& painter, int width, int height) const;

private:
    std::optional<render::AnalysisMode> m_mode;
    int m_stripes = 12;
    double m_range = 1.0;
    // Per patch: the mesh version the values were computed for, and the values.
    std::map<core::ObjectId, std::pair<uint64_t, std::vector<float>>> m_values;
    uint64_t m_epoch = 1; // bumped when the mode changes: every value list goes stale
};

} // namespace ui
