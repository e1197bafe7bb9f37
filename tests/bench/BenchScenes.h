#pragma once
// The benchmark scenes: the bundled ones, and the vase copied on a grid (1,024 and 10,016
// patches), built at benchmark time, framed by the default camera.
#include "patchwork/core/S3dReader.h"

#include <glm/vec3.hpp>

#include <cmath>
#include <memory>
#include <string>

namespace bench {

inline std::shared_ptr<const core::Scene> bundled(const std::string& name) {
    return std::make_shared<const core::Scene>(
        core::readS3dFile(std::string(PATCHWORK_SCENES_DIR "/") + name).scene);
}

// `copies` vases 2.4 apart on a square grid (as scripts/make-bezier-vase.py --copies writes).
inline std::shared_ptr<const core::Scene> vases(int copies) {
    const auto one = bundled("bezier-vase.s3d");
    auto scene = std::make_shared<core::Scene>();
    scene->lights = one->lights;
    scene->ambient = one->ambient;
    const int columns = int(std::ceil(std::sqrt(double(copies))));
    for (int c = 0; c < copies; ++c) {
        const glm::dvec3 offset(2.4 * (c % columns), 2.4 * (c / columns), 0.0);
        for (const core::PatchObject& patch : one->patches) {
            core::SurfaceData data = patch.surface.data();
            for (glm::dvec3& p : data.points)
                p += offset;
            scene->addPatch(core::BSplineSurface(std::move(data)), patch.material, patch.name);
        }
    }
    return scene;
}

struct BenchScene {
    const char* label;
    std::shared_ptr<const core::Scene> (*make)();
};

inline const BenchScene kScenes[] = {
    {"two-patches", [] { return bundled("two-patches.s3d"); }},
    {"32-patches", [] { return bundled("32-patches.s3d"); }},
    {"bezier-vase", [] { return bundled("bezier-vase.s3d"); }},
    {"vase-x32 (1024 patches)", [] { return vases(32); }},
    {"vase-x313 (10016 patches)", [] { return vases(313); }},
};

} // namespace bench
