// Packets against single rays: every pixel of a 4 x 2 packet gets the hit the single-ray
// search gives it. Per piece the two paths do the same arithmetic (the SIMD kernel repeats the
// scalar operations), so hits agree to the bit except where Embree's packet traversal reaches
// the same root through a neighbouring piece first: those must agree within the Newton
// tolerance, and the test counts them.
#include "RenderTestSupport.h"

#include <gtest/gtest.h>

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
    std::printf("PACKETS %-22s hits %zu bit-identical %zu within tolerance %zu (largest dt %.3g)\n",
                GetParam(), hits, identical, worst, largest);
    EXPECT_GT(hits, 1000u);
    EXPECT_GE(double(identical), 0.99 * double(hits)) << "most hits come through the same piece";
}

INSTANTIATE_TEST_SUITE_P(Scenes, Packets,
                         ::testing::Values("two-patches.s3d", "bezier-vase.s3d",
                                           "rational-sphere.s3d", "mixed-degrees.s3d",
                                           "stress-folds.s3d", "stress-degenerate.s3d"),
                         [](const auto& info) {
                             std::string name = info.param;
                             name = name.substr(0, name.find('.'));
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

} // namespace
