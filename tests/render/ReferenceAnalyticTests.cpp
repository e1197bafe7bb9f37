// The reference intersector against closed-form ray intersections, every ray of a small image:
// a paraboloid and a saddle as exact polynomial nets (QuadraticGraphs.h, on [-1, 1]^2), the paraboloid cut by a slanted plane
// (its trim loop the exact circle where they meet), and a rational cylinder cut by a plane
// across it (the ray through the open end finds the far wall inside). Hit or miss must agree
// away from a band round the region's edges and grazing rays, and the distance must be the
// nearest valid root to the reference's tolerance over the cosine.
#include "QuadraticGraphs.h"

#include "patchwork/render/ReferenceIntersector.h"
#include "patchwork/render/RenderSettings.h"

#include "patchwork/modeling/Primitives.h"

#include "patchwork/core/Evaluator.h"
#include "patchwork/core/Trim.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>

namespace {

// The nearest root t > 0 of a t^2 + b t + c = 0 whose point `valid` accepts; `edge` is how near
// any root's point comes to the region's edge (or the roots to each other), for the band.
struct Truth {
    std::optional<double> t;
    double edge = INFINITY;
};

Truth quadraticTruth(double a, double b, double c, const core::Ray& ray,
                     const std::function<double(const glm::dvec3&)>& inside) {
    Truth truth;
    double roots[2];
    int n = 0;
    if (std::abs(a) < 1e-14) {
        if (std::abs(b) > 0)
            roots[n++] = -c / b;
    } else {
        const double disc = b * b - 4 * a * c;
        truth.edge = std::abs(disc) / (b * b + std::abs(4 * a * c) + 1e-300); // relative: grazing
        if (disc >= 0) {
            const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b)); // stable
            roots[n++] = q / a;
            if (q != 0)
                roots[n++] = c / q;
        }
    }
    std::sort(roots, roots + n);
    for (int k = 0; k < n; ++k) {
        if (roots[k] <= 0)
            continue;
        const double margin = inside(ray.origin + roots[k] * ray.direction); // > 0 inside
        truth.edge = std::min(truth.edge, std::abs(margin));
        if (margin > 0 && !truth.t)
            truth.t = roots[k];
    }
    return truth;
}

void expectReferenceIsTheTruth(const core::Scene& scene, const core::Camera& camera,
                               const std::function<Truth(const core::Ray&)>& truthOf, const char* what) {
    const render::ReferenceIntersector reference(scene);
    const int W = 80, H = 60;
    const double size = render::sceneSize(scene);
    constexpr double kBand = 1e-6; // of the scene size, or relative for grazing discriminants
    int hits = 0, band = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const core::Ray ray = camera.ray(x + 0.5, y + 0.5, W, H);
            const Truth truth = truthOf(ray);
            if (truth.edge < kBand * size || truth.edge < kBand) {
                ++band;
                continue;
            }
            const auto hit = reference.nearest(ray, 0, INFINITY);
            ASSERT_EQ(hit.has_value(), truth.t.has_value())
                << what << ": pixel " << x << "," << y << (truth.t ? " should hit" : " should miss");
            if (!hit)
                continue;
            ++hits;
            EXPECT_TRUE(hit->certain) << what;
            // The reference's point is within its tolerance of the surface: along a ray crossing
            // it at angle theta, within tolerance / cos(theta) of the root. Bounded loosely here
            // by the surface normal at the hit, from the exact surface.
            const auto& patch = scene.patches[size_t(hit->patchIndex)];
            const core::SurfacePoint sp = core::evaluateDeBoor(patch.surface, hit->u, hit->v);
            const double cosine = std::abs(glm::dot(glm::normalize(glm::cross(sp.du, sp.dv)), ray.direction));
            EXPECT_LT(std::abs(hit->t - *truth.t) * cosine, 1e-8 * size)
                << what << ": pixel " << x << "," << y;
        }
    EXPECT_GT(hits, W * H / 10) << what;
    EXPECT_LT(band, W * H / 50) << what << ": the band should be thin";
    ::testing::Test::RecordProperty(std::string(what) + "_band", band);
}

core::Scene oneSurface(core::BSplineSurface surface, std::vector<core::TrimLoop> trims = {}) {
    core::Scene scene;
    scene.patches.push_back({1, "surface", std::move(surface), {}, std::move(trims)});
    return scene;
}

// How far inside the square [-1, 1]^2 (x, y) lies: > 0 inside.
double inSquare(const glm::dvec3& p) { return std::min(1 - std::abs(p.x), 1 - std::abs(p.y)); }

} // namespace

TEST(ReferenceAnalytic, AParaboloidIsHitWhereTheQuadraticSays) {
    const double c = 0.6;
    const core::Camera camera{{0.7, -3.0, 2.6}, {0, 0, 0.3}, {0, 0, 1}, 45};
    expectReferenceIsTheTruth(oneSurface(render_test::quadraticGraph(c, c, -1, -1, 2)), camera, [&](const core::Ray& r) {
        const glm::dvec3 o = r.origin, d = r.direction;
        return quadraticTruth(c * (d.x * d.x + d.y * d.y), 2 * c * (o.x * d.x + o.y * d.y) - d.z,
                              c * (o.x * o.x + o.y * o.y) - o.z, r, inSquare);
    }, "paraboloid");
}

TEST(ReferenceAnalytic, ASaddleIsHitWhereTheQuadraticSays) {
    const double c = 0.5;
    const core::Camera camera{{2.2, -2.6, 2.4}, {0, 0, 0}, {0, 0, 1}, 45};
    expectReferenceIsTheTruth(oneSurface(render_test::quadraticGraph(c, -c, -1, -1, 2)), camera, [&](const core::Ray& r) {
        const glm::dvec3 o = r.origin, d = r.direction;
        return quadraticTruth(c * (d.x * d.x - d.y * d.y), 2 * c * (o.x * d.x - o.y * d.y) - d.z,
                              c * (o.x * o.x - o.y * o.y) - o.z, r, inSquare);
    }, "saddle");
}

TEST(ReferenceAnalytic, AParaboloidCutByASlantedPlaneKeepsOnlyWhatLiesBelowIt) {
    // c (x^2 + y^2) <= a + b x: inside the circle of centre (b / 2c, 0), radius^2 = a/c + (b/2c)^2;
    // in (u, v) = ((x + 1) / 2, (y + 1) / 2) a circle too, the exact trim loop.
    const double c = 0.6, a = 0.2, b = 0.3;
    const double cx = b / (2 * c), radius = std::sqrt(a / c + cx * cx);
    const core::TrimLoop cut{core::TrimLoop::Kind::Outer,
                             {core::trimCircle({(cx + 1) / 2, 0.5}, radius / 2, false)}};
    const core::Camera camera{{0.3, -1.7, 1.5}, {0.25, 0, 0.1}, {0, 0, 1}, 40};
    expectReferenceIsTheTruth(oneSurface(render_test::quadraticGraph(c, c, -1, -1, 2), {cut}), camera, [&](const core::Ray& r) {
        const glm::dvec3 o = r.origin, d = r.direction;
        return quadraticTruth(c * (d.x * d.x + d.y * d.y), 2 * c * (o.x * d.x + o.y * d.y) - d.z,
                              c * (o.x * o.x + o.y * o.y) - o.z, r, [&](const glm::dvec3& p) {
                                  return std::min(inSquare(p), radius - std::hypot(p.x - cx, p.y));
                              });
    }, "cut paraboloid");
}

TEST(ReferenceAnalytic, ACylinderCutByAPlaneShowsItsInsideThroughTheCut) {
    // Radius 1 about z from z = 0 to 2, trimmed to z <= 1.3 (the parameter along the axis is
    // linear in z: the cylinder is a line revolved); seen from above the cut, rays through the
    // open end meet the inside of the far wall.
    const double r = 1, height = 2, cut = 1.3;
    core::BSplineSurface s = modeling::cylinder({0, 0, 0}, {0, 0, 1}, r, height);
    const auto [u0, u1] = s.domain(core::ParamDir::U);
    const auto [v0, v1] = s.domain(core::ParamDir::V);
    const bool heightAlongV = std::abs(core::evaluateDeBoor(s, u0, v1).position.z -
                                       core::evaluateDeBoor(s, u0, v0).position.z) > 1;
    const double f = cut / height;
    const core::TrimLoop keep{core::TrimLoop::Kind::Outer,
                              {heightAlongV ? core::trimRectangle({u0, v0}, {u1, v0 + f * (v1 - v0)}, false)
                                            : core::trimRectangle({u0, v0}, {u0 + f * (u1 - u0), v1}, false)}};
    const core::Camera camera{{0.6, -3.4, 3.4}, {0, 0, 0.6}, {0, 0, 1}, 40};
    expectReferenceIsTheTruth(oneSurface(s, {keep}), camera, [&](const core::Ray& ray) {
        const glm::dvec3 o = ray.origin, d = ray.direction;
        return quadraticTruth(d.x * d.x + d.y * d.y, 2 * (o.x * d.x + o.y * d.y), o.x * o.x + o.y * o.y - r * r,
                              ray, [&](const glm::dvec3& p) { return std::min(p.z, cut - p.z); });
    }, "cut cylinder");
}
