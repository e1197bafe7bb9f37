// Second derivatives: the two evaluators against each other on random patches of every degree
// pair (rational, unclamped and repeated knots among them), each against central differences
// of the first derivatives; curvature of a constructed paraboloid against its formula.
#include "TestSurfaces.h"

#include "patchwork/core/Curvature.h"

#include <gtest/gtest.h>

using namespace core;
using namespace testing_support;

namespace {

double magnitude(const SurfaceDerivatives& d) {
    return std::max({1.0, glm::length(d.duu), glm::length(d.duv), glm::length(d.dvv)});
}

} // namespace

TEST(SecondDerivatives, BothEvaluatorsAgreeAndMatchTheFirstDerivatives) {
    std::mt19937 rng(41);
    int checked = 0;
    for (int du = 1; du <= 7; ++du)
        for (int dv = 1; dv <= 7; ++dv)
            for (int variant = 0; variant < 4; ++variant) {
                const BSplineSurface s = randomSurface(rng, du, dv, {variant % 2 == 1, variant != 2, variant == 3});
                for (int n = 0; n < 6; ++n) {
                    const auto [u, v] = randomParameters(rng, s);
                    const SurfaceDerivatives a = evaluateDerivativesBasis(s, u, v);
                    const SurfaceDerivatives b = evaluateDerivativesDeBoor(s, u, v);
                    const double m = magnitude(a);
                    EXPECT_LT(glm::length(a.duu - b.duu), 1e-10 * m) << du << "x" << dv << " v" << variant;
                    EXPECT_LT(glm::length(a.duv - b.duv), 1e-10 * m) << du << "x" << dv << " v" << variant;
                    EXPECT_LT(glm::length(a.dvv - b.dvv), 1e-10 * m) << du << "x" << dv << " v" << variant;
                    // The values and first partials are the first evaluator's.
                    const SurfacePoint p = evaluateDeBoor(s, u, v);
                    const double scale = netScale(s) + glm::length(p.du) + glm::length(p.dv);
                    EXPECT_LT(glm::length(a.position - p.position), 1e-12 * scale);
                    EXPECT_LT(glm::length(b.du - p.du) + glm::length(b.dv - p.dv), 1e-10 * scale);
                    // Central differences of the first derivatives, inside the span (a knot
                    // between the samples makes a second derivative jump).
                    const auto [u0, u1] = s.domain(ParamDir::U);
                    const auto [v0, v1] = s.domain(ParamDir::V);
                    const double hu = 1e-5 * (u1 - u0), hv = 1e-5 * (v1 - v0);
                    const auto spanU = findSpan(s.knots(ParamDir::U), du, s.count(ParamDir::U), u);
                    const auto spanV = findSpan(s.knots(ParamDir::V), dv, s.count(ParamDir::V), v);
                    const bool insideU = spanU == findSpan(s.knots(ParamDir::U), du, s.count(ParamDir::U), u - hu) &&
                                         spanU == findSpan(s.knots(ParamDir::U), du, s.count(ParamDir::U), u + hu);
                    const bool insideV = spanV == findSpan(s.knots(ParamDir::V), dv, s.count(ParamDir::V), v - hv) &&
                                         spanV == findSpan(s.knots(ParamDir::V), dv, s.count(ParamDir::V), v + hv);
                    if (!insideU || !insideV)
                        continue;
                    const SurfacePoint pu = evaluateDeBoor(s, u + hu, v), mu = evaluateDeBoor(s, u - hu, v);
                    const SurfacePoint pv = evaluateDeBoor(s, u, v + hv), mv = evaluateDeBoor(s, u, v - hv);
                    EXPECT_LT(glm::length((pu.du - mu.du) / (2 * hu) - a.duu), 1e-5 * m);
                    EXPECT_LT(glm::length((pv.dv - mv.dv) / (2 * hv) - a.dvv), 1e-5 * m);
                    EXPECT_LT(glm::length((pv.du - mv.du) / (2 * hv) - a.duv), 1e-5 * m);
                    ++checked;
                }
            }
    EXPECT_GT(checked, 600);
}

TEST(Curvature, OfAParaboloidIsItsFormula) {
    // z = (x^2 + y^2) / 2 over [-1, 1]^2 as a biquadratic Bezier patch (exact: z is quadratic).
    SurfaceData d;
    d.degree[0] = d.degree[1] = 2;
    d.count[0] = d.count[1] = 3;
    d.knots[0] = d.knots[1] = {0, 0, 0, 1, 1, 1};
    const double xs[3] = {-1, 0, 1}, zs[3] = {0.5, -0.5, 0.5}; // the quadratic's Bezier ordinates
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
            d.points.push_back({xs[i], xs[j], zs[i] + zs[j]});
    const BSplineSurface s(d);
    for (double u : {0.1, 0.5, 0.8})
        for (double v : {0.2, 0.5, 0.9}) {
            const double x = 2 * u - 1, y = 2 * v - 1, w = 1 + x * x + y * y;
            const Curvature c = curvature(evaluateDerivativesDeBoor(s, u, v));
            // Monge patch z = f(x, y): K = (fxx fyy - fxy^2) / w^2, H = ((1 + fy^2) fxx + (1 + fx^2) fyy) / (2 w^1.5)
            EXPECT_NEAR(c.gaussian, 1 / (w * w), 1e-12);
            EXPECT_NEAR(c.mean, (2 + x * x + y * y) / (2 * std::pow(w, 1.5)), 1e-12);
            EXPECT_NEAR(c.maximum * c.minimum, c.gaussian, 1e-12);
            EXPECT_GT(c.normal.z, 0); // Su x Sv points up, towards which the bowl bends: H > 0
        }
}
