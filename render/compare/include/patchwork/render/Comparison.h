#pragma once
// The comparison the project exists for: tessellation (coarse, fine) and direct intersection,
// with either evaluator, against a converged reference, in quality and time.
#include "patchwork/render/AnalysisComparison.h"
#include "patchwork/render/TileRenderer.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Scene.h"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace render {

struct ComparisonVariant {
    std::string name; // file-name friendly, e.g. "tessellated-4-basis"
    std::string label;
    RenderSettings settings;
};

// {tessellated 4, tessellated 16, direct} x {basis, de Boor}, direct 4 spp x both evaluators.
std::vector<ComparisonVariant> standardVariants(int threads);
// Direct, tight Newton tolerance, deeper and stricter subdivision, 16 spp.
ComparisonVariant referenceVariant(int threads);

struct ImageDifference {
    double rmse = 0;           // sRGB 0..1, over all pixels and channels
    double psnr = 0;           // dB; infinite for identical images
    double visiblePercent = 0; // pixels whose largest channel difference exceeds kVisible
    std::vector<float> error;  // per pixel: largest channel difference (for the heat map)
};
inline constexpr double kVisibleDifference = 0.02; // about 5 of 255 levels

// `name` inside `folder` (the report's files).
std::string pathInFolder(const std::string& folder, const std::string& name);

// Black (0) through red and yellow to white (`full` or more), three bytes per pixel.
std::vector<uint8_t> differenceHeatMap(const std::vector<float>& error, double full);

ImageDifference compareImages(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b);

struct ComparisonRow {
    ComparisonVariant variant;
    RenderStats stats;
    ImageDifference difference; // against the reference (left empty in the reference's row)
    size_t silhouetteMismatch = 0; // pixels whose coverage differs from the reference
    std::string image, heatMap;    // file names inside the output folder
};

struct ComparisonResult {
    int width = 0, height = 0;
    ComparisonRow reference;
    std::vector<ComparisonRow> rows;
    std::vector<AnalysisRow> analysis; // tessellated curvature maps against the exact ones
    std::string csv, analysisCsv, html; // file names inside the output folder
};

using ComparisonProgress = std::function<void(double fraction, const std::string& step)>;

// Renders every variant and the reference, and the curvature maps (AnalysisComparison.h);
// writes images, heat maps, report.csv, analysis.csv and a
// self-contained report.html into `folder` (which must exist). Throws core::Error on a write
// failure; Error::cancelled() when `cancel` is set before the end.
core::Result<ComparisonResult> runComparison(std::shared_ptr<const core::Scene> scene,
                                             const core::Camera& camera, int width, int height,
                                             int threads, const std::string& folder,
                                             const ComparisonProgress& progress = {},
                                             const std::atomic<bool>* cancel = nullptr);

} // namespace render
