// Packets against single rays: every pixel of a 4 x 2 packet gets the hit the single-ray
// search gives it, and every shadow ray of a packet the single ray's answer. Per piece the two paths do the same arithmetic (the SIMD kernel repeats the
// scalar operations), so hits agree to the bit except where Embree's packet traversal reaches
// the same root through a neighbouring piece first: those must agree within the Newton
// tolerance, and the test counts them.
#include "RenderTestSupport.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>

using namespace render;
using namespace render_test;

namespace {

class Packets : public ::testing::TestWithParam<const char*> {};

TEST_P(Packets, GiveEverySingleRaysHit) {
    const auto scene = loadScene(GetParam());
    const RenderScene rs(scene, GeometrySettings{});
    const int W = 160, H = 120;
    const core::Camera camera = scene->effectiveCamera(double(W) / H);
    const double tolerance = kNewtonToleranceFraction * rs.sceneSize();
    RayStats stats;
    size_t hits = 0, identical = 0, worst = 0;
    double largest = 0;
    for (int by = 0; by < H; by += 2)
        for (int bx = 0; bx < W; bx += 4) {
            core::Ray rays[8];
            for (int k = 0; k < 8; ++k)
                rays[k] = camera.ray(bx + k % 4 + 0.5, by + k / 4 + 0.5, W, H);
            std::optional<Hit> packet[8];
            rs.intersectPacket(rays, 8, 0, INFINITY, packet, stats);
            for (int k = 0; k < 8; ++k) {
                const auto single = rs.intersect(rays[k], 0, INFINITY, stats);
                ASSERT_EQ(single.has_value(), packet[k].has_value())
                    << GetParam() << " pixel " << bx + k % 4 << "," << by + k / 4;
                if (!single)
                    continue;
                ++hits;
                ASSERT_EQ(single->patchIndex, packet[k]->patchIndex);
                const double dt = std::abs(single->t - packet[k]->t);
                largest = std::max(largest, dt);
                ASSERT_LE(dt, 10 * tolerance) << GetParam();
                const bool same = dt == 0 && single->u == packet[k]->u &&
                                  single->v == packet[k]->v && single->normal == packet[k]->normal;
                identical += same;
                worst += !same;
            }
        }
    // Shadow rays towards a light above the scene from every hit of a packet, as packets.
    size_t shadows = 0;
    const glm::dvec3 light = scene->bounds().center() + glm::dvec3(0.3, -0.2, 1.0) * rs.sceneSize();
    for (int by = 0; by < H; by += 2)
        for (int bx = 0; bx < W; bx += 4) {
            core::Ray rays[8];
            double tMin[8], tMax[8];
            int n = 0;
            for (int k = 0; k < 8; ++k) {
                const core::Ray primary = camera.ray(bx + k % 4 + 0.5, by + k / 4 + 0.5, W, H);
                const auto hit = rs.intersect(primary, 0, INFINITY, stats);
                if (!hit)
                    continue;
                const glm::dvec3 toLight = light - hit->position;
                const double distance = glm::length(toLight);
                rays[n] = {hit->position + 1e-6 * rs.sceneSize() * hit->geometricNormal *
                                               (glm::dot(hit->geometricNormal, toLight) > 0 ? 1.0 : -1.0),
                           toLight / distance};
                tMin[n] = 1e-7 * rs.sceneSize();
                tMax[n++] = distance;
            }
            bool packet[8];
            rs.occludedPacket(rays, tMin, tMax, n, packet, stats);
            for (int k = 0; k < n; ++k) {
                ASSERT_EQ(packet[k], rs.occluded(rays[k], tMin[k], tMax[k], stats)) << GetParam();
                ++shadows;
            }
        }
    EXPECT_GT(shadows, 1000u);
    std::printf("PACKETS %-22s hits %zu bit-identical %zu within tolerance %zu (largest dt %.3g)\n",
                GetParam(), hits, identical, worst, largest);
    EXPECT_GT(hits, 1000u);
    EXPECT_GE(double(identical), 0.99 * double(hits)) << "most hits come through the same piece";
}

// A shadow ray leaving a hit may pass over the pieces its exit says it cannot meet again
// (PatchPiece::leavesForGood, PatchPieces::cannotMeet): the answer must be the full search's,
// for single rays and packets, from lights high above, beside and grazing the scene.
TEST_P(Packets, ShadowRaysPassOverOnlyPiecesTheyCannotMeet) {
    const auto scene = loadScene(GetParam());
    const RenderScene rs(scene, GeometrySettings{});
    const int W = 96, H = 72;
    const core::Camera camera = scene->effectiveCamera(double(W) / H);
    const glm::dvec3 centre = scene->bounds().center();
    const double size = rs.sceneSize();
    RayStats searched, passedOver;
    size_t shadows = 0;
    for (const glm::dvec3 offset : {glm::dvec3(0.3, -0.2, 1.0), glm::dvec3(1.0, 0.4, 0.1),
                                    glm::dvec3(-0.7, 0.7, 0.02)}) {
        const glm::dvec3 light = centre + offset * size;
        for (int by = 0; by < H; by += 2)
            for (int bx = 0; bx < W; bx += 4) {
                core::Ray rays[8];
                double tMin[8], tMax[8];
                SurfaceExit exits[8];
                int n = 0;
                for (int k = 0; k < 8; ++k) {
                    const core::Ray primary = camera.ray(bx + k % 4 + 0.5, by + k / 4 + 0.5, W, H);
                    RayStats ignored;
                    const auto hit = rs.intersect(primary, 0, INFINITY, ignored);
                    if (!hit)
                        continue;
                    const glm::dvec3 toLight = light - hit->position;
                    const double distance = glm::length(toLight);
                    const glm::dvec3 side =
                        glm::dot(hit->geometricNormal, toLight) > 0 ? hit->geometricNormal
                                                                     : -hit->geometricNormal;
                    rays[n] = {hit->position + 1e-6 * size * side, toLight / distance};
                    tMin[n] = 1e-7 * size;
                    tMax[n] = distance;
                    exits[n++] = {hit->patchIndex, hit->pieceIndex, hit->u, hit->v, side};
                }
                bool full[8], passing[8];
                rs.occludedPacket(rays, tMin, tMax, n, full, searched);
                rs.occludedPacket(rays, tMin, tMax, n, passing, passedOver, exits);
                for (int k = 0; k < n; ++k) {
                    ASSERT_EQ(full[k], passing[k]) << GetParam() << ": a packet's shadow ray";
                    RayStats single;
                    ASSERT_EQ(full[k], rs.occluded(rays[k], tMin[k], tMax[k], single, exits + k))
                        << GetParam() << ": a single shadow ray";
                    ++shadows;
                }
            }
    }
    EXPECT_GT(shadows, 1000u);
    EXPECT_LE(passedOver.newtonCalls, searched.newtonCalls);
    const std::string name = GetParam();
    if (name == "two-patches.s3d" || name == "32-patches.s3d") {
        EXPECT_LT(5 * passedOver.newtonCalls, 4 * searched.newtonCalls)
            << "gently curved pieces: many shadow rays leave their region for good";
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Packets,
                         ::testing::Values("two-patches.s3d", "32-patches.s3d", "bezier-vase.s3d",
                                           "rational-sphere.s3d", "rational-torus.s3d",
                                           "mixed-degrees.s3d", "nonuniform-knots.s3d",
                                           "stress-folds.s3d", "stress-saddle.s3d",
                                           "stress-degenerate.s3d", "trimmed-plate.s3d"),
                         [](const auto& info) {
                             std::string name = info.param;
                             name = name.substr(0, name.find('.'));
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

} // namespace
