#include "patchwork/render/AnalysisComparison.h"

#include "patchwork/render/Comparison.h"
#include "patchwork/io/ImageFile.h"

#include "patchwork/core/Text.h"

#include <cmath>

namespace render {

CurvatureDifference compareCurvature(const AnalysisImage& exact, const AnalysisImage& other,
                                     double range) {
    CurvatureDifference d;
    const size_t n = exact.values.size();
    d.error.assign(n, 0.0f);
    double sum = 0;
    for (size_t i = 0; i < n && i < other.values.size(); ++i) {
        const float a = exact.values[i], b = other.values[i];
        if (std::isfinite(a) != std::isfinite(b)) {
            ++d.coverageMismatch;
            continue;
        }
        if (!std::isfinite(a))
            continue;
        const double e = std::abs(double(a) - double(b));
        sum += e * e;
        d.largest = std::max(d.largest, e);
        d.error[i] = float(range > 0 ? e / range : e);
        ++d.pixels;
    }
    d.rmse = d.pixels ? std::sqrt(sum / double(d.pixels)) : 0;
    return d;
}

std::vector<AnalysisRow> compareAnalysis(std::shared_ptr<const core::Scene> scene,
                                         const core::Camera& camera, int width, int height,
                                         const std::string& folder,
                                         const std::function<void(const std::string&)>& step,
                                         const std::atomic<bool>& cancel) {
    auto path = [&](const std::string& name) { return pathInFolder(folder, name); };
    auto build = [&](Method method, int level) {
        GeometrySettings g;
        g.method = method;
        g.tessellationLevel = level;
        auto built = RenderScene::build(scene, g, nullptr, cancel);
        if (!built)
            throw built.error();
        return std::move(*built);
    };
    auto checkCancel = [&] {
        if (cancel.load())
            throw core::Error::cancelled();
    };
    const RenderJob job{camera, width, height, {}};
    const auto exactScene = build(Method::Direct, 0);
    std::vector<AnalysisRow> rows;
    for (AnalysisMode mode : kAnalysisModes) {
        const std::string name(toString(mode));
        if (step)
            step("exact " + name + " curvature");
        checkCancel();
        AnalysisSettings settings;
        settings.mode = mode;
        const AnalysisImage exact = renderAnalysis(*exactScene, job, settings);
        const std::string exactImage = "curvature-" + name + "-exact.png";
        io::writeImage(path(exactImage), exact.image);
        settings.range = exact.range; // the same colours for the same values in both maps
        for (int level : kAnalysisLevels) {
            if (step)
                step(core::cat("tessellated ", level, "/span ", name, " curvature"));
            checkCancel();
            const auto tessellated = build(Method::Tessellated, level);
            const AnalysisImage mesh = renderAnalysis(*tessellated, job, settings);
            AnalysisRow row;
            row.mode = mode;
            row.tessellationLevel = level;
            row.range = exact.range;
            row.difference = compareCurvature(exact, mesh, exact.range);
            row.exactImage = exactImage;
            row.image = core::cat("curvature-", name, "-tessellated-", level, ".png");
            row.heatMap = core::cat("curvature-", name, "-tessellated-", level, "-difference.png");
            io::writeImage(path(row.image), mesh.image);
            io::writeRgb8(path(row.heatMap), width, height, differenceHeatMap(row.difference.error, 0.1));
            row.difference.error.clear();
            rows.push_back(std::move(row));
        }
    }
    return rows;
}

} // namespace render
