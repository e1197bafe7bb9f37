#pragma once
// Analysis shading from the exact surface: at each primary hit the patch's own second
// derivatives (core/Curvature.h) give Gaussian, mean and principal curvature; zebra stripes
// map the reflected view direction through a stripe environment; isophotes band n . l; the
// normal shows as colour. The same colour maps as the viewport's analysis modes.
#include "patchwork/render/RenderScene.h"
#include "patchwork/render/TileRenderer.h"

#include "patchwork/core/Curvature.h"

#include "patchwork/io/ImageFile.h"

#include <atomic>
#include <optional>
#include <vector>
#include <string_view>

namespace render {

enum class AnalysisMode { Gaussian, Mean, MaxPrincipal, MinPrincipal, Zebra, Isophote, Normal };
std::string_view toString(AnalysisMode mode);
std::optional<AnalysisMode> analysisFromString(std::string_view text); // gaussian, mean, k1, k2, zebra, isophote, normal
bool isCurvature(AnalysisMode mode);

struct AnalysisSettings {
    AnalysisMode mode = AnalysisMode::Gaussian;
    // Curvature maps: the value shown at full colour on either side of 0; 0 means the 98th
    // percentile of |value| over the image (so a few extreme pixels do not wash it out).
    double range = 0;
    int stripes = 12;             // zebra and isophote bands across the sphere of directions
    glm::dvec3 stripeAxis{0, 0, 1}; // zebra: stripes run around this axis
};

// The value a curvature mode shows (Gaussian, mean, k1 or k2 of `c`).
double curvatureValue(AnalysisMode mode, const core::Curvature& c);
// The colour range of a curvature map: the 98th percentile of |value| over the finite values
// (so a few extreme pixels or vertices do not wash it out); 1 when all are 0 or none is finite.
double percentileRange(const std::vector<float>& values);

// The diverging map of curvature maps: blue (-1) through white (0) to red (+1), as linear RGB.
glm::dvec3 divergingColour(double t);

struct AnalysisImage {
    io::RgbImage image;        // linear RGB (background where no patch is hit)
    std::vector<float> values; // per pixel: the analysed value (curvature, n . l, ...), NaN off patches
    double range = 0;          // the range the colours span (curvature maps), in 1 / length units
    size_t hits = 0;
    bool cancelled = false;
};

// For long renders: set *cancel to stop (the image is then incomplete and says so by
// `cancelled`); *rowsDone counts finished rows, for progress. Either may be null.
struct AnalysisControl {
    const std::atomic<bool>* cancel = nullptr;
    std::atomic<int>* rowsDone = nullptr;
};

// One primary ray per pixel centre through the job's camera, rows shared among
// job.settings.threads threads (each pixel on its own, so any thread count gives the same image).
AnalysisImage renderAnalysis(const RenderScene& scene, const RenderJob& job,
                             const AnalysisSettings& settings, const AnalysisControl& control = {});

// The curvature at a hit: exact (the patch's second derivatives at the hit's (u, v)) for the
// direct and reference methods; on triangles, the exact values at the three vertices blended
// by the barycentric weights, as a mesh has it.
core::Curvature curvatureAt(const RenderScene& scene, const Hit& hit, core::EvaluatorKind kind);

} // namespace render
