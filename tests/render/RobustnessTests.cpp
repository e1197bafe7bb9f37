// Hole-free, artefact-free direct intersection: hole counts against an exhaustive search,
// shadow acne on a convex surface, no NaN or black speckle on degenerate patches.
#include "RenderTestSupport.h"

#include "HoleCount.h"
#include "ReferenceAudit.h"
#include "patchwork/io/ImageFile.h"

#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace render;
using namespace render_test;

namespace {
constexpr int kWidth = 320, kHeight = 240;
}

class Holes : public ::testing::TestWithParam<const char*> {};

TEST_P(Holes, NoneAtTheDefaultSettings) {
    const auto scene = loadScene(GetParam());
    const RenderScene rs(scene, GeometrySettings{});
    const core::Camera camera = scene->effectiveCamera(double(kWidth) / kHeight);
    const HoleReport r = countHoles(rs, camera, kWidth, kHeight);
    RecordProperty("holes", int(r.holes));
    RecordProperty("candidates", int(r.candidates));
    EXPECT_GT(r.covered, size_t(kWidth * kHeight / 20));
    EXPECT_GT(r.candidates, 100u); // the silhouettes were examined
    EXPECT_EQ(r.holes, 0u) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Scenes, Holes,
                         ::testing::Values("two-patches.s3d", "stress-folds.s3d",
                                           "stress-saddle.s3d", "stress-degenerate.s3d",
                                           "rational-sphere.s3d", "rational-torus.s3d",
                                           "nonuniform-knots.s3d", "mixed-degrees.s3d"),
                         [](const auto& info) {
                             std::string n = info.param;
                             n = n.substr(0, n.find('.'));
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });

TEST(ReferenceAudit, SeesMissingAndWrongSurfaces) {
    // The measurement can fail: against the reference of the real scene, a scene with one
    // patch gone misses pixels, and one with a patch pushed back shows it at the wrong depth.
    const auto scene = loadScene("two-patches.s3d");
    const core::Camera camera = scene->effectiveCamera(double(kWidth) / kHeight);
    const ReferenceIntersector reference(*scene);
    auto without = std::make_shared<core::Scene>(*scene);
    without->patches.erase(without->patches.begin());
    const auto gone = test_support::auditAgainstReference(RenderScene(without, {}), reference,
                                                          camera, kWidth, kHeight);
    EXPECT_GT(gone.misses, 100u);
    auto moved = std::make_shared<core::Scene>(*scene);
    auto& s = moved->patches[1].surface;
    for (int j = 0; j < s.count(core::ParamDir::V); ++j)
        for (int i = 0; i < s.count(core::ParamDir::U); ++i)
            s.setPoint(i, j, s.point(i, j) + 0.01 * (camera.target - camera.eye));
    const auto pushed = test_support::auditAgainstReference(RenderScene(moved, {}), reference,
                                                            camera, kWidth, kHeight);
    EXPECT_GT(pushed.wrongDepth, 100u);
}

TEST(ShadowAcne, NoneFromFarCameras) {
    // The sphere seen from 10, 100 and 1000 times its distance (the view narrowed to match):
    // hit points must stay exact enough that no shadow ray starts inside the surface.
    const auto scene = loadScene("rational-sphere.s3d");
    for (Method method : {Method::Direct, Method::Tessellated})
        for (double factor : {10.0, 100.0, 1000.0}) {
            GeometrySettings g;
            g.method = method;
            g.tessellationLevel = 16;
            core::Camera camera = scene->effectiveCamera(double(kWidth) / kHeight);
            camera.eye = camera.target + factor * (camera.eye - camera.target);
            camera.fovyDegrees = 2.0 * glm::degrees(std::atan(
                std::tan(glm::radians(camera.fovyDegrees / 2)) / factor));
            // The light moves out with the camera, as a headlight would.
            auto far = std::make_shared<core::Scene>(*scene);
            far->lights = {{camera.eye + glm::dvec3(0, 0, 0.1 * factor), glm::dvec3(1.0)}};
            const RenderScene lit(far, g);
            EXPECT_EQ(countShadowAcne(lit, camera, kWidth, kHeight), 0u)
                << toString(method) << " at " << factor << "x";
        }
}

TEST(ShadowAcne, NoneOnAConvexSurface) {
    // Nothing on a sphere can shadow a point that faces the light.
    const auto scene = loadScene("rational-sphere.s3d");
    for (Method method : {Method::Direct, Method::Tessellated}) {
        GeometrySettings g;
        g.method = method;
        g.tessellationLevel = 16;
        const RenderScene rs(scene, g);
        const core::Camera camera = scene->effectiveCamera(double(kWidth) / kHeight);
        EXPECT_EQ(countShadowAcne(rs, camera, kWidth, kHeight), 0u) << toString(method);
    }
}

TEST(Degenerate, NoNanAndNoBlackSpeckle) {
    const auto scene = loadScene("stress-degenerate.s3d");
    for (core::EvaluatorKind e : {core::EvaluatorKind::DeBoor, core::EvaluatorKind::Basis}) {
        GeometrySettings g;
        g.evaluator = e;
        const RenderScene rs(scene, g);
        RenderJob job;
        job.width = kWidth;
        job.height = kHeight;
        job.camera = scene->effectiveCamera(double(kWidth) / kHeight);
        const RenderResult r = renderBlocking(rs, job);
        const auto mask = coverage(rs, job.camera, kWidth, kHeight);
        const auto rgb = io::toSrgb8(toImage(r.film));
        auto luminance = [&](int x, int y) {
            const size_t i = (size_t(y) * kWidth + x) * 3;
            return (rgb[i] + rgb[i + 1] + rgb[i + 2]) / (3.0 * 255.0);
        };
        int speckles = 0;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const glm::vec3 c = r.film.pixel(x, y);
                ASSERT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z));
                if (x == 0 || y == 0 || x == kWidth - 1 || y == kHeight - 1)
                    continue;
                // A covered pixel much darker than every one of its eight covered neighbours.
                bool isolated = mask[size_t(y) * kWidth + x];
                for (int dy = -1; dy <= 1 && isolated; ++dy)
                    for (int dx = -1; dx <= 1 && isolated; ++dx)
                        if (dx || dy)
                            isolated = mask[size_t(y + dy) * kWidth + x + dx] &&
                                       luminance(x + dx, y + dy) > luminance(x, y) + 0.25;
                speckles += isolated;
            }
        EXPECT_EQ(speckles, 0) << core::toString(e);
    }
}
