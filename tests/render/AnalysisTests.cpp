// Analysis shading against closed forms, pixel by pixel: the exact unit sphere of
// rational-sphere.s3d (its floor hidden) has K = 1 and H = -1 at every hit; a torus and a
// paraboloid have K, H, k1 and k2 varying over the image; zebra stripes agree
// with stripes computed from the analytic ray/sphere intersection wherever a pixel is not on a
// stripe's edge.
#include "QuadraticGraphs.h"

#include "patchwork/render/Analysis.h"
#include "patchwork/render/AnalysisComparison.h"

#include "patchwork/core/S3dReader.h"
#include "patchwork/modeling/Primitives.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

const std::string kScenes = PATCHWORK_SCENES_DIR;

std::shared_ptr<const core::Scene> sphereAlone() {
    core::Scene scene = core::readS3dFile(kScenes + "/rational-sphere.s3d").scene;
    scene.patches.resize(1); // the sphere, without the floor
    return std::make_shared<const core::Scene>(std::move(scene));
}

} // namespace

TEST(Analysis, CurvatureMapsOfTheSphereAreItsCurvatureAtEveryPixel) {
    const auto scene = sphereAlone();
    const render::RenderScene traced(scene, render::GeometrySettings{});
    render::RenderJob job{scene->effectiveCamera(4.0 / 3.0), 160, 120, {}};
    for (auto [mode, expected] : {std::pair(render::AnalysisMode::Gaussian, 1.0),
                                  std::pair(render::AnalysisMode::Mean, -1.0),
                                  std::pair(render::AnalysisMode::MaxPrincipal, -1.0),
                                  std::pair(render::AnalysisMode::MinPrincipal, -1.0)}) {
        render::AnalysisSettings settings;
        settings.mode = mode;
        const render::AnalysisImage a = render::renderAnalysis(traced, job, settings);
        ASSERT_GT(a.hits, 3000u);
        size_t checked = 0;
        for (float v : a.values)
            if (std::isfinite(v)) {
                EXPECT_NEAR(v, expected, 1e-6) << render::toString(mode); // float storage
                ++checked;
            }
        EXPECT_EQ(checked, a.hits);
        EXPECT_NEAR(a.range, 1.0, 1e-6); // the 98th percentile of |value|
    }
}

TEST(Analysis, ZebraStripesOfTheSphereAreTheAnalyticStripes) {
    const auto scene = sphereAlone();
    const render::RenderScene traced(scene, render::GeometrySettings{});
    render::RenderJob job{scene->effectiveCamera(4.0 / 3.0), 200, 150, {}};
    render::AnalysisSettings settings;
    settings.mode = render::AnalysisMode::Zebra;
    settings.stripes = 10;
    const render::AnalysisImage a = render::renderAnalysis(traced, job, settings);
    size_t compared = 0, wrong = 0;
    for (int y = 0; y < job.height; ++y)
        for (int x = 0; x < job.width; ++x) {
            const core::Ray r = job.camera.ray(x + 0.5, y + 0.5, job.width, job.height);
            // The unit sphere at the origin: nearest root of |o + t d| = 1.
            const double b = glm::dot(r.origin, r.direction);
            const double disc = b * b - (glm::dot(r.origin, r.origin) - 1);
            const size_t i = size_t(y) * job.width + x;
            if (disc < 1e-3) { // misses (or grazes: the tessellation-free edge is fine either way)
                continue;
            }
            const glm::dvec3 p = r.origin + (-b - std::sqrt(disc)) * r.direction;
            const glm::dvec3 reflected = glm::reflect(r.direction, glm::normalize(p));
            const double angle = std::acos(std::clamp(reflected.z, -1.0, 1.0));
            const double phase = angle / 3.14159265358979323846 * settings.stripes;
            if (std::abs(phase - std::round(phase)) < 1e-3) // on a stripe's edge: either colour
                continue;
            ASSERT_TRUE(std::isfinite(a.values[i])) << x << "," << y;
            const bool light = std::fmod(phase, 2.0) < 1.0;
            const float shown = a.image.linear[3 * i];
            wrong += light != (shown > 0.5f);
            ++compared;
        }
    EXPECT_GT(compared, 5000u);
    EXPECT_EQ(wrong, 0u);
}

// The tessellated method's curvature is the exact vertex curvature blended across triangles.
// On the sphere every vertex has K = 1 and H = -1, so the blend is exact too; on the vase it
// is a linear interpolation, whose error falls as the square of the step (16 x from 4 to 16
// steps per span; at least 4 x asked, silhouettes aside).
TEST(Analysis, TessellatedCurvatureIsTheVertexValuesBlended) {
    const auto sphere = sphereAlone();
    const render::RenderJob job{sphere->effectiveCamera(4.0 / 3.0), 160, 120, {}};
    render::GeometrySettings tessellated;
    tessellated.method = render::Method::Tessellated;
    tessellated.tessellationLevel = 4;
    render::AnalysisSettings settings;
    settings.mode = render::AnalysisMode::Gaussian;
    const render::AnalysisImage exact =
        render::renderAnalysis(render::RenderScene(sphere, render::GeometrySettings{}), job, settings);
    const render::AnalysisImage mesh =
        render::renderAnalysis(render::RenderScene(sphere, tessellated), job, settings);
    const render::CurvatureDifference d = render::compareCurvature(exact, mesh, exact.range);
    EXPECT_GT(d.pixels, 3000u);
    EXPECT_LT(d.largest, 1e-6); // float storage
    EXPECT_LT(d.coverageMismatch, d.pixels / 20) << "only the chords' silhouette differs";

    const auto vase = std::make_shared<const core::Scene>(
        core::readS3dFile(kScenes + "/bezier-vase.s3d").scene);
    const render::RenderJob vaseJob{vase->effectiveCamera(4.0 / 3.0), 160, 120, {}};
    settings.mode = render::AnalysisMode::Mean;
    const render::AnalysisImage vaseExact =
        render::renderAnalysis(render::RenderScene(vase, render::GeometrySettings{}), vaseJob, settings);
    double rmse[2];
    for (int k = 0; k < 2; ++k) {
        tessellated.tessellationLevel = k == 0 ? 4 : 16;
        const render::AnalysisImage m =
            render::renderAnalysis(render::RenderScene(vase, tessellated), vaseJob, settings);
        rmse[k] = render::compareCurvature(vaseExact, m, vaseExact.range).rmse;
    }
    std::printf("vase mean curvature RMSE: 4/span %.4g, 16/span %.4g (range %.4g)\n", rmse[0],
                rmse[1], vaseExact.range);
    EXPECT_GT(rmse[1], 0.0);
    EXPECT_GT(rmse[0], 4 * rmse[1]);
}

// Surfaces whose curvature varies from pixel to pixel, against closed forms at the hit: an
// exact torus (major radius R, tube radius a, normals outward) and a paraboloid z = c (x^2 + y^2)
// as a biquadratic Bezier patch (normals up). Evaluating at the wrong (u, v), or swapping k1
// and k2, fails here where it passes on a sphere. Curvature signs as on the sphere: negative
// where the surface bends away from its normal.
namespace {

struct Principal {
    double kMax, kMin;
};

Principal torusCurvature(const glm::dvec3& p, double R, double a) {
    const double rho = std::hypot(p.x, p.y), cosTheta = (rho - R) / a;
    const double tube = -1.0 / a, parallel = -cosTheta / rho;
    return {std::max(tube, parallel), std::min(tube, parallel)};
}

Principal paraboloidCurvature(const glm::dvec3& p, double c) {
    const double w = std::sqrt(1 + 4 * c * c * (p.x * p.x + p.y * p.y));
    const double meridian = 2 * c / (w * w * w), parallel = 2 * c / w;
    return {std::max(meridian, parallel), std::min(meridian, parallel)};
}

double expectedValue(render::AnalysisMode mode, Principal k) {
    switch (mode) {
    case render::AnalysisMode::Gaussian:
        return k.kMax * k.kMin;
    case render::AnalysisMode::Mean:
        return 0.5 * (k.kMax + k.kMin);
    case render::AnalysisMode::MaxPrincipal:
        return k.kMax;
    default:
        return k.kMin;
    }
}

// Every pixel the ray tracer hits: the analysis value there against the closed form at the hit.
template <class TruthAt>
void expectCurvatureMaps(const std::shared_ptr<const core::Scene>& scene, const core::Camera& camera,
                         TruthAt truth, const char* what) {
    const render::RenderScene traced(scene, render::GeometrySettings{});
    const render::RenderJob job{camera, 120, 90, {}};
    for (auto mode : {render::AnalysisMode::Gaussian, render::AnalysisMode::Mean,
                      render::AnalysisMode::MaxPrincipal, render::AnalysisMode::MinPrincipal}) {
        render::AnalysisSettings settings;
        settings.mode = mode;
        const render::AnalysisImage a = render::renderAnalysis(traced, job, settings);
        size_t checked = 0;
        double lowest = INFINITY, highest = -INFINITY;
        render::RayStats stats;
        for (int y = 0; y < job.height; ++y)
            for (int x = 0; x < job.width; ++x) {
                const auto hit = traced.intersect(camera.ray(x + 0.5, y + 0.5, job.width, job.height),
                                                  0, INFINITY, stats);
                const float value = a.values[size_t(y) * job.width + x];
                ASSERT_EQ(hit.has_value(), std::isfinite(value)) << what << " pixel " << x << "," << y;
                if (!hit)
                    continue;
                const double expected = expectedValue(mode, truth(hit->position));
                ASSERT_NEAR(value, expected, 2e-6 * std::max(1.0, std::abs(expected)))
                    << what << " " << render::toString(mode) << " at pixel " << x << "," << y;
                lowest = std::min(lowest, expected);
                highest = std::max(highest, expected);
                ++checked;
            }
        EXPECT_GT(checked, size_t(job.width * job.height / 8)) << what;
        // (The torus' smaller principal curvature is the tube's, -1/a, everywhere.)
        if (mode == render::AnalysisMode::Gaussian || mode == render::AnalysisMode::Mean) {
            EXPECT_GT(highest - lowest, 0.05 * std::max(std::abs(highest), std::abs(lowest)))
                << what << " " << render::toString(mode) << ": the value should vary over the image";
        }
    }
}

} // namespace

TEST(Analysis, CurvatureMapsOfATorusAreItsClosedFormsAtEveryPixel) {
    const double R = 1.6, a = 0.55;
    core::Scene scene;
    scene.patches.push_back({1, "torus", modeling::torus({0, 0, 0}, {0, 0, 1}, R, a), {}, {}});
    const auto shared = std::make_shared<const core::Scene>(std::move(scene));
    const core::Camera camera{{0.5, -5.5, 3.5}, {0, 0, 0}, {0, 0, 1}, 40};
    expectCurvatureMaps(shared, camera, [&](const glm::dvec3& p) {
        // The hit lies on the torus: (rho - R)^2 + z^2 = a^2.
        EXPECT_NEAR(std::hypot(std::hypot(p.x, p.y) - R, p.z), a, 1e-7);
        return torusCurvature(p, R, a);
    }, "torus");
}

TEST(Analysis, CurvatureMapsOfAParaboloidAreItsClosedFormsAtEveryPixel) {
    const double c = 0.6;
    // z = c (x^2 + y^2) on [-1, 1]^2 as an exact bicubic patch (QuadraticGraphs.h); u along x
    // and v along y make Su x Sv point up.
    const core::BSplineSurface bowl = render_test::quadraticGraph(c, c, -1, -1, 2);
    core::Scene scene;
    scene.patches.push_back({1, "paraboloid", bowl, {}, {}});
    const auto shared = std::make_shared<const core::Scene>(std::move(scene));
    const core::Camera camera{{0.8, -3.2, 3.0}, {0, 0, 0.4}, {0, 0, 1}, 45};
    expectCurvatureMaps(shared, camera, [&](const glm::dvec3& p) {
        EXPECT_NEAR(p.z, c * (p.x * p.x + p.y * p.y), 1e-7);
        return paraboloidCurvature(p, c);
    }, "paraboloid");
}
