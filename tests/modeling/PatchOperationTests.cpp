// Patch operations against the surface they must keep: reversed and swapped patches are the
// original at mirrored parameters, split halves and refined patches the original at every
// sample, split then join gives back the original knots and points, a rebuild's reported
// deviation bounds a dense sampling; joins of edges that do not meet are refused.
#include "patchwork/modeling/PatchOperations.h"
#include "patchwork/modeling/Primitives.h"

#include "patchwork/core/Evaluator.h"
#include "patchwork/core/KnotVector.h"
#include "patchwork/core/SurfaceEdits.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <random>

using core::BSplineSurface;
using core::ParamDir;

namespace {

// A random polynomial (or rational) patch with interior knots of assorted multiplicity.
BSplineSurface randomPatch(std::mt19937& rng, int pu, int pv, int nu, int nv, bool rational) {
    std::uniform_real_distribution<double> x(-1, 1), w(0.5, 2);
    core::SurfaceData d;
    d.degree[0] = pu, d.degree[1] = pv;
    d.count[0] = nu, d.count[1] = nv;
    d.knots[0] = core::clampedUniformKnots(pu, nu);
    d.knots[1] = core::clampedUniformKnots(pv, nv);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            d.points.push_back({i + 0.3 * x(rng), j + 0.3 * x(rng), x(rng)});
            if (rational)
                d.weights.push_back(w(rng));
        }
    return BSplineSurface(std::move(d));
}

glm::dvec3 at(const BSplineSurface& s, double u, double v) {
    return core::evaluateDeBoor(s, u, v).position;
}

// Max distance between f(u, v) and g's point at map(u, v) over a 23 x 19 grid of f's domain.
template <class Map>
double gap(const BSplineSurface& f, const BSplineSurface& g, Map map) {
    const auto [u0, u1] = f.domain(ParamDir::U);
    const auto [v0, v1] = f.domain(ParamDir::V);
    double worst = 0;
    for (int i = 0; i <= 22; ++i)
        for (int j = 0; j <= 18; ++j) {
            const double u = u0 + (u1 - u0) * i / 22, v = v0 + (v1 - v0) * j / 18;
            const auto [gu, gv] = map(u, v);
            worst = std::max(worst, glm::length(at(f, u, v) - at(g, gu, gv)));
        }
    return worst;
}

double maxPointDistance(const BSplineSurface& a, const BSplineSurface& b) {
    double worst = 0;
    for (size_t k = 0; k < a.points().size(); ++k)
        worst = std::max(worst, glm::length(a.points()[k] - b.points()[k]));
    return worst;
}

} // namespace

TEST(PatchOperations, ReversedAndSwappedAreTheSurfaceAtMirroredParameters) {
    std::mt19937 rng(7);
    for (bool rational : {false, true}) {
        const BSplineSurface s = randomPatch(rng, 3, 2, 6, 5, rational);
        const BSplineSurface ru = modeling::reversed(s, ParamDir::U);
        const BSplineSurface rv = modeling::reversed(s, ParamDir::V);
        const BSplineSurface sw = modeling::swapped(s);
        EXPECT_LT(gap(ru, s, [](double u, double v) { return std::pair(1 - u, v); }), 1e-13);
        EXPECT_LT(gap(rv, s, [](double u, double v) { return std::pair(u, 1 - v); }), 1e-13);
        EXPECT_LT(gap(sw, s, [](double u, double v) { return std::pair(v, u); }), 1e-13);
        EXPECT_EQ(modeling::reversed(ru, ParamDir::U).points(), s.points()); // an involution
        EXPECT_EQ(modeling::swapped(sw), s);                                  // bit for bit
        // The normal flips.
        const auto p = core::evaluateDeBoor(s, 0.3, 0.6), q = core::evaluateDeBoor(sw, 0.6, 0.3);
        EXPECT_LT(glm::dot(glm::cross(p.du, p.dv), glm::cross(q.du, q.dv)), 0);
    }
}

TEST(PatchOperations, TrimsFollowReverseAndSwapAndKeepTheirOrientation) {
    const core::TrimLoop hole{core::TrimLoop::Kind::Hole,
                              {core::trimCircle({0.3, 0.6}, 0.1, true)}};
    auto signedArea = [](const core::TrimLoop& loop) {
        const auto poly = core::trimLoopPolygon(loop, 16);
        double a = 0;
        for (size_t k = 0; k < poly.size(); ++k) {
            const glm::dvec2 p = poly[k], q = poly[(k + 1) % poly.size()];
            a += p.x * q.y - q.x * p.y;
        }
        return 0.5 * a;
    };
    const auto ru = modeling::reversedTrims({hole}, ParamDir::U, {0.0, 1.0});
    const auto sw = modeling::swappedTrims({hole});
    EXPECT_NEAR(glm::length(ru[0].curves[0].evaluate(0.37) - glm::dvec2(0.7, 0.6)), 0.1, 1e-12);
    EXPECT_NEAR(glm::length(sw[0].curves[0].evaluate(0.37) - glm::dvec2(0.6, 0.3)), 0.1, 1e-12);
    EXPECT_LT(signedArea(hole), 0); // a hole runs clockwise ...
    EXPECT_LT(signedArea(ru[0]), 0); // ... and still does
    EXPECT_LT(signedArea(sw[0]), 0);
    EXPECT_NEAR(signedArea(ru[0]), signedArea(hole), 1e-12);
}

TEST(PatchOperations, SplitThenJoinGivesBackTheOriginalKnotsAndPoints) {
    std::mt19937 rng(11);
    for (bool rational : {false, true})
        for (ParamDir dir : {ParamDir::U, ParamDir::V})
            for (double t : {0.37, 0.5}) { // inside a span, and on an existing knot
                const BSplineSurface s = randomPatch(rng, 3, 2, 7, 6, rational);
                const auto [lower, upper] = modeling::split(s, dir, t);
                EXPECT_EQ(lower.domain(dir).second, t);
                EXPECT_EQ(upper.domain(dir).first, t);
                auto same = [](double u, double v) { return std::pair(u, v); };
                EXPECT_LT(gap(lower, s, same), 1e-13);
                EXPECT_LT(gap(upper, s, same), 1e-13);
                const BSplineSurface joined = modeling::join(lower, upper, dir);
                EXPECT_EQ(joined.knots(ParamDir::U), s.knots(ParamDir::U));
                EXPECT_EQ(joined.knots(ParamDir::V), s.knots(ParamDir::V));
                ASSERT_EQ(joined.points().size(), s.points().size());
                EXPECT_LT(maxPointDistance(joined, s), 1e-12);
                // Found by itself, even with the upper half turned around.
                const BSplineSurface turned =
                    modeling::swapped(modeling::reversed(upper, ParamDir::V));
                const BSplineSurface any = modeling::joinAnyEdge(lower, turned);
                ASSERT_EQ(any.knots(dir).size(), s.knots(dir).size());
                for (size_t k = 0; k < s.knots(dir).size(); ++k) // mirrored twice: rounding
                    EXPECT_NEAR(any.knots(dir)[k], s.knots(dir)[k], 1e-15);
                EXPECT_LT(maxPointDistance(any, s), 1e-12);
            }
}

TEST(PatchOperations, JoinRefusesEdgesThatDoNotMeet) {
    std::mt19937 rng(3);
    const BSplineSurface s = randomPatch(rng, 2, 2, 4, 4, false);
    auto [lower, upper] = modeling::split(s, ParamDir::U, 0.5);
    core::SurfaceData d = upper.data();
    for (glm::dvec3& p : d.points)
        p.z += 0.01;
    try {
        (void)modeling::join(lower, BSplineSurface(d), ParamDir::U);
        FAIL() << "joined edges 0.01 apart";
    } catch (const core::Error& e) {
        EXPECT_NE(std::string(e.what()).find("do not meet"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)modeling::joinAnyEdge(lower, BSplineSurface(d)), core::Error);
    EXPECT_THROW((void)modeling::split(s, ParamDir::U, 1.0), core::Error); // on the edge
}

TEST(PatchOperations, JoinMakesDifferentKnotsAndDegreesAcrossTheEdgeCompatible) {
    // Two halves of one surface, one with an extra knot and a raised degree across the edge.
    std::mt19937 rng(5);
    const BSplineSurface s = randomPatch(rng, 2, 2, 5, 4, false);
    auto [lower, upper] = modeling::split(s, ParamDir::U, 0.4);
    upper = core::elevateDegree(core::insertKnot(upper, ParamDir::V, 0.3), ParamDir::V);
    const BSplineSurface joined = modeling::join(lower, upper, ParamDir::U);
    EXPECT_LT(gap(s, joined, [](double u, double v) { return std::pair(u, v); }), 1e-12);
}

TEST(PatchOperations, RefineKeepsTheSurfaceAndDividesEverySpan) {
    std::mt19937 rng(9);
    const BSplineSurface s = randomPatch(rng, 3, 3, 6, 5, true);
    const BSplineSurface r = modeling::refined(s, 3, 2);
    EXPECT_EQ(r.count(ParamDir::U), 6 + 2 * 3); // 3 spans, 2 new knots each
    EXPECT_EQ(r.count(ParamDir::V), 5 + 1 * 2);
    EXPECT_LT(gap(r, s, [](double u, double v) { return std::pair(u, v); }), 1e-13);
}

TEST(PatchOperations, RebuildsReportedDeviationBoundsADenseSampling) {
    std::mt19937 rng(13);
    const BSplineSurface s = randomPatch(rng, 5, 4, 9, 7, false);
    for (auto [p, n] : {std::pair(3, 6), std::pair(3, 10), std::pair(2, 5)}) {
        const modeling::Rebuilt r = modeling::rebuild(s, p, p, n, n);
        EXPECT_TRUE(r.bounded);
        EXPECT_EQ(r.surface.degree(ParamDir::U), p);
        EXPECT_EQ(r.surface.count(ParamDir::V), n);
        double sampled = 0;
        for (int i = 0; i <= 200; ++i)
            for (int j = 0; j <= 200; ++j)
                sampled = std::max(sampled, glm::length(at(s, i / 200.0, j / 200.0) -
                                                        at(r.surface, i / 200.0, j / 200.0)));
        EXPECT_GE(r.maxDeviation, sampled);
        EXPECT_LE(r.maxDeviation, 1.5 * sampled + 1e-12); // and not far above it
        EXPECT_GT(sampled, 1e-6);                         // a real approximation
    }
    // A surface the new space contains comes back exactly.
    const BSplineSurface cubic = randomPatch(rng, 3, 3, 4, 4, false);
    EXPECT_LT(modeling::rebuild(cubic, 3, 3, 4, 4).maxDeviation, 1e-12);
    EXPECT_LT(modeling::rebuild(cubic, 4, 3, 7, 5).maxDeviation, 1e-12);
    // A rational original: measured on a dense grid, and said so.
    const modeling::Rebuilt sphere = modeling::rebuild(modeling::sphere({0, 0, 0}, 1), 3, 3, 12, 8);
    EXPECT_FALSE(sphere.bounded);
    EXPECT_LT(sphere.maxDeviation, 2e-2);
    EXPECT_THROW((void)modeling::rebuild(s, 3, 3, 3, 6), core::Error); // 3 points, degree 3
}
