#pragma once
#include "patchwork/core/S3dReader.h"
#include "patchwork/render/BlockingRender.h"
#include "patchwork/render/RenderScene.h"

#include <algorithm>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace render_test {

inline std::shared_ptr<const core::Scene> loadScene(const std::string& name) {
    return std::make_shared<const core::Scene>(
        core::readS3dFile(std::string(PATCHWORK_SCENES_DIR) + "/" + name).scene);
}

// Which pixel centres hit something (1) or nothing (0).
inline std::vector<uint8_t> coverage(const render::RenderScene& scene, const core::Camera& camera,
                                     int width, int height) {
    std::vector<uint8_t> mask(size_t(width) * height);
    render::RayStats stats;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            mask[size_t(y) * width + x] =
                scene
                    .intersect(camera.ray(x + 0.5, y + 0.5, width, height), 0,
                               std::numeric_limits<double>::infinity(), stats)
                    .has_value();
    return mask;
}

inline double intersectionOverUnion(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    size_t both = 0, either = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        both += a[i] && b[i];
        either += a[i] || b[i];
    }
    return either ? double(both) / either : 1.0;
}

} // namespace render_test
