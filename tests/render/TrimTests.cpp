// The direct method on trimmed patches against analytic answers per pixel centre: a plate with
// a round hole (the exact rational circle), a square hole and an island in it; and a trough hit
// twice by one ray, whose nearer hit lies in a hole: the ray must find the far one.
#include "RenderTestSupport.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace render;

namespace {

// Clockwise circles and rectangles, as holes are written (core::trimCircle is checked against
// the analytic circle in core's tests).
core::TrimCurve circle(glm::dvec2 c, double r) {
    return core::trimCircle(c, r, true);
}

core::TrimCurve square(double u0, double v0, double u1, double v1) {
    return core::trimRectangle({u0, v0}, {u1, v1}, true);
}

// z = 0 over [-2, 2]^2: (x, y) = (-2 + 4u, -2 + 4v).
core::BSplineSurface plate() {
    core::SurfaceData d;
    d.degree[0] = d.degree[1] = 1;
    d.count[0] = d.count[1] = 2;
    d.knots[0] = d.knots[1] = {0, 0, 1, 1};
    d.points = {{-2, -2, 0}, {2, -2, 0}, {-2, 2, 0}, {2, 2, 0}};
    return core::BSplineSurface(std::move(d));
}

TEST(Trims, APlateWithARoundAndASquareHoleAndAnIslandIsRightOnEveryPixel) {
    auto scene = std::make_shared<core::Scene>();
    const core::ObjectId id = scene->addPatch(plate(), {});
    // Round hole radius 1 at (-1, 0) in space; square hole [0.5, 1.5] x [-0.5, 0.5] with an
    // island of radius 0.25 at (1, 0); the rest of the plate is surface.
    scene->findPatch(id)->trims = {
        {core::TrimLoop::Kind::Hole, {circle({0.25, 0.5}, 0.25)}},
        {core::TrimLoop::Kind::Hole, {square(0.625, 0.375, 0.875, 0.625)}},
        {core::TrimLoop::Kind::Outer, {circle({0.75, 0.5}, 0.0625)}},
        {core::TrimLoop::Kind::Outer, {square(0.0, 0.0, 1.0, 1.0)}}};
    // The direct method exactly; the tessellated method outside a band of its curve tolerance
    // (1e-4 of the patch's size, a chord's sagitta) around the curves.
    for (Method method : {Method::Direct, Method::Tessellated}) {
        GeometrySettings g;
        g.method = method;
        g.tessellationLevel = 16;
        const double band = method == Method::Direct ? 1e-9 : 1e-4 * std::sqrt(32.0) + 1e-9;
        const RenderScene rs(scene, g);
        const int W = 320, H = 320;
        size_t wrong = 0, checked = 0;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                // Straight down onto the plate: the pixel centre is the point (px, py).
                const double px = -2.2 + 4.4 * (x + 0.5) / W, py = -2.2 + 4.4 * (y + 0.5) / H;
                const core::Ray ray{{px, py, 5.0}, {0, 0, -1}};
                RayStats stats;
                const bool hit = rs.intersect(ray, 0, 100, stats).has_value();
                const double round = std::hypot(px + 1, py), island = std::hypot(px - 1, py);
                const bool inPlate = std::abs(px) < 2 && std::abs(py) < 2;
                const bool inSquare = std::abs(px - 1) < 0.5 && std::abs(py) < 0.5;
                const bool expected = inPlate && round > 1 && (!inSquare || island < 0.25);
                // Pixel centres within the band of a curve are ties: either answer is right.
                const double nearest = std::min({std::abs(round - 1), std::abs(island - 0.25),
                                                 std::abs(std::abs(px) - 2), std::abs(std::abs(py) - 2),
                                                 std::abs(std::abs(px - 1) - 0.5),
                                                 std::abs(std::abs(py) - 0.5)});
                if (nearest < band)
                    continue;
                ++checked;
                wrong += hit != expected;
            }
        EXPECT_EQ(wrong, 0u) << "of " << checked << " by " << toString(method);
        EXPECT_GT(checked, size_t(W * H) * 98 / 100);
    }
}

TEST(Trims, ThroughAHoleTheRayFindsTheSamePatchAgain) {
    // The trough z = x^2 over x in [-1, 1] (an exact quadratic Bezier in u), y in [-1, 1].
    core::SurfaceData d;
    d.degree[0] = 2;
    d.degree[1] = 1;
    d.count[0] = 3;
    d.count[1] = 2;
    d.knots[0] = {0, 0, 0, 1, 1, 1};
    d.knots[1] = {0, 0, 1, 1};
    d.points = {{-1, -1, 1}, {0, -1, -1}, {1, -1, 1}, {-1, 1, 1}, {0, 1, -1}, {1, 1, 1}};
    auto scene = std::make_shared<core::Scene>();
    const core::ObjectId id = scene->addPatch(core::BSplineSurface(std::move(d)), {});
    // A horizontal ray at z = 0.5 meets the trough at x = -sqrt(0.5) and x = +sqrt(0.5), that is
    // u = (1 -/+ sqrt(0.5)) / 2; a hole around the first.
    const double uNear = (1 - std::sqrt(0.5)) / 2, uFar = (1 + std::sqrt(0.5)) / 2;
    scene->findPatch(id)->trims = {{core::TrimLoop::Kind::Hole, {circle({uNear, 0.5}, 0.05)}}};
    for (Method method : {Method::Direct, Method::Tessellated}) {
        GeometrySettings g;
        g.method = method;
        const RenderScene rs(scene, g);
        RayStats stats;
        const core::Ray ray{{-3, 0, 0.5}, {1, 0, 0}};
        const auto hit = rs.intersect(ray, 0, 100, stats);
        ASSERT_TRUE(hit);
        // Exact for the direct method; the tessellation within its chords' depth error.
        const double exactness = method == Method::Direct ? 1e-9 : 2e-2;
        EXPECT_NEAR(hit->t, 3 + std::sqrt(0.5), exactness);
        EXPECT_NEAR(hit->u, uFar, exactness);
        EXPECT_TRUE(rs.occluded(ray, 0, 100, stats)) << "the far wall shadows too";
        EXPECT_FALSE(rs.occluded(ray, 0, 3 + std::sqrt(0.5) - 1e-3 - exactness, stats))
            << "through the hole nothing is in the way before the far wall";
        // Beside the hole the near wall is hit.
        const core::Ray beside{{-3, 0.5, 0.5}, {1, 0, 0}};
        const auto near = rs.intersect(beside, 0, 100, stats);
        ASSERT_TRUE(near);
        EXPECT_NEAR(near->t, 3 - std::sqrt(0.5), exactness);
    }
}

// (u, v) of a point on a surface of revolution about z whose u lines are meridians and v
// lines parallels: each found by bisection on the evaluated surface (angle about z, height).
glm::dvec2 parametersOf(const core::BSplineSurface& s, glm::dvec3 p, glm::dvec3 centre) {
    auto angle = [&](double u) {
        const glm::dvec3 q = core::evaluate(core::EvaluatorKind::DeBoor, s, u, 0.5).position - centre;
        double a = std::atan2(q.y, q.x);
        return a < 0 ? a + 2 * M_PI : a;
    };
    auto height = [&](double v) {
        return core::evaluate(core::EvaluatorKind::DeBoor, s, 0.0, v).position.z;
    };
    double a = std::atan2(p.y - centre.y, p.x - centre.x);
    a = a < 0 ? a + 2 * M_PI : a;
    double lo = 0, hi = 1;
    for (int i = 0; i < 60; ++i)
        (angle(0.5 * (lo + hi)) < a ? lo : hi) = 0.5 * (lo + hi);
    const double u = 0.5 * (lo + hi);
    lo = 0, hi = 1;
    for (int i = 0; i < 60; ++i)
        (height(0.5 * (lo + hi)) < p.z ? lo : hi) = 0.5 * (lo + hi);
    return {u, 0.5 * (lo + hi)};
}

TEST(Trims, ThroughTheSpheresWindowTheRayMeetsTheFarWallOrItsHole) {
    // trimmed-sphere.s3d: radius 1.2 about (0, 0, 1.2); a window u in [0.66, 0.84], v in
    // [0.3, 0.7]; a round hole of radius 0.1 about (0.25, 0.4) in (u, v); the floor z = 0 below.
    const auto scene = render_test::loadScene("trimmed-sphere.s3d");
    const core::BSplineSurface& sphere = scene->patches[0].surface;
    const glm::dvec3 centre(0, 0, 1.2);
    auto inRegion = [](glm::dvec2 uv, double& margin) {
        const double window = std::max({0.66 - uv.x, uv.x - 0.84, 0.3 - uv.y, uv.y - 0.7});
        const double hole = glm::length(uv - glm::dvec2(0.25, 0.4)) - 0.1;
        margin = std::min(std::abs(window), std::abs(hole));
        return window > 0 && hole > 0;
    };
    const int W = 240, H = 180;
    const core::Camera camera = scene->effectiveCamera(double(W) / H);
    const RenderScene rs(scene, GeometrySettings{});
    size_t wrong = 0, farWall = 0, throughBoth = 0, checked = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const core::Ray ray = camera.ray(x + 0.5, y + 0.5, W, H);
            const glm::dvec3 o = ray.origin - centre;
            const double b = glm::dot(o, ray.direction), c = glm::dot(o, o) - 1.44;
            const double disc = b * b - c;
            if (disc <= 1e-6)
                continue; // misses the sphere or grazes it
            double expected = -1, margin = 1, m;
            for (double t : {-b - std::sqrt(disc), -b + std::sqrt(disc)}) {
                const bool surface = inRegion(parametersOf(sphere, ray.origin + t * ray.direction, centre), m);
                margin = std::min(margin, m);
                if (surface) {
                    expected = t;
                    break;
                }
            }
            if (margin < 1e-6)
                continue; // a tie on a trim curve
            ++checked;
            RayStats stats;
            const auto hit = rs.intersect(ray, 0, 100, stats);
            const bool onSphere = hit && hit->patchIndex == 0;
            if (expected < 0) {
                ++throughBoth;
                wrong += onSphere;
            } else {
                farWall += expected > -b;
                // Depth is ill-conditioned at grazing angles: 1e-8 relative over the cosine.
                const glm::dvec3 normal = (ray.origin + expected * ray.direction - centre) / 1.2;
                const double cosine = std::abs(glm::dot(normal, ray.direction));
                const bool bad = !onSphere || std::abs(hit->t - expected) > 1e-8 * expected / cosine;
                if (bad && std::getenv("PATCHWORK_TRIM_DEBUG"))
                    std::printf("pixel %d %d expected %.9f got %s %.9f (%g %g) margin %g\n", x, y,
                                expected, onSphere ? "sphere" : "other", hit ? hit->t : -1.0,
                                hit ? hit->u : -1.0, hit ? hit->v : -1.0, margin);
                wrong += bad;
            }
        }
    EXPECT_EQ(wrong, 0u) << "of " << checked;
    EXPECT_GT(farWall, 500u) << "rays through the window onto the inside of the far wall";
    EXPECT_GT(throughBoth, 20u) << "rays through the window and the far wall's hole";
}

// Which pixel centres see patch `index` first.
std::vector<uint8_t> patchCoverage(const RenderScene& rs, const core::Camera& camera, int W, int H,
                                   int index) {
    std::vector<uint8_t> mask(size_t(W) * H);
    RayStats stats;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const auto hit = rs.intersect(camera.ray(x + 0.5, y + 0.5, W, H), 0, 1e30, stats);
            mask[size_t(y) * W + x] = hit && hit->patchIndex == index;
        }
    return mask;
}

TEST(Trims, DirectAndTessellatedMethodsCoverTheSamePixelsOfEveryTrimmedPatch) {
    for (const char* name : {"trimmed-plate.s3d", "trimmed-sphere.s3d", "trimmed-blob.s3d"}) {
        const auto scene = render_test::loadScene(name);
        const int W = 400, H = 300;
        const core::Camera camera = scene->effectiveCamera(double(W) / H);
        GeometrySettings tessellated;
        tessellated.method = Method::Tessellated;
        tessellated.tessellationLevel = 16;
        const RenderScene direct(scene, GeometrySettings{}), mesh(scene, tessellated);
        for (size_t i = 0; i < scene->patches.size(); ++i) {
            if (scene->patches[i].trims.empty())
                continue;
            const double iou = render_test::intersectionOverUnion(
                patchCoverage(direct, camera, W, H, int(i)), patchCoverage(mesh, camera, W, H, int(i)));
            RecordProperty(std::string(name) + "_iou", std::to_string(iou));
            std::printf("IOU %s patch %zu %.5f\n", name, i, iou);
            EXPECT_GE(iou, 0.995) << name << " patch " << i;
        }
    }
}

} // namespace
