// The reference intersector against analytic truth: a rational sphere, where the nearest root
// of every ray is known in closed form, including rays that graze the silhouette and rays from
// inside.
#include "RenderTestSupport.h"

#include "patchwork/render/ReferenceIntersector.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace render;
using namespace render_test;

namespace {

// Nearest t > tMin of the ray with the sphere |x| = r, or nullopt.
std::optional<double> sphereHit(const core::Ray& ray, double r, double tMin) {
    const double b = glm::dot(ray.origin, ray.direction);
    const double c = glm::dot(ray.origin, ray.origin) - r * r;
    const double disc = b * b - c;
    if (disc < 0)
        return std::nullopt;
    const double s = std::sqrt(disc);
    for (double t : {-b - s, -b + s})
        if (t > tMin)
            return t;
    return std::nullopt;
}

glm::dvec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<double> n;
    return glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
}

} // namespace

TEST(ReferenceIntersector, NearestRootOfTheSphereEverywhere) {
    const auto scene = loadScene("rational-sphere.s3d");
    const ReferenceIntersector reference(*scene);
    ASSERT_GT(reference.pieceCount(), 0u);
    const double tol = reference.tolerance();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> offset(-1.3, 1.3);
    int hits = 0, misses = 0, grazing = 0;
    for (int k = 0; k < 3000; ++k) {
        // From a random point at distance 3, aimed past the centre at a random offset: many
        // rays pass within a hair of the silhouette.
        const glm::dvec3 eye = 3.0 * randomUnit(rng);
        const glm::dvec3 forward = -glm::normalize(eye);
        glm::dvec3 side = glm::normalize(glm::cross(forward, randomUnit(rng)));
        const double miss = k % 3 == 0 ? 1.0 + 1e-6 * offset(rng) : offset(rng);
        // Aim at the point of the plane through the centre that puts the ray at distance
        // |miss| from the centre.
        const glm::dvec3 target = side * (3.0 * miss / std::sqrt(9.0 - miss * miss));
        const core::Ray ray{eye, glm::normalize(target - eye)};
        const auto exact = sphereHit(ray, 1.0, 0.0);
        const auto found = reference.nearest(ray, 0.0, INFINITY);
        const double distance = glm::length(glm::cross(ray.direction, -eye)); // ray to centre
        if (std::abs(distance - 1.0) < 10 * tol) { // inside the tolerance band: either answer
            ++grazing;
            continue;
        }
        ASSERT_EQ(found.has_value(), exact.has_value()) << "ray " << k << " passes at " << distance;
        if (exact) {
            ++hits;
            // The certificate is in space: the point lies within tol of the ray. Along the ray
            // that allows tol / |cos| at an angle to the normal.
            const glm::dvec3 normal = glm::normalize(ray.origin + *exact * ray.direction);
            const double cosine = std::abs(glm::dot(normal, ray.direction));
            EXPECT_NEAR(found->t, *exact, 2 * tol + 2 * tol / cosine) << "ray " << k;
            EXPECT_EQ(found->patchIndex, 0);
            EXPECT_TRUE(found->certain);
        } else {
            ++misses;
        }
    }
    EXPECT_GT(hits, 1000);
    EXPECT_GT(misses, 100);
    RecordProperty("grazing", grazing);
}

TEST(ReferenceIntersector, FromInsideAndBeyondTheNearRoot) {
    const auto scene = loadScene("rational-sphere.s3d");
    const ReferenceIntersector reference(*scene);
    std::mt19937 rng(8);
    for (int k = 0; k < 200; ++k) {
        const glm::dvec3 d = randomUnit(rng);
        // From the centre: the one root is at t = 1.
        const auto inside = reference.nearest({glm::dvec3(0.0), d}, 0.0, INFINITY);
        ASSERT_TRUE(inside.has_value());
        EXPECT_NEAR(inside->t, 1.0, 2 * reference.tolerance());
        // From outside with tMin past the near root: the far root, not nothing.
        const core::Ray ray{-3.0 * d, d};
        const auto far = reference.nearest(ray, 2.5, INFINITY);
        ASSERT_TRUE(far.has_value());
        EXPECT_NEAR(far->t, 4.0, 2 * reference.tolerance());
        // And tMax before the near root: nothing.
        EXPECT_FALSE(reference.nearest(ray, 0.0, 1.9).has_value());
    }
}
