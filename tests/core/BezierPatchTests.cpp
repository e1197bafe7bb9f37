// Bezier pieces against the de Boor evaluator on random surfaces (clamped and not, repeated
// knots, rational), de Casteljau halves against the whole, partials against finite differences.
#include "TestSurfaces.h"

#include "patchwork/core/BezierPatch.h"
#include "patchwork/core/KnotVector.h"

#include <gtest/gtest.h>

namespace {

using core::ParamDir;
using namespace testing_support;

// Which piece holds (u, v), and its local parameters.
const core::BezierPatch& pieceAt(const std::vector<core::BezierPatch>& pieces, double u, double v,
                                 double& s, double& t) {
    for (const auto& p : pieces)
        if (u >= p.u0 && u <= p.u1 && v >= p.v0 && v <= p.v1) {
            s = (u - p.u0) / (p.u1 - p.u0);
            t = (v - p.v0) / (p.v1 - p.v0);
            return p;
        }
    throw std::logic_error("no piece holds the point");
}

TEST(BezierPatches, AgreeWithDeBoorEverywhereOnRandomSurfaces) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 120; ++trial) {
        const int du = 1 + int(rng() % 5), dv = 1 + int(rng() % 5);
        RandomSurfaceOptions options;
        options.clampedKnots = trial % 3 != 0;
        options.repeatedInteriorKnots = trial % 2 == 0;
        options.rational = trial % 4 == 1;
        const core::BSplineSurface s = randomSurface(rng, du, dv, options);
        const auto pieces = core::bezierPatches(s);
        // One piece per non-empty span pair, tiling the domain.
        size_t spans[2] = {0, 0};
        for (ParamDir dir : {ParamDir::U, ParamDir::V}) {
            const auto [lo, hi] = s.domain(dir);
            spans[int(dir)] = 1;
            for (const auto& run : core::knotRuns(s.knots(dir)))
                spans[int(dir)] += run.value > lo && run.value < hi;
        }
        ASSERT_EQ(pieces.size(), spans[0] * spans[1]);
        for (const auto& p : pieces) {
            ASSERT_EQ(p.points.size(), size_t((du + 1) * (dv + 1)));
            ASSERT_EQ(p.weights.size(), s.isRational() ? p.points.size() : 0u);
        }
        const double scale = netScale(s);
        for (int k = 0; k < 40; ++k) {
            const auto [u, v] = randomParameters(rng, s);
            double ls, lt;
            const core::BezierPatch& p = pieceAt(pieces, u, v, ls, lt);
            const core::SurfacePoint a = core::evaluateDeBoor(s, u, v);
            core::SurfacePoint b = core::evaluateBezier(p.view(), ls, lt);
            b.du /= p.u1 - p.u0;
            b.dv /= p.v1 - p.v0;
            ASSERT_LT(distance(a.position, b.position), 1e-12 * scale) << "trial " << trial;
            const double derivativeScale = scale * (1 + glm::length(a.du) + glm::length(a.dv));
            ASSERT_LT(distance(a.du, b.du), 1e-10 * derivativeScale) << "trial " << trial;
            ASSERT_LT(distance(a.dv, b.dv), 1e-10 * derivativeScale) << "trial " << trial;
        }
    }
}

TEST(BezierPatches, PartialsMatchFiniteDifferences) {
    std::mt19937 rng(5);
    for (bool rational : {false, true}) {
        RandomSurfaceOptions options;
        options.rational = rational;
        const core::BSplineSurface s = randomSurface(rng, 3, 4, options);
        const auto pieces = core::bezierPatches(s);
        const core::BezierPatch& p = pieces.front();
        const double h = 1e-6;
        for (double st : {0.2, 0.5, 0.9}) {
            const auto c = core::evaluateBezier(p.view(), st, 1 - st);
            const auto su = (core::evaluateBezier(p.view(), st + h, 1 - st).position -
                             core::evaluateBezier(p.view(), st - h, 1 - st).position) /
                            (2 * h);
            const auto sv = (core::evaluateBezier(p.view(), st, 1 - st + h).position -
                             core::evaluateBezier(p.view(), st, 1 - st - h).position) /
                            (2 * h);
            EXPECT_LT(distance(c.du, su), 1e-6 * (1 + glm::length(su)));
            EXPECT_LT(distance(c.dv, sv), 1e-6 * (1 + glm::length(sv)));
        }
    }
}

TEST(BezierPatches, DeCasteljauHalvesAreTheWholeReparametrised) {
    std::mt19937 rng(9);
    for (bool rational : {false, true}) {
        RandomSurfaceOptions options;
        options.rational = rational;
        const core::BSplineSurface s = randomSurface(rng, 3, 2, options);
        const auto pieces = core::bezierPatches(s);
        const core::BezierPatch& p = pieces.front();
        const int n = int(p.points.size());
        std::vector<glm::dvec4> h(n), lower(n), upper(n);
        for (int k = 0; k < n; ++k) {
            const double w = p.weights.empty() ? 1.0 : p.weights[k];
            h[k] = glm::dvec4(p.points[k] * w, w);
        }
        for (bool alongU : {true, false}) {
            const double at = 0.3;
            core::splitBezier(h.data(), p.du, p.dv, alongU, at, lower.data(), upper.data());
            auto view = [&](const std::vector<glm::dvec4>& net, std::vector<glm::dvec3>& pts,
                            std::vector<double>& ws) {
                pts.clear();
                ws.clear();
                for (const auto& q : net) {
                    pts.push_back(glm::dvec3(q) / q.w);
                    ws.push_back(q.w);
                }
                return core::BezierNetView{p.du, p.dv, pts.data(), ws.data()};
            };
            std::vector<glm::dvec3> lp, up;
            std::vector<double> lw, uw;
            const auto lowerView = view(lower, lp, lw), upperView = view(upper, up, uw);
            for (double x : {0.0, 0.25, 0.6, 1.0})
                for (double y : {0.1, 0.7}) {
                    const double whole = at * x; // the lower part maps [0, at]
                    const auto a = core::evaluateBezier(
                        p.view(), alongU ? whole : y, alongU ? y : whole);
                    const auto b = core::evaluateBezier(lowerView, alongU ? x : y, alongU ? y : x);
                    EXPECT_LT(distance(a.position, b.position), 1e-12 * netScale(s));
                    const double high = at + (1 - at) * x; // upper part maps [at, 1]
                    const auto c = core::evaluateBezier(p.view(), alongU ? high : y,
                                                        alongU ? y : high);
                    const auto d = core::evaluateBezier(upperView, alongU ? x : y, alongU ? y : x);
                    EXPECT_LT(distance(c.position, d.position), 1e-12 * netScale(s));
                }
        }
    }
}

} // namespace
