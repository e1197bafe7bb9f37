#pragma once
// How wrong mesh-based analysis is: the curvature map of the tessellated method (exact at the
// vertices, blended across each triangle, as every mesh viewer has it) against the direct
// method's exact map, pixel by pixel, in curvature units.
#include "patchwork/render/Analysis.h"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace render {

struct CurvatureDifference {
    double rmse = 0;             // 1 / length units, over the pixels both maps cover
    double largest = 0;          // the largest |difference| there
    size_t pixels = 0;           // pixels compared
    size_t coverageMismatch = 0; // pixels only one of the maps covers (not compared)
    std::vector<float> error;    // per pixel |difference| / range (0 where not compared)
};

// `range` scales the per-pixel error (the exact map's colour range, so 1 = a full colour step).
CurvatureDifference compareCurvature(const AnalysisImage& exact, const AnalysisImage& other,
                                     double range);

struct AnalysisRow {
    AnalysisMode mode = AnalysisMode::Mean;
    int tessellationLevel = 0; // steps per knot span of the tessellated map
    double range = 0;          // the exact map's colour range, shared by both maps' images
    CurvatureDifference difference;
    std::string exactImage, image, heatMap; // file names inside the output folder
};

inline constexpr int kAnalysisLevels[] = {4, 16};
inline constexpr AnalysisMode kAnalysisModes[] = {AnalysisMode::Gaussian, AnalysisMode::Mean};

// For each of kAnalysisModes and kAnalysisLevels: the exact map (direct method, de Boor), the
// tessellated map at the same range, a heat map of the difference (black = equal, white >= 10%
// of the range), all written into `folder`. `step` is called before each map; Error::cancelled()
// when `cancel` is set.
std::vector<AnalysisRow> compareAnalysis(std::shared_ptr<const core::Scene> scene,
                                         const core::Camera& camera, int width, int height,
                                         const std::string& folder,
                                         const std::function<void(const std::string&)>& step,
                                         const std::atomic<bool>& cancel);

} // namespace render
