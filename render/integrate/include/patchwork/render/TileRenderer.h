#pragma once
// Rendering one tile of one pass: the unit of work of every renderer (blocking or progressive).
#include "patchwork/render/Film.h"
#include "patchwork/core/Lighting.h"
#include "patchwork/render/RenderScene.h"
#include "patchwork/render/TileSchedule.h"

#include "patchwork/core/Camera.h"

#include <atomic>
#include <optional>

namespace render {

// A window of the frame, in pixels from its top-left corner.
struct PixelWindow {
    int x = 0, y = 0, width = 0, height = 0;
    bool operator==(const PixelWindow&) const = default;
};

struct RenderJob {
    core::Camera camera;
    int width = 800; // the whole frame's size (the camera's aspect)
    int height = 600;
    RenderSettings settings;
    // Render only this window of the frame: its pixels are bit for bit those of the whole
    // frame's render (samples depend on the pixel alone, packets are aligned to the frame).
    std::optional<PixelWindow> crop = std::nullopt;
    PixelWindow window() const { return crop ? *crop : PixelWindow{0, 0, width, height}; }
};

struct RenderStats {
    double seconds = 0;      // wall-clock time of the tile passes
    double buildSeconds = 0; // Embree scene (and patch geometry) build
    RayStats rays;
    size_t boxes = 0;
    size_t triangles = 0;
    double raysPerSecond() const { return seconds > 0 ? rays.rays / seconds : 0; }
    double hitFraction() const {
        return rays.primaryRays ? double(rays.primaryHits) / rays.primaryRays : 0;
    }
    double meanNewtonIterations() const {
        return rays.newtonCalls ? double(rays.newtonIterations) / rays.newtonCalls : 0;
    }
};

// Renders `tile` for `pass` into `film`. Returns false when `cancel` was set midway (the tile
// is then incomplete and must not be shown).
bool renderTile(const RenderScene& scene, const RenderJob& job, const core::Lighting& lighting,
                const Tile& tile, const Pass& pass, Film& film, RayStats& stats,
                const std::atomic<bool>* cancel = nullptr);

int effectiveThreads(int requested); // 0: one per core

} // namespace render
