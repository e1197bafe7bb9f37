// Primitives against their analytic surfaces at 1,000 sampled points each (1e-12 of their size),
// normals outward; each surface tool against what it must reproduce exactly: a revolved line is
// the analytic cone, an extrusion C(u) + v d, a loft passes through its sections, a Coons patch
// through its four boundaries; impossible inputs refused with the reason.
#include "patchwork/modeling/Primitives.h"
#include "patchwork/modeling/SurfaceTools.h"

#include "patchwork/core/Curvature.h"
#include "patchwork/core/Evaluator.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

namespace {

const double kPi = glm::pi<double>();

// 1,000 points over the domain (40 x 25), each checked by `check(point, normal)`.
void sample(const core::BSplineSurface& s, const std::function<void(glm::dvec3, glm::dvec3)>& check) {
    const auto [u0, u1] = s.domain(core::ParamDir::U);
    const auto [v0, v1] = s.domain(core::ParamDir::V);
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 25; ++j) {
            const double u = u0 + (u1 - u0) * (i + 0.5) / 40, v = v0 + (v1 - v0) * (j + 0.5) / 25;
            const core::SurfacePoint p = core::evaluate(core::EvaluatorKind::DeBoor, s, u, v);
            check(p.position, glm::cross(p.du, p.dv));
        }
}

// Distance from the axis and coordinate along it.
std::pair<double, double> cylindrical(glm::dvec3 p, glm::dvec3 base, glm::dvec3 axis) {
    const glm::dvec3 a = glm::normalize(axis);
    const double along = glm::dot(p - base, a);
    return {glm::length(p - base - along * a), along};
}

} // namespace

TEST(Primitives, AreTheAnalyticSurfacesWithOutwardNormals) {
    const glm::dvec3 c(1, -2, 3), axis = glm::normalize(glm::dvec3(1, 2, 2));
    sample(modeling::sphere(c, 2.5), [&](glm::dvec3 p, glm::dvec3 n) {
        EXPECT_NEAR(glm::length(p - c), 2.5, 1e-12 * 2.5);
        EXPECT_GT(glm::dot(n, p - c), 0);
    });
    sample(modeling::cylinder(c, axis, 1.5, 4), [&](glm::dvec3 p, glm::dvec3 n) {
        const auto [r, h] = cylindrical(p, c, axis);
        EXPECT_NEAR(r, 1.5, 1e-12 * 4);
        EXPECT_GE(h, -1e-12);
        EXPECT_LE(h, 4 + 1e-12);
        EXPECT_GT(glm::dot(n, p - c - h * axis), 0);
    });
    sample(modeling::cone(c, axis, 2, 0.5, 3), [&](glm::dvec3 p, glm::dvec3 n) {
        const auto [r, h] = cylindrical(p, c, axis);
        EXPECT_NEAR(r, 2 + (0.5 - 2) * h / 3, 1e-12 * 3);
        EXPECT_GT(glm::dot(n, p - c - h * axis), 0);
    });
    sample(modeling::torus(c, axis, 3, 1), [&](glm::dvec3 p, glm::dvec3 n) {
        const auto [rho, h] = cylindrical(p, c, axis);
        EXPECT_NEAR(std::hypot(rho - 3, h), 1.0, 1e-12 * 4);
        const glm::dvec3 radial = glm::normalize(p - c - h * axis);
        EXPECT_GT(glm::dot(n, p - (c + 3.0 * radial)), 0);
    });
    const glm::dvec3 e1(2, 0, 0), e2(0.5, 3, 1);
    sample(modeling::plane(c, e1, e2), [&](glm::dvec3 p, glm::dvec3 n) {
        EXPECT_NEAR(glm::dot(p - c, glm::cross(e1, e2)), 0, 1e-12 * 20);
        EXPECT_GT(glm::dot(n, glm::cross(e1, e2)), 0);
    });
}

TEST(SurfaceTools, ARevolvedLineIsTheAnalyticConeOverItsAngle) {
    const glm::dvec3 o(0.5, 0, -1), axis(0, 0, 2);
    const core::NurbsCurve line = modeling::lineSegment({2.5, 0, -1}, {1.5, 0, 2});
    const double angle = 2.2; // not a multiple of 90 degrees: three arcs of 42 degrees
    const core::BSplineSurface s = modeling::revolve(line, o, axis, angle);
    sample(s, [&](glm::dvec3 p, glm::dvec3) {
        const auto [r, h] = cylindrical(p, o, axis);
        EXPECT_NEAR(r, 2 - h / 3, 1e-12 * 3);
        const double theta = std::atan2(p.y, p.x - 0.5);
        EXPECT_GE(theta, -1e-12);
        EXPECT_LE(theta, angle + 1e-12);
    });
    // The far edge is the line turned by the angle.
    for (int j = 0; j <= 10; ++j) {
        const double v = j / 10.0;
        const glm::dvec3 p = core::evaluate(core::EvaluatorKind::Basis, s, 1.0, v).position;
        const glm::dvec3 q = line.evaluate(v) - o;
        const glm::dvec3 turned(o.x + q.x * std::cos(angle), q.x * std::sin(angle), o.z + q.z);
        EXPECT_NEAR(glm::length(p - turned), 0, 1e-12 * 3);
    }
    EXPECT_THROW(modeling::revolve(line, o, axis, 0), core::Error);
    EXPECT_THROW(modeling::revolve(line, o, glm::dvec3(0), 1), core::Error);
}

TEST(SurfaceTools, ExtrusionIsTheCurveMovedAlongTheVector) {
    const core::NurbsCurve arc = modeling::circleArc({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 2, 0, 3);
    const glm::dvec3 d(0.5, -1, 4);
    const core::BSplineSurface s = modeling::extrude(arc, d);
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 4; ++j) {
            const double u = i / 20.0, v = j / 4.0;
            EXPECT_NEAR(glm::length(core::evaluate(core::EvaluatorKind::DeBoor, s, u, v).position -
                                    (arc.evaluate(u) + v * d)),
                        0, 1e-12 * 4);
        }
}

TEST(SurfaceTools, ALoftPassesThroughItsSectionsExactly) {
    // A hull-like set: a rational circle, a cubic, a line, a quadratic arc, of different knots.
    const std::vector<core::NurbsCurve> sections = {
        modeling::circleArc({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1.0, 0, kPi),
        core::NurbsCurve({3, {0, 0, 0, 0, 0.4, 1, 1, 1, 1}, {{1.2, 0, 1}, {1.3, 0.8, 1}, {0, 1.5, 1.1}, {-0.9, 0.9, 1}, {-1.2, 0, 1}}, {}}),
        modeling::lineSegment({1.5, 0, 2}, {-1.5, 0, 2.2}),
        modeling::circleArc({0, 0, 3}, {1, 0, 0}, {0, 1, 0}, 0.8, 0, kPi),
    };
    const modeling::Loft loft = modeling::loft(sections);
    ASSERT_EQ(loft.sectionV.size(), 4u);
    EXPECT_EQ(loft.surface.degree(core::ParamDir::V), 3);
    for (size_t k = 0; k < sections.size(); ++k) {
        const auto [t0, t1] = sections[k].domain();
        for (int i = 0; i <= 40; ++i) {
            const double u = i / 40.0;
            const glm::dvec3 p = core::evaluate(core::EvaluatorKind::DeBoor, loft.surface, u, loft.sectionV[k]).position;
            EXPECT_NEAR(glm::length(p - sections[k].evaluate(t0 + u * (t1 - t0))), 0, 1e-12 * 4) << k << " " << u;
        }
    }
    // Two sections: the ruled surface, linear across.
    const core::BSplineSurface r = modeling::ruled(sections[0], sections[2]);
    EXPECT_EQ(r.degree(core::ParamDir::V), 1);
    EXPECT_THROW(modeling::loft({sections[0]}), core::Error);
    EXPECT_THROW(modeling::loft({sections[0], sections[0]}), core::Error); // coincide
}

TEST(SurfaceTools, ACoonsPatchReproducesItsFourBoundaries) {
    const core::NurbsCurve bottom({3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, {{0, 0, 0}, {1, -0.5, 0.3}, {2, 0.4, 0}, {3, -0.2, 0.5}, {4, 0, 0}}, {}});
    const core::NurbsCurve top({2, {0, 0, 0, 1, 1, 1}, {{0, 3, 1}, {2, 3.5, 2}, {4, 3, 1}}, {}});
    const core::NurbsCurve left({1, {0, 0, 0.5, 1, 1}, {{0, 0, 0}, {-0.5, 1.5, 0.4}, {0, 3, 1}}, {}});
    const core::NurbsCurve right({3, {0, 0, 0, 0, 1, 1, 1, 1}, {{4, 0, 0}, {4.5, 1, 0.5}, {4.2, 2, 0.2}, {4, 3, 1}}, {}});
    const core::BSplineSurface s = modeling::coons(bottom, top, left, right);
    auto at = [&](double u, double v) { return core::evaluate(core::EvaluatorKind::Basis, s, u, v).position; };
    for (int i = 0; i <= 50; ++i) {
        const double t = i / 50.0;
        EXPECT_NEAR(glm::length(at(t, 0) - bottom.evaluate(t)), 0, 1e-12 * 5);
        EXPECT_NEAR(glm::length(at(t, 1) - top.evaluate(t)), 0, 1e-12 * 5);
        EXPECT_NEAR(glm::length(at(0, t) - left.evaluate(t)), 0, 1e-12 * 5);
        EXPECT_NEAR(glm::length(at(1, t) - right.evaluate(t)), 0, 1e-12 * 5);
    }
    // Boundaries that do not meet, and rational ones, are refused with the reason.
    const core::NurbsCurve shifted({2, {0, 0, 0, 1, 1, 1}, {{0, 3.1, 1}, {2, 3.5, 2}, {4, 3, 1}}, {}});
    try {
        modeling::coons(bottom, shifted, left, right);
        FAIL() << "accepted a gap";
    } catch (const core::Error& e) {
        EXPECT_NE(std::string(e.what()).find("top-left corner"), std::string::npos) << e.what();
    }
    const core::NurbsCurve arc = modeling::circleArc({2, 0, 0}, {-1, 0, 0}, {0, 0, 1}, 2, 0, kPi);
    EXPECT_THROW(modeling::coons(arc, top, left, right), core::Error);
}

TEST(SurfaceTools, SweepAlongALineIsExactAndAlongAnArcConvergesToTheTorus) {
    using modeling::circleArc;
    // A circle along a straight rail: the cylinder, exactly, and a deviation of rounding.
    const auto tube = modeling::sweep(circleArc({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0.5, 0, 2 * kPi),
                                      modeling::lineSegment({0, 0, 0}, {0, 0, 4}));
    EXPECT_LT(tube.maxDeviation, 1e-12);
    sample(tube.surface, [](glm::dvec3 p, glm::dvec3) {
        EXPECT_NEAR(std::hypot(p.x, p.y), 0.5, 1e-12);
        EXPECT_GE(p.z, -1e-12);
        EXPECT_LE(p.z, 4 + 1e-12);
    });
    // Along a quarter circle of radius 5: the ideal is a piece of the torus (5, 0.5); the loft
    // approaches it as sections are added, and never strays further than it says.
    const auto rail = circleArc({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 5, 0, kPi / 2);
    const auto profile = circleArc({5, 0, 0}, {1, 0, 0}, {0, 0, 1}, 0.5, 0, 2 * kPi);
    double previous = 1e9;
    for (int sections : {5, 9, 17, 33}) {
        const auto s = modeling::sweep(profile, rail, sections);
        EXPECT_EQ(s.sections, sections);
        EXPECT_LT(s.maxDeviation, previous);
        previous = s.maxDeviation;
        std::printf("SWEEP %d sections: deviation %.3g\n", sections, s.maxDeviation);
        double worst = 0;
        sample(s.surface, [&](glm::dvec3 p, glm::dvec3) {
            const double ring = std::hypot(p.x, p.y) - 5;
            worst = std::max(worst, std::abs(std::hypot(ring, p.z) - 0.5));
        });
        EXPECT_LE(worst, s.maxDeviation + 1e-12) << sections << " sections";
    }
    EXPECT_LT(previous, 1e-3);
    // The profile keeps its size: the frame turns, it does not shear or scale.
    const auto s = modeling::sweep(profile, rail);
    const auto end = core::evaluate(core::EvaluatorKind::DeBoor, s.surface, 0.25, 1.0).position;
    EXPECT_NEAR(std::hypot(std::hypot(end.x, end.y) - 5, end.z), 0.5, 1e-9);
    EXPECT_NEAR(end.x, 0, 0.51); // at the rail's end, on the y axis
}

TEST(Curvature, OfThePrimitivesIsTheirAnalyticCurvatureFromBothEvaluators) {
    // Sign convention (core/Curvature.h): positive towards Su x Sv, which points out of these
    // primitives, so convex ones have negative H.
    const double r = 1.7, R = 4.0, a = 0.6;
    const glm::dvec3 c(0.5, -1, 2);
    for (core::EvaluatorKind kind : {core::EvaluatorKind::DeBoor, core::EvaluatorKind::Basis}) {
        auto at = [&](const core::BSplineSurface& s, double u, double v) {
            return core::curvature(core::evaluateDerivatives(kind, s, u, v));
        };
        int samples = 0;
        for (double u = 0.03; u < 1; u += 0.0731)
            for (double v = 0.05; v < 1; v += 0.0917, ++samples) {
                const core::Curvature sphere = at(modeling::sphere(c, r), u, v);
                EXPECT_NEAR(sphere.gaussian, 1 / (r * r), 1e-10);
                EXPECT_NEAR(sphere.mean, -1 / r, 1e-10);
                const core::Curvature cylinder = at(modeling::cylinder(c, {0, 0, 1}, r, 3), u, v);
                EXPECT_NEAR(cylinder.gaussian, 0, 1e-10);
                EXPECT_NEAR(cylinder.mean, -1 / (2 * r), 1e-10);
                EXPECT_NEAR(cylinder.minimum, -1 / r, 1e-10);
                const core::Curvature plane = at(modeling::plane(c, {2, 0, 0}, {0, 3, 1}), u, v);
                EXPECT_NEAR(plane.gaussian, 0, 1e-12);
                EXPECT_NEAR(plane.mean, 0, 1e-12);
                // Torus: at tube angle phi (cos phi = (distance from the axis - R) / a),
                // K = cos phi / (a (R + a cos phi)), H = -(R + 2 a cos phi) / (2 a (R + a cos phi)).
                const core::BSplineSurface torus = modeling::torus(c, {0, 0, 1}, R, a);
                const glm::dvec3 p = core::evaluateDeBoor(torus, u, v).position - c;
                const double cosPhi = (std::hypot(p.x, p.y) - R) / a;
                const core::Curvature t = at(torus, u, v);
                EXPECT_NEAR(t.gaussian, cosPhi / (a * (R + a * cosPhi)), 1e-10);
                EXPECT_NEAR(t.mean, -(R + 2 * a * cosPhi) / (2 * a * (R + a * cosPhi)), 1e-10);
            }
        EXPECT_GT(samples, 100);
    }
}
