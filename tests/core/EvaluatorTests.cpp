// Both evaluators against independent truths: partition of unity, corner interpolation,
// finite differences, each other, and the Bernstein formula.
#include "TestSurfaces.h"

#include "patchwork/core/Evaluator.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace core;
using namespace testing_support;

namespace {

constexpr EvaluatorKind kBoth[] = {EvaluatorKind::DeBoor, EvaluatorKind::Basis};

struct Case {
    int du, dv;
    RandomSurfaceOptions options;
};

// Every degree the evaluators unroll, and high ones (the run-time path) up to the maximum.
std::vector<int> testedDegrees() {
    std::vector<int> d;
    for (int p = 1; p <= kMaxUnrolledDegree; ++p)
        d.push_back(p);
    for (int p : {kMaxUnrolledDegree + 1, 9, 12, 17, kMaxDegree})
        d.push_back(p);
    return d;
}

std::vector<Case> allCases() {
    std::vector<Case> cases;
    for (int du : testedDegrees())
        for (int dv : testedDegrees())
            for (int variant = 0; variant < 4; ++variant)
                cases.push_back({du, dv, {variant & 1 ? true : false, variant < 2, variant == 3}});
    return cases;
}

} // namespace

TEST(Evaluators, AgreeOnRandomSurfacesOfEveryDegree) {
    std::mt19937 rng(1);
    double worst = 0;
    for (const Case& c : allCases()) {
        const BSplineSurface s = randomSurface(rng, c.du, c.dv, c.options);
        for (int k = 0; k < 40; ++k) {
            const auto [u, v] = randomParameters(rng, s);
            const SurfacePoint a = evaluateDeBoor(s, u, v);
            const SurfacePoint b = evaluateBasis(s, u, v);
            const double scale = netScale(s);
            const double derivScale = std::max({glm::length(a.du), glm::length(a.dv), scale});
            const double e =
                std::max({distance(a.position, b.position) / scale,
                          distance(a.du, b.du) / derivScale, distance(a.dv, b.dv) / derivScale});
            worst = std::max(worst, e);
            ASSERT_LT(e, 1e-12) << "degree " << c.du << "x" << c.dv << " rational "
                                << c.options.rational << " at (" << u << ", " << v << ")";
        }
    }
    RecordProperty("worst_relative_difference", std::to_string(worst));
}

TEST(Evaluators, AgreeAtSpanBoundariesAndDomainEnds) {
    std::mt19937 rng(2);
    for (const Case& c : allCases()) {
        const BSplineSurface s = randomSurface(rng, c.du, c.dv, c.options);
        const auto& ku = s.knots(ParamDir::U);
        const auto& kv = s.knots(ParamDir::V);
        const auto [u0, u1] = s.domain(ParamDir::U);
        const auto [v0, v1] = s.domain(ParamDir::V);
        for (double u : ku)
            for (double v : kv) {
                if (u < u0 || u > u1 || v < v0 || v > v1)
                    continue;
                const SurfacePoint a = evaluateDeBoor(s, u, v);
                const SurfacePoint b = evaluateBasis(s, u, v);
                const double scale = netScale(s);
                const double ds = std::max({glm::length(a.du), glm::length(a.dv), scale});
                ASSERT_LT(distance(a.position, b.position), 1e-12 * scale);
                ASSERT_LT(distance(a.du, b.du), 1e-12 * ds);
                ASSERT_LT(distance(a.dv, b.dv), 1e-12 * ds);
            }
    }
}

TEST(Evaluators, PartitionOfUnity) {
    // With every control point at c, the surface is c and both partials vanish, for any knots
    // and weights: sum of the (rational) basis functions is one, their derivatives sum to zero.
    std::mt19937 rng(3);
    const glm::dvec3 c(1.25, -0.5, 3.0);
    for (const Case& k : allCases()) {
        BSplineSurface s = randomSurface(rng, k.du, k.dv, k.options);
        for (int j = 0; j < s.count(ParamDir::V); ++j)
            for (int i = 0; i < s.count(ParamDir::U); ++i)
                s.setPoint(i, j, c);
        for (EvaluatorKind kind : kBoth)
            for (int n = 0; n < 10; ++n) {
                const auto [u, v] = randomParameters(rng, s);
                const SurfacePoint p = evaluate(kind, s, u, v);
                ASSERT_LT(distance(p.position, c), 1e-13 * 4);
                ASSERT_LT(glm::length(p.du), 1e-11);
                ASSERT_LT(glm::length(p.dv), 1e-11);
            }
    }
}

TEST(Evaluators, ClampedCornersInterpolateCornerPoints) {
    std::mt19937 rng(4);
    for (const Case& k : allCases()) {
        if (!k.options.clampedKnots)
            continue;
        const BSplineSurface s = randomSurface(rng, k.du, k.dv, k.options);
        const auto [u0, u1] = s.domain(ParamDir::U);
        const auto [v0, v1] = s.domain(ParamDir::V);
        const int nu = s.count(ParamDir::U) - 1, nv = s.count(ParamDir::V) - 1;
        // Rounding of the end weights grows with the number of de Boor levels.
        const double tolerance = 1e-13 * std::max(1.0, (k.du + k.dv) / 8.0);
        for (EvaluatorKind kind : kBoth) {
            EXPECT_LT(distance(evaluate(kind, s, u0, v0).position, s.point(0, 0)), tolerance);
            EXPECT_LT(distance(evaluate(kind, s, u1, v0).position, s.point(nu, 0)), tolerance);
            EXPECT_LT(distance(evaluate(kind, s, u0, v1).position, s.point(0, nv)), tolerance);
            EXPECT_LT(distance(evaluate(kind, s, u1, v1).position, s.point(nu, nv)), tolerance);
        }
    }
}

TEST(Evaluators, PartialsMatchCentralFiniteDifferences) {
    std::mt19937 rng(5);
    for (const Case& k : allCases()) {
        const BSplineSurface s = randomSurface(rng, k.du, k.dv, k.options);
        const auto& ku = s.knots(ParamDir::U);
        const auto& kv = s.knots(ParamDir::V);
        for (EvaluatorKind kind : kBoth)
            for (int n = 0; n < 10; ++n) {
                auto [u, v] = randomParameters(rng, s);
                // Stay inside one span so the finite difference sees a polynomial piece.
                const int su = findSpan(ku, s.degree(ParamDir::U), s.count(ParamDir::U), u);
                const int sv = findSpan(kv, s.degree(ParamDir::V), s.count(ParamDir::V), v);
                const double hu = 1e-5 * (ku[su + 1] - ku[su]);
                const double hv = 1e-5 * (kv[sv + 1] - kv[sv]);
                u = std::clamp(u, ku[su] + 2 * hu, ku[su + 1] - 2 * hu);
                v = std::clamp(v, kv[sv] + 2 * hv, kv[sv + 1] - 2 * hv);
                const SurfacePoint p = evaluate(kind, s, u, v);
                const glm::dvec3 fdU = (evaluate(kind, s, u + hu, v).position -
                                        evaluate(kind, s, u - hu, v).position) /
                                       (2 * hu);
                const glm::dvec3 fdV = (evaluate(kind, s, u, v + hv).position -
                                        evaluate(kind, s, u, v - hv).position) /
                                       (2 * hv);
                const double scale = std::max({glm::length(p.du), glm::length(p.dv), 1.0});
                ASSERT_LT(distance(fdU, p.du), 1e-5 * scale)
                    << "degree " << k.du << "x" << k.dv << " " << toString(kind);
                ASSERT_LT(distance(fdV, p.dv), 1e-5 * scale)
                    << "degree " << k.du << "x" << k.dv << " " << toString(kind);
            }
    }
}

TEST(Evaluators, BezierPatchEqualsBernsteinFormula) {
    std::mt19937 rng(6);
    auto bernstein = [](int n, int i, double t) {
        double c = 1;
        for (int k = 1; k <= i; ++k)
            c = c * (n - i + k) / k;
        return c * std::pow(t, i) * std::pow(1 - t, n - i);
    };
    for (int du = 1; du <= kMaxDegree; ++du)
        for (int dv = 1; dv <= kMaxDegree; ++dv) {
            SurfaceData d;
            d.degree[0] = du;
            d.degree[1] = dv;
            d.count[0] = du + 1;
            d.count[1] = dv + 1;
            d.knots[0] = clampedUniformKnots(du, du + 1);
            d.knots[1] = clampedUniformKnots(dv, dv + 1);
            std::uniform_real_distribution<double> c(-1, 1);
            for (int n = 0; n < d.count[0] * d.count[1]; ++n)
                d.points.push_back({c(rng), c(rng), c(rng)});
            const BSplineSurface s(d);
            for (int n = 0; n < 20; ++n) {
                const auto [u, v] = randomParameters(rng, s);
                glm::dvec3 expected(0.0);
                for (int j = 0; j <= dv; ++j)
                    for (int i = 0; i <= du; ++i)
                        expected += bernstein(du, i, u) * bernstein(dv, j, v) * s.point(i, j);
                for (EvaluatorKind kind : kBoth)
                    ASSERT_LT(distance(evaluate(kind, s, u, v).position, expected), 1e-13)
                        << du << "x" << dv << " " << toString(kind);
            }
        }
}

TEST(Evaluators, RationalSphereLiesOnTheSphere) {
    // The rational biquadratic sphere: every point at distance 1 from the origin (exactness of
    // the homogeneous arithmetic), and the partials are tangent (orthogonal to the radius).
    const double s2 = std::sqrt(0.5);
    const double circle[9][3] = {{1, 0, 1},    {1, 1, s2}, {0, 1, 1},   {-1, 1, s2}, {-1, 0, 1},
                                 {-1, -1, s2}, {0, -1, 1}, {1, -1, s2}, {1, 0, 1}};
    const double semi[5][3] = {{0, -1, 1}, {1, -1, s2}, {1, 0, 1}, {1, 1, s2}, {0, 1, 1}};
    SurfaceData d;
    d.degree[0] = d.degree[1] = 2;
    d.count[0] = 9;
    d.count[1] = 5;
    d.knots[0] = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    d.knots[1] = {0, 0, 0, 0.5, 0.5, 1, 1, 1};
    for (const auto& m : semi)
        for (const auto& c : circle) {
            d.points.push_back({m[0] * c[0], m[0] * c[1], m[1]});
            d.weights.push_back(m[2] * c[2]);
        }
    const BSplineSurface sphere(d);
    std::mt19937 rng(7);
    for (EvaluatorKind kind : kBoth)
        for (int n = 0; n < 2000; ++n) {
            const auto [u, v] = randomParameters(rng, sphere);
            const SurfacePoint p = evaluate(kind, sphere, u, v);
            ASSERT_NEAR(glm::length(p.position), 1.0, 1e-14);
            ASSERT_NEAR(glm::dot(p.du, p.position), 0.0, 1e-12);
            ASSERT_NEAR(glm::dot(p.dv, p.position), 0.0, 1e-12);
        }
}

TEST(Evaluators, UnitNormalIsDefinedAtPoles) {
    // A patch whose whole v = 0 edge collapses to one point: Su vanishes there.
    SurfaceData d;
    d.degree[0] = d.degree[1] = 2;
    d.count[0] = d.count[1] = 3;
    d.knots[0] = d.knots[1] = clampedUniformKnots(2, 3);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
            d.points.push_back(j == 0 ? glm::dvec3(0, 0, 1) : glm::dvec3(i - 1.0, j, 1 - 0.3 * j));
    const BSplineSurface s(d);
    for (EvaluatorKind kind : kBoth)
        for (double u : {0.0, 0.3, 1.0}) {
            const SurfacePoint p = evaluate(kind, s, u, 0.0);
            EXPECT_LT(glm::length(p.du), 1e-12); // it really is degenerate
            const glm::dvec3 n = unitNormal(kind, s, u, 0.0, p);
            EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
            EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
            // ...and it agrees with the normal just inside the patch.
            const SurfacePoint q = evaluate(kind, s, u, 1e-3);
            EXPECT_GT(glm::dot(n, glm::normalize(glm::cross(q.du, q.dv))), 0.99);
        }
}

TEST(Evaluators, NamesRoundTrip) {
    for (EvaluatorKind kind : kBoth)
        EXPECT_EQ(evaluatorFromString(toString(kind)), kind);
    EXPECT_FALSE(evaluatorFromString("fast").has_value());
}
