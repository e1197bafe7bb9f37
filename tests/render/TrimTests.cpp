// The direct method on trimmed patches against analytic answers per pixel centre: a plate with
// a round hole (the exact rational circle), a square hole and an island in it; and a trough hit
// twice by one ray, whose nearer hit lies in a hole: the ray must find the far one.
#include "RenderTestSupport.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace render;

namespace {

core::TrimCurve circle(glm::dvec2 c, double r) {
    const double s = std::sqrt(0.5);
    core::TrimCurve curve;
    curve.degree = 2;
    curve.knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    const glm::dvec2 offsets[9] = {{1, 0}, {1, -1}, {0, -1}, {-1, -1}, {-1, 0},
                                   {-1, 1}, {0, 1},  {1, 1},  {1, 0}};
    for (int i = 0; i < 9; ++i) {
        curve.points.push_back(c + r * offsets[i]);
        curve.weights.push_back(i % 2 ? s : 1.0);
    }
    return curve;
}

core::TrimCurve square(double u0, double v0, double u1, double v1) {
    core::TrimCurve c;
    c.degree = 1;
    c.points = {{u0, v0}, {u0, v1}, {u1, v1}, {u1, v0}, {u0, v0}};
    c.knots = core::clampedUniformTrimKnots(1, 5);
    return c;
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
    const RenderScene rs(scene, GeometrySettings{});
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
            // Pixel centres within 1e-9 of a curve are ties: either answer is right.
            const double nearest = std::min({std::abs(round - 1), std::abs(island - 0.25),
                                             std::abs(std::abs(px) - 2), std::abs(std::abs(py) - 2),
                                             std::abs(std::abs(px - 1) - 0.5),
                                             std::abs(std::abs(py) - 0.5)});
            if (nearest < 1e-9)
                continue;
            ++checked;
            wrong += hit != expected;
        }
    EXPECT_EQ(wrong, 0u) << "of " << checked;
    EXPECT_GT(checked, size_t(W * H) * 99 / 100);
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
    for (Method method : {Method::Direct}) {
        GeometrySettings g;
        g.method = method;
        const RenderScene rs(scene, g);
        RayStats stats;
        const core::Ray ray{{-3, 0, 0.5}, {1, 0, 0}};
        const auto hit = rs.intersect(ray, 0, 100, stats);
        ASSERT_TRUE(hit);
        EXPECT_NEAR(hit->t, 3 + std::sqrt(0.5), 1e-9);
        EXPECT_NEAR(hit->u, uFar, 1e-9);
        EXPECT_TRUE(rs.occluded(ray, 0, 100, stats)) << "the far wall shadows too";
        EXPECT_FALSE(rs.occluded(ray, 0, 3 + std::sqrt(0.5) - 1e-3, stats))
            << "through the hole nothing is in the way before the far wall";
        // Beside the hole the near wall is hit.
        const core::Ray beside{{-3, 0.5, 0.5}, {1, 0, 0}};
        const auto near = rs.intersect(beside, 0, 100, stats);
        ASSERT_TRUE(near);
        EXPECT_NEAR(near->t, 3 - std::sqrt(0.5), 1e-9);
    }
}

} // namespace
