// Continuity across edges on constructed pairs whose answer is known: the two halves of one
// C2 spline (G2, found again when one half is turned round and refined), a known gap, a known
// crease angle, a tangent join of an arc and a line (G1, curvature jump 1/r), a sphere's seam.
#include "patchwork/core/Continuity.h"

#include "EdgeForms.h"

#include "patchwork/modeling/MatchEdge.h"
#include "patchwork/modeling/PatchOperations.h"
#include "patchwork/modeling/Primitives.h"
#include "patchwork/modeling/SurfaceTools.h"

#include "patchwork/core/Evaluator.h"
#include "patchwork/core/KnotVector.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

using core::BSplineSurface;
using core::ParamDir;

namespace {

BSplineSurface smoothPatch() {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> z(-0.5, 0.5);
    core::SurfaceData d;
    d.degree[0] = d.degree[1] = 3;
    d.count[0] = 7, d.count[1] = 5;
    d.knots[0] = core::clampedUniformKnots(3, 7);
    d.knots[1] = core::clampedUniformKnots(3, 5);
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 7; ++i)
            d.points.push_back({double(i), double(j), z(rng)});
    return BSplineSurface(d);
}

std::vector<core::EdgeContinuity> analyze(const std::vector<BSplineSurface>& patches) {
    std::vector<const BSplineSurface*> p;
    for (const auto& s : patches)
        p.push_back(&s);
    return core::analyzeContinuity(p);
}

} // namespace

TEST(Continuity, TheHalvesOfOneC2SplineAreG2HoweverTheyAreParametrised) {
    const auto [lower, upper] = modeling::split(smoothPatch(), ParamDir::U, 0.37);
    auto edges = analyze({lower, upper});
    ASSERT_EQ(edges.size(), 1u);
    EXPECT_EQ(edges[0].edgeA, 1); // lower's u = u1 ...
    EXPECT_EQ(edges[0].edgeB, 0); // ... against upper's u = u0
    EXPECT_FALSE(edges[0].reversed);
    EXPECT_LT(edges[0].gap, 1e-12);
    EXPECT_LT(edges[0].angle, 1e-7);
    EXPECT_LT(edges[0].relativeCurvatureJump, 1e-6);
    EXPECT_EQ(edges[0].continuity, 2);
    // The upper half reversed along its edge, swapped and refined: the same join.
    const BSplineSurface turned =
        modeling::refined(modeling::swapped(modeling::reversed(upper, ParamDir::V)), 3, 2);
    edges = analyze({lower, turned});
    ASSERT_EQ(edges.size(), 1u);
    EXPECT_TRUE(edges[0].reversed);
    EXPECT_EQ(edges[0].edgeB, 2); // swapped: its u edge is now a v edge
    EXPECT_EQ(edges[0].continuity, 2);
    EXPECT_LT(edges[0].gap, 1e-12);
}

TEST(Continuity, AGapAndACreaseAreMeasuredAsBuilt) {
    const auto [lower, upper] = modeling::split(smoothPatch(), ParamDir::U, 0.5);
    core::SurfaceData d = upper.data();
    for (glm::dvec3& p : d.points)
        p.z += 2e-4;
    auto edges = analyze({lower, BSplineSurface(d)});
    ASSERT_EQ(edges.size(), 1u);
    // The distance to the other edge: the shift, less where the edge slopes (at most 1e-4 of it
    // at the station where it is flattest).
    EXPECT_LE(edges[0].gap, 2e-4 * (1 + 1e-9));
    EXPECT_GE(edges[0].gap, 2e-4 * (1 - 1e-4));
    EXPECT_EQ(edges[0].continuity, -1); // not even G0
    // Two planes meeting at 10 degrees along x = 1.
    const double theta = glm::radians(10.0);
    const BSplineSurface flat = modeling::plane({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    const BSplineSurface tilted = modeling::plane({1, 0, 0}, {std::cos(theta), 0, std::sin(theta)}, {0, 1, 0});
    edges = analyze({flat, tilted});
    ASSERT_EQ(edges.size(), 1u);
    EXPECT_LT(edges[0].gap, 1e-15);
    EXPECT_NEAR(edges[0].angle, theta, 1e-12);
    EXPECT_EQ(edges[0].continuity, 0);
}

TEST(Continuity, AnArcMeetingItsTangentLineIsG1AndASpheresSeamG2) {
    // A quarter cylinder of radius 2 (axis y) and the plane it runs into tangentially.
    const double r = 2;
    const auto arc = modeling::circleArc({0, 0, r}, {0, 0, -1}, {1, 0, 0}, r, 0, glm::half_pi<double>());
    const BSplineSurface curved = modeling::extrude(arc, {0, 3, 0}); // from (0,0,0) to (2,0,2)
    const BSplineSurface wall = modeling::plane({r, 0, r}, {0, 0, 1.5}, {0, 3, 0});
    auto edges = analyze({curved, wall});
    ASSERT_EQ(edges.size(), 1u);
    EXPECT_LT(edges[0].angle, 1e-9);
    EXPECT_NEAR(edges[0].curvatureJump, 1 / r, 1e-9);
    EXPECT_EQ(edges[0].continuity, 1);
    // A sphere's seam: the patch meets itself there, smoothly; its poles are no edges.
    edges = analyze({modeling::sphere({0, 0, 0}, 1.5)});
    ASSERT_EQ(edges.size(), 1u);
    EXPECT_EQ(edges[0].a, edges[0].b);
    EXPECT_EQ(edges[0].continuity, 2);
}

TEST(MatchEdge, ReachesTheContinuityAskedForAsMeasured) {
    // Two halves of a smooth patch, the upper one's rows near the edge disturbed: a crease.
    const auto [lower, upper] = modeling::split(smoothPatch(), ParamDir::U, 0.45);
    core::SurfaceData d = upper.data();
    const int nu = upper.count(ParamDir::U);
    for (int j = 0; j < upper.count(ParamDir::V); ++j) {
        d.points[size_t(1 + j * nu)].z += 0.3 + 0.05 * j; // row 1: the tangent plane tilts
        d.points[size_t(2 + j * nu)].z -= 0.2;            // row 2: the curvature changes
        d.points[size_t(0 + j * nu)].z += 1e-3;           // row 0: a small gap too
    }
    const BSplineSurface disturbed(d);
    auto before = analyze({disturbed, lower});
    ASSERT_EQ(before.size(), 1u);
    EXPECT_EQ(before[0].continuity, -1);
    // The disturbed patch's u0 edge onto lower's u1 edge, at each level.
    for (int level : {0, 1, 2}) {
        const modeling::MatchedEdge m = modeling::matchEdge(disturbed, 0, lower, 1, level);
        EXPECT_GE(m.measured.continuity, level) << "G" << level;
        EXPECT_LT(m.measured.gap, 1e-12);
        if (level >= 1) {
            EXPECT_LT(m.measured.angle, 1e-9);
        }
        if (level == 2) {
            EXPECT_LT(m.measured.relativeCurvatureJump, 1e-9);
        }
        // And measured again from the outside, the same.
        const auto again = analyze({m.surface, lower});
        ASSERT_EQ(again.size(), 1u);
        EXPECT_EQ(again[0].continuity, m.measured.continuity);
        // The far edge did not move.
        const auto [u0, u1] = m.surface.domain(ParamDir::U);
        for (double v : {0.0, 0.3, 1.0})
            EXPECT_LT(glm::length(core::evaluateDeBoor(m.surface, u1, v).position -
                                  core::evaluateDeBoor(disturbed, u1, v).position), 1e-12);
    }
    // Onto an edge that is elsewhere: refused.
    EXPECT_THROW((void)modeling::matchEdge(disturbed, 1, lower, 0, 1), core::Error);
}

TEST(MatchEdge, ContinuityHoldsByFiniteDifferencesOfTheTwoNets) {
    const auto [lower, upper] = modeling::split(smoothPatch(), ParamDir::U, 0.45);
    core::SurfaceData d = upper.data();
    const int nu = upper.count(ParamDir::U);
    for (int j = 0; j < upper.count(ParamDir::V); ++j) {
        d.points[size_t(1 + j * nu)].z += 0.3 + 0.05 * j;
        d.points[size_t(2 + j * nu)].z -= 0.2;
        d.points[size_t(0 + j * nu)].z += 1e-3;
    }
    const BSplineSurface disturbed(d);
    for (int level : {1, 2}) {
        const BSplineSurface moved = modeling::matchEdge(disturbed, 0, lower, 1, level).surface;
        const auto [v0, v1] = moved.domain(ParamDir::V);
        double worstAngle = 0, worstCurvature = 0;
        for (double f : {0.15, 0.35, 0.62, 0.85}) { // off the knot at 0.5
            const double v = v0 + f * (v1 - v0);
            const test_support::JoinMeasure m = test_support::measureJoin(moved, 0, v, lower, 1);
            ASSERT_LT(m.gap, 1e-12);
            worstAngle = std::max(worstAngle, m.angle);
            worstCurvature = std::max(worstCurvature, m.curvature);
        }
        EXPECT_LT(worstAngle, 1e-6) << "G" << level << ": the tangent planes meet at an angle";
        if (level == 2)
            EXPECT_LT(worstCurvature, 1e-4) << "G2: the normal curvatures jump";
        else // G1 alone leaves the disturbed curvature: the check sees the jump
            EXPECT_GT(worstCurvature, 1e-2) << "G1: this patch's curvature should still jump";
    }
}

TEST(MatchEdge, WorksAcrossDifferentKnotsDegreesAndDirections) {
    const auto [lower, upper] = modeling::split(smoothPatch(), ParamDir::U, 0.6);
    // The upper half swapped and reversed, its knots refined, and given a crease.
    BSplineSurface other = modeling::refined(modeling::swapped(modeling::reversed(upper, ParamDir::V)), 2, 1);
    core::SurfaceData d = other.data();
    const int nu = other.count(ParamDir::U);
    for (int i = 0; i < nu; ++i)
        d.points[size_t(i + nu)].z += 0.25; // row v = 1: the crease
    other = BSplineSurface(d);
    const auto before = analyze({other, lower});
    ASSERT_EQ(before.size(), 1u);
    const modeling::MatchedEdge m = modeling::matchEdge(other, before[0].edgeA, lower, before[0].edgeB, 2);
    EXPECT_EQ(m.measured.continuity, 2);
    EXPECT_EQ(m.surface.domain(ParamDir::U), other.domain(ParamDir::U)); // trims would stay valid
    EXPECT_EQ(m.surface.domain(ParamDir::V), other.domain(ParamDir::V));
    // Judged from outside: positions, tangent planes and normal curvatures by the test's own
    // finite differences, the other patch's edge point found by search (the edges run
    // differently), away from the knots.
    const int edge = before[0].edgeA;
    const auto [w0, w1] = m.surface.domain(edge < 2 ? ParamDir::V : ParamDir::U);
    for (double f : {0.13, 0.41, 0.77}) {
        const test_support::JoinMeasure j =
            test_support::measureJoin(m.surface, edge, w0 + f * (w1 - w0), lower, before[0].edgeB);
        EXPECT_LT(j.gap, 1e-9);
        EXPECT_LT(j.angle, 1e-6);
        EXPECT_LT(j.curvature, 1e-4);
    }
}

// The pairs come from a sweep over the edges' boxes: on a shuffled grid of tiles (one saddle
// cut along its knots, so neighbours join G2) it finds exactly the edges tiles share, each
// once, listed in the order of the surfaces; a stop asked for gives nothing.
TEST(Continuity, FindsEveryEdgeAShuffledGridSharesOnceAndStopsWhenAsked) {
    const int columns = 7, rows = 5;
    std::vector<BSplineSurface> tiles;
    std::vector<std::pair<int, int>> cell;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) {
            core::SurfaceData d;
            d.degree[0] = d.degree[1] = 2;
            d.count[0] = d.count[1] = 3;
            d.knots[0] = d.knots[1] = core::clampedUniformKnots(2, 3);
            for (int b = 0; b < 3; ++b)
                for (int a = 0; a < 3; ++a) {
                    const double x = i + 0.5 * a, y = j + 0.5 * b;
                    // A saddle z = 0.1 x y: bilinear, so these control points are its Bezier net
                    d.points.push_back({x, y, 0.1 * x * y + 0.05 * x});
                }
            tiles.emplace_back(d);
            cell.emplace_back(i, j);
        }
    std::mt19937 rng(5);
    std::vector<size_t> order(tiles.size());
    for (size_t k = 0; k < order.size(); ++k)
        order[k] = k;
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<BSplineSurface> shuffled;
    std::vector<std::pair<int, int>> at;
    for (size_t k : order) {
        shuffled.push_back(tiles[k]);
        at.push_back(cell[k]);
    }
    const auto edges = analyze(shuffled);
    ASSERT_EQ(int(edges.size()), (columns - 1) * rows + columns * (rows - 1));
    for (size_t k = 0; k < edges.size(); ++k) {
        const auto& e = edges[k];
        EXPECT_LT(e.a, e.b);
        const int di = std::abs(at[e.a].first - at[e.b].first);
        const int dj = std::abs(at[e.a].second - at[e.b].second);
        EXPECT_EQ(di + dj, 1) << "tiles " << e.a << " and " << e.b << " are not neighbours";
        EXPECT_EQ(e.continuity, 2); // one quadratic sheet: G2 everywhere
        if (k > 0) { // in the order of the surfaces
            const auto& p = edges[k - 1];
            EXPECT_TRUE(std::tie(p.a, p.edgeA, p.b, p.edgeB) < std::tie(e.a, e.edgeA, e.b, e.edgeB));
        }
    }
    std::vector<const BSplineSurface*> pointers;
    for (const auto& s : shuffled)
        pointers.push_back(&s);
    const std::atomic<bool> stop{true};
    EXPECT_TRUE(core::analyzeContinuity(pointers, {}, 33, &stop).empty());
}
