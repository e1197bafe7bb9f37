#include "patchwork/ui/views/AnalysisShading.h"

#include "patchwork/ui/views/DisplayMeshCache.h"

#include "patchwork/editor/Document.h"

#include "patchwork/core/Curvature.h"
#include "patchwork/core/Lighting.h"

#include <QCoreApplication>
#include <QLinearGradient>
#include <QPainter>

#include <algorithm>

namespace ui {

void AnalysisShading::set(std::optional<render::AnalysisMode> mode, int stripes) {
    m_mode = mode;
    m_stripes = std::max(1, stripes);
    ++m_epoch;
    m_values.clear();
}

int AnalysisShading::shaderMode() const {
    return curvature()                                  ? 1
           : *m_mode == render::AnalysisMode::Zebra    ? 2
           : *m_mode == render::AnalysisMode::Isophote ? 3
                                                       : 4;
}

void AnalysisShading::update(const editor::Document& document, const DisplayMeshCache& cache,
                             const std::map<core::ObjectId, core::TriangleMesh>& meshes) {
    if (!curvature())
        return;
    bool changed = false;
    for (const auto& [id, mesh] : meshes) {
        auto& entry = m_values[id];
        if (entry.first == cache.version(id) && entry.second.size() == mesh.positions.size())
            continue;
        const auto* p = document.patch(id);
        entry.first = cache.version(id);
        entry.second.resize(mesh.positions.size());
        for (size_t k = 0; k < mesh.positions.size(); ++k) { // exact, at the vertex's (u, v)
            const core::Curvature c = core::curvature(
                core::evaluateDerivativesDeBoor(p->surface, mesh.uvs[k].x, mesh.uvs[k].y));
            entry.second[k] = float(render::curvatureValue(*m_mode, c));
        }
        changed = true;
    }
    if (!changed)
        return;
    // The 98th percentile of |value| over every visible vertex, as the ray tracer ranges them.
    std::vector<float> values;
    for (const auto& [id, entry] : m_values)
        if (meshes.count(id))
            values.insert(values.end(), entry.second.begin(), entry.second.end());
    m_range = render::percentileRange(values);
}

const std::vector<float>& AnalysisShading::values(core::ObjectId id) const {
    static const std::vector<float> kNone;
    const auto it = m_values.find(id);
    return curvature() && it != m_values.end() ? it->second.second : kNone;
}

uint64_t AnalysisShading::uploadVersion(uint64_t meshVersion) const {
    return curvature() ? (meshVersion << 16) ^ m_epoch : meshVersion;
}

void AnalysisShading::paintLegend(QPainter& painter, int width, int height) const {
    if (!curvature())
        return;
    const QRect bar(10, height - 28, 160, 10);
    QLinearGradient gradient(bar.topLeft(), bar.topRight());
    for (double t : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
        const glm::dvec3 c = render::divergingColour(t);
        gradient.setColorAt(0.5 * (t + 1), QColor::fromRgbF(core::linearToSrgb(c.x), core::linearToSrgb(c.y),
                                                            core::linearToSrgb(c.z)));
    }
    painter.fillRect(bar, gradient);
    painter.setPen(QColor(230, 230, 230));
    painter.drawText(QRect(10, height - 46, width - 20, 16), Qt::AlignLeft,
                     QCoreApplication::translate("ui::Viewport", "%1 curvature  -%2 · 0 · +%2 (1/length%3)")
                         .arg(QString::fromUtf8(render::toString(*m_mode)))
                         .arg(m_range, 0, 'g', 3)
                         .arg(*m_mode == render::AnalysisMode::Gaussian ? QStringLiteral("²") : QString()));
}

} // namespace ui
