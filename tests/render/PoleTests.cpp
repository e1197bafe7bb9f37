// Rays aimed at points ever closer to the poles of the rational sphere (its collapsed edges),
// from many directions: the direct method must return the analytic nearest root every time.
#include "RenderTestSupport.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace render;
using namespace render_test;

namespace {

std::optional<double> sphereHit(const core::Ray& ray) {
    const double b = glm::dot(ray.origin, ray.direction);
    const double c = glm::dot(ray.origin, ray.origin) - 1.0;
    const double disc = b * b - c;
    if (disc < 0)
        return std::nullopt;
    const double t = -b - std::sqrt(disc);
    return t > 0 ? std::optional(t) : std::nullopt;
}

} // namespace

TEST(Poles, EveryRayNearAPoleFindsTheNearestRoot) {
    const auto scene = loadScene("rational-sphere.s3d");
    const RenderScene rs(scene, GeometrySettings{});
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(0, 2 * M_PI), tilt(0.05, 1.4);
    RayStats stats;
    for (double pole : {1.0, -1.0})
        for (double distance : {1e-8, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
            int wrong = 0, rays = 0;
            for (int k = 0; k < 400; ++k) {
                // A point on the sphere `distance` (radians) from the pole, seen from a random
                // direction on the pole's side.
                const double phi = angle(rng);
                const glm::dvec3 target(std::sin(distance) * std::cos(phi),
                                        std::sin(distance) * std::sin(phi),
                                        pole * std::cos(distance));
                const double a = angle(rng), b = tilt(rng);
                const glm::dvec3 from =
                    target + 4.0 * glm::dvec3(std::sin(b) * std::cos(a), std::sin(b) * std::sin(a),
                                              pole * std::cos(b));
                const core::Ray ray{from, glm::normalize(target - from)};
                const auto exact = sphereHit(ray);
                if (!exact)
                    continue;
                ++rays;
                const auto hit = rs.intersect(ray, 0, INFINITY, stats);
                wrong += !hit || std::abs(hit->t - *exact) > 1e-7;
            }
            EXPECT_GT(rays, 300);
            EXPECT_EQ(wrong, 0) << "pole " << pole << ", " << distance << " rad away: " << wrong
                                << " of " << rays << " rays wrong";
        }
}
