// The trimmed tessellation against analytic truth: areas of plates with round and square holes
// and an island, a window in a rational cylinder, the mesh's boundary on the curves, its
// topology (Euler characteristic of the holes and islands), and untrimmed patches unchanged.
#include "patchwork/tessellation/PatchTessellation.h"

#include "patchwork/core/Trim.h"

#include "MeshMeasures.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

namespace {

constexpr double kPi = std::numbers::pi;

core::TrimCurve circle(glm::dvec2 c, double r, bool clockwise) {
    return core::trimCircle(c, r, clockwise);
}

core::TrimCurve rectangle(double u0, double v0, double u1, double v1) {
    return core::trimRectangle({u0, v0}, {u1, v1}, true);
}

// z = 0 over [-2, 2]^2, bicubic (so the grid has interior lines): (x, y) = (-2 + 4u, -2 + 4v).
core::BSplineSurface plate() {
    core::SurfaceData d;
    d.degree[0] = d.degree[1] = 3;
    d.count[0] = d.count[1] = 5;
    d.knots[0] = d.knots[1] = {0, 0, 0, 0, 0.5, 1, 1, 1, 1};
    const double xs[5] = {0, 1.0 / 6, 0.5, 5.0 / 6, 1};
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i)
            d.points.push_back({-2 + 4 * xs[i], -2 + 4 * xs[j], 0});
    return core::BSplineSurface(std::move(d));
}

using test_support::boundaryEdges;
using test_support::meshArea;

int eulerCharacteristic(const core::TriangleMesh& m) {
    std::set<std::pair<uint32_t, uint32_t>> edges;
    std::set<uint32_t> vertices(m.indices.begin(), m.indices.end());
    for (size_t t = 0; t < m.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            uint32_t a = m.indices[t + k], b = m.indices[t + (k + 1) % 3];
            edges.insert({std::min(a, b), std::max(a, b)});
        }
    return int(vertices.size()) - int(edges.size()) + int(m.indices.size() / 3);
}

// Round hole of radius 1 at (-1, 0), square hole [0.5, 1.5] x [-0.5, 0.5] with an island of
// radius 0.25 at (1, 0), in space; the domain's rectangle is the outer loop.
std::vector<core::TrimLoop> holesAndIsland() {
    return {{core::TrimLoop::Kind::Hole, {circle({0.25, 0.5}, 0.25, true)}},
            {core::TrimLoop::Kind::Hole, {rectangle(0.625, 0.375, 0.875, 0.625)}},
            {core::TrimLoop::Kind::Hole, {circle({0.75, 0.5}, 0.0625, false)}}};
}

// Distance of a point of the plane z = 0 from the nearest trim curve or plate edge.
double distanceFromCurves(glm::dvec3 p) {
    const double round = std::abs(std::hypot(p.x + 1, p.y) - 1);
    const double island = std::abs(std::hypot(p.x - 1, p.y) - 0.25);
    const double sq = std::max(std::abs(p.x - 1), std::abs(p.y)); // Chebyshev "radius"
    const double square = std::abs(sq - 0.5);
    const double rim = std::abs(std::max(std::abs(p.x), std::abs(p.y)) - 2);
    return std::min({round, island, square, rim});
}

TEST(TrimmedTessellation, PlateAreaMatchesTheAnalyticAreaWithinTheBoundaryTolerance) {
    const core::BSplineSurface s = plate();
    const double exact = 16 - kPi - 1 + kPi * 0.0625;
    const double perimeter = 16 + 2 * kPi + 4 + 2 * kPi * 0.25;
    for (int steps : {4, 16, 64}) {
        const auto us = core::uniformParameters(s, core::ParamDir::U, steps);
        const auto vs = core::uniformParameters(s, core::ParamDir::V, steps);
        const auto t = tessellation::tessellateTrimmed(s, holesAndIsland(), us, vs, 0);
        EXPECT_GT(t.boundaryDeviation, 0);
        // Chords inside convex curves lose at most the sagitta along the curve's length.
        EXPECT_NEAR(meshArea(t.mesh), exact, perimeter * t.boundaryDeviation) << steps;
        EXPECT_LT(std::abs(meshArea(t.mesh) - exact), 1e-2) << steps;
    }
}

TEST(TrimmedTessellation, AdaptiveToleranceBoundsTheAreaError) {
    const core::BSplineSurface s = plate();
    const double exact = 16 - kPi - 1 + kPi * 0.0625;
    const double perimeter = 16 + 2 * kPi + 4 + 2 * kPi * 0.25;
    double previous = 1e300;
    for (double tolerance : {1e-2, 1e-3, 1e-4}) {
        const auto us = core::uniformParameters(s, core::ParamDir::U, 1);
        const auto t = tessellation::tessellateTrimmed(s, holesAndIsland(), us, us, tolerance);
        EXPECT_LE(t.boundaryDeviation, tolerance);
        const double error = std::abs(meshArea(t.mesh) - exact);
        EXPECT_LE(error, perimeter * tolerance) << tolerance;
        EXPECT_LT(error, previous);
        previous = error;
    }
}

TEST(TrimmedTessellation, BoundaryVerticesLieOnTheCurvesAndEdgesFollowThem) {
    const core::BSplineSurface s = plate();
    const auto us = core::uniformParameters(s, core::ParamDir::U, 16);
    const auto t = tessellation::tessellateTrimmed(s, holesAndIsland(), us, us, 0);
    const auto edges = boundaryEdges(t.mesh);
    ASSERT_GT(edges.size(), 100u);
    for (const auto& [a, b] : edges) {
        const glm::dvec3 p = t.mesh.positions[a], q = t.mesh.positions[b];
        EXPECT_LT(distanceFromCurves(p), 1e-9);
        EXPECT_LE(distanceFromCurves(0.5 * (p + q)), t.boundaryDeviation + 1e-12);
    }
    // No triangle reaches into a hole: every centroid is surface by the analytic rule, or
    // within the tolerance of a curve.
    for (size_t i = 0; i < t.mesh.indices.size(); i += 3) {
        const glm::dvec3 c = (t.mesh.positions[t.mesh.indices[i]] +
                              t.mesh.positions[t.mesh.indices[i + 1]] +
                              t.mesh.positions[t.mesh.indices[i + 2]]) / 3.0;
        const bool inSquare = std::abs(c.x - 1) < 0.5 && std::abs(c.y) < 0.5;
        const bool surface =
            std::hypot(c.x + 1, c.y) > 1 && (!inSquare || std::hypot(c.x - 1, c.y) < 0.25);
        EXPECT_TRUE(surface || distanceFromCurves(c) <= t.boundaryDeviation) << c.x << " " << c.y;
    }
}

TEST(TrimmedTessellation, TopologyHasTheHolesAndTheIsland) {
    const core::BSplineSurface s = plate();
    const auto us = core::uniformParameters(s, core::ParamDir::U, 8);
    const auto t = tessellation::tessellateTrimmed(s, holesAndIsland(), us, us, 0);
    // A plate with two holes (chi = 1 - 2) and an island disc (chi = 1).
    EXPECT_EQ(eulerCharacteristic(t.mesh), 0);
    // Every triangle winds as the untrimmed grid's: its normal along the surface's.
    for (size_t i = 0; i < t.mesh.indices.size(); i += 3) {
        const glm::dvec3 p = t.mesh.positions[t.mesh.indices[i]], q = t.mesh.positions[t.mesh.indices[i + 1]],
                         r = t.mesh.positions[t.mesh.indices[i + 2]];
        EXPECT_GT(glm::dot(glm::cross(q - p, r - p), t.mesh.normals[t.mesh.indices[i]]), 0);
    }
}

TEST(TrimmedTessellation, AnOuterLoopReplacesTheDomainRectangle) {
    const core::BSplineSurface s = plate();
    const auto us = core::uniformParameters(s, core::ParamDir::U, 8);
    // A disc of radius 0.4 in (u, v) = 1.6 in space, and a hole of 0.2 (0.8) inside it.
    const std::vector<core::TrimLoop> loops = {
        {core::TrimLoop::Kind::Outer, {circle({0.5, 0.5}, 0.4, false)}},
        {core::TrimLoop::Kind::Hole, {circle({0.5, 0.5}, 0.2, true)}}};
    const auto t = tessellation::tessellateTrimmed(s, loops, us, us, 1e-5);
    EXPECT_NEAR(meshArea(t.mesh), kPi * (1.6 * 1.6 - 0.8 * 0.8), 2 * kPi * 2.4 * 1e-5);
    EXPECT_EQ(eulerCharacteristic(t.mesh), 0); // an annulus
}

// A half cylinder of radius 2 (rational quadratic in u: two quarter arcs), height 3 along z.
core::BSplineSurface halfCylinder() {
    core::SurfaceData d;
    d.degree[0] = 2;
    d.degree[1] = 1;
    d.count[0] = 5;
    d.count[1] = 2;
    d.knots[0] = {0, 0, 0, 0.5, 0.5, 1, 1, 1};
    d.knots[1] = {0, 0, 1, 1};
    const double s = std::sqrt(0.5);
    const glm::dvec2 xy[5] = {{2, 0}, {2, 2}, {0, 2}, {-2, 2}, {-2, 0}};
    const double w[5] = {1, s, 1, s, 1};
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 5; ++i) {
            d.points.push_back({xy[i].x, xy[i].y, 3.0 * j});
            d.weights.push_back(w[i]);
        }
    return core::BSplineSurface(std::move(d));
}

TEST(TrimmedTessellation, AWindowInARationalCylinderHasTheAreaOfItsAngle) {
    const core::BSplineSurface s = halfCylinder();
    // The window's sides are rulings (constant u) and circles (constant v): its area is the
    // radius times the angle between its rulings times its height, whatever the parametrisation.
    const double ua = 0.3, ub = 0.8, va = 0.2, vb = 0.6;
    auto angle = [&](double u) {
        const glm::dvec3 p = core::evaluate(core::EvaluatorKind::DeBoor, s, u, 0).position;
        return std::atan2(p.y, p.x);
    };
    const double window = 2 * (angle(ub) - angle(ua)) * 3 * (vb - va);
    const double exact = 2 * kPi * 3 - window;
    const auto us = core::uniformParameters(s, core::ParamDir::U, 16);
    const auto vs = core::uniformParameters(s, core::ParamDir::V, 16);
    const auto t = tessellation::tessellateTrimmed(
        s, {{core::TrimLoop::Kind::Hole, {rectangle(ua, va, ub, vb)}}}, us, vs, 1e-4);
    const double untrimmed = meshArea(core::tessellateGrid(s, us, vs));
    // The flat triangles lose the same fraction of the cylinder wherever they are: compare
    // against the untrimmed mesh's own loss.
    EXPECT_NEAR(meshArea(t.mesh) / untrimmed, exact / (2 * kPi * 3), 2e-4);
    EXPECT_EQ(eulerCharacteristic(t.mesh), 0); // a strip with a hole
}

TEST(TrimmedTessellation, AnUntrimmedPatchIsTheGridMesh) {
    const core::BSplineSurface s = plate();
    core::PatchObject patch;
    patch.surface = s;
    const core::TriangleMesh a = tessellation::tessellatePatch(patch, 8);
    const core::TriangleMesh b = core::tessellateUniform(s, 8);
    EXPECT_EQ(a.indices, b.indices);
    EXPECT_EQ(a.positions, b.positions);
}

} // namespace

namespace {

// The largest distance of a triangle's flat face from the surface at the same parameters, over
// 66 points of a barycentric grid on it (corners aside): more than the tessellation measures.
double worstTriangleDeviation(const core::BSplineSurface& s, const core::TriangleMesh& m) {
    double worst = 0;
    constexpr int n = 12;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                const double wa = double(i) / n, wb = double(j) / n, wc = 1 - wa - wb;
                const glm::dvec2 uv = wa * m.uvs[a] + wb * m.uvs[b] + wc * m.uvs[c];
                const glm::dvec3 flat = wa * m.positions[a] + wb * m.positions[b] + wc * m.positions[c];
                const glm::dvec3 exact = core::evaluate(core::EvaluatorKind::DeBoor, s, uv.x, uv.y).position;
                worst = std::max(worst, glm::length(exact - flat));
            }
    }
    return worst;
}

// The region's area on the surface and its outline's length, from a tessellation a thousand
// times finer than the ones tested.
struct Reference {
    double area, perimeter;
};
Reference fineReference(const core::BSplineSurface& s, const std::vector<core::TrimLoop>& loops) {
    const auto fine = tessellation::tessellateTrimmed(s, loops, core::uniformParameters(s, core::ParamDir::U, 256),
                                                      core::uniformParameters(s, core::ParamDir::V, 256), 1e-6);
    return {meshArea(fine.mesh), test_support::boundaryLength(fine.mesh)};
}

} // namespace

// A round window's outline cut into a half cylinder whose adaptive grid is fine across the curve
// and has no line inside the window along the straight rulings: the
// triangulation alone fans the window with triangles straight across the curve, far off the
// surface. Each is measured and refined until every one lies within the tolerance, and the
// area is then within perimeter x tolerance of the surface's.
TEST(TrimmedTessellation, TrianglesAcrossACurvedSurfaceAreRefinedToTheTolerance) {
    const core::BSplineSurface s = halfCylinder();
    const double tolerance = 1e-3;
    const core::AdaptiveResult grid = core::tessellateAdaptive(s, tolerance);
    ASSERT_LE(grid.deviation, tolerance);
    ASSERT_EQ(grid.vs.size(), 2u); // the rulings are straight: no line between the ends
    const std::vector<core::TrimLoop> window = {{core::TrimLoop::Kind::Outer, {circle({0.5, 0.5}, 0.4, false)}}};
    const auto t = tessellation::tessellateTrimmed(s, window, grid.us, grid.vs, tolerance);
    EXPECT_LE(t.interiorDeviation, tolerance);
    EXPECT_LE(worstTriangleDeviation(s, t.mesh), 1.05 * tolerance);
    const Reference fine = fineReference(s, window);
    EXPECT_NEAR(meshArea(t.mesh), fine.area, fine.perimeter * tolerance);
}

// A wide, low wall (a half cylinder of radius 100 and height 0.3: u an angle, v a length, a
// thousand times slower), as CAD files give a ring's side. Delaunay in (u, v) as they are made
// slivers standing across the wall, within the tolerance at every point measured and with many
// times its area (a real file's ring wall: 8.7 times); triangulated at the surface's own scale,
// the area is the surface's within perimeter x tolerance.
TEST(TrimmedTessellation, AWideLowWallIsTriangulatedAtItsOwnScaleNotInSlivers) {
    core::SurfaceData d = halfCylinder().data();
    for (glm::dvec3& p : d.points)
        p = {50 * p.x, 50 * p.y, 0.1 * p.z};
    const core::BSplineSurface s(std::move(d));
    const double tolerance = 0.05;
    const core::AdaptiveResult grid = core::tessellateAdaptive(s, tolerance);
    const std::vector<core::TrimLoop> window = {{core::TrimLoop::Kind::Outer, {circle({0.5, 0.5}, 0.4, false)}}};
    const auto t = tessellation::tessellateTrimmed(s, window, grid.us, grid.vs, tolerance);
    const Reference fine = fineReference(s, window);
    EXPECT_NEAR(meshArea(t.mesh), fine.area, fine.perimeter * tolerance);
    EXPECT_LE(t.interiorDeviation, tolerance);
}
