// The direct method against analytic truth (an exact rational sphere) and against the
// tessellated method.
#include "RenderTestSupport.h"

#include "patchwork/core/BezierPatch.h"
#include "patchwork/render/NewtonIntersector.h"
#include "patchwork/render/PatchPieces.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <random>

using namespace render;
using namespace render_test;

TEST(DirectMethod, SphereHitsLieOnTheSphereAndCoverageMatchesTheAnalyticTest) {
    const auto scene = loadScene("rational-sphere.s3d"); // unit sphere at the origin
    const int W = 160, H = 120;
    const core::Camera camera = scene->effectiveCamera(double(W) / H);
    for (core::EvaluatorKind evaluator :
         {core::EvaluatorKind::DeBoor, core::EvaluatorKind::Basis}) {
        GeometrySettings settings;
        settings.evaluator = evaluator;
        const RenderScene rs(scene, settings);
        RayStats stats;
        // The grazing band: rays passing within kBand of the silhouette (their distance from
        // the centre within kBand of the radius), where hit or miss is decided by roots closer
        // together than the Newton tolerance allows telling apart. Outside it, no mismatch.
        constexpr double kBand = 1e-7;
        int hits = 0, inBand = 0;
        double worst = 0, worstDepth = 0;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const core::Ray ray = camera.ray(x + 0.5, y + 0.5, W, H);
                const auto hit = rs.intersect(ray, 0, 1e30, stats);
                // Analytic: |o + t d|^2 = 1.
                const double b = glm::dot(ray.origin, ray.direction);
                const double c = glm::dot(ray.origin, ray.origin) - 1.0;
                const double disc = b * b - c;
                const bool analytic = disc >= 0 && -b - std::sqrt(disc) > 0;
                const double missDistance = std::sqrt(std::max(0.0, glm::dot(ray.origin, ray.origin) - b * b));
                const bool grazing = std::abs(missDistance - 1.0) < kBand;
                inBand += grazing;
                if (hit) {
                    ++hits;
                    worst = std::max(worst, std::abs(glm::length(hit->position) - 1.0));
                    const glm::dvec3 onRay = ray.origin + hit->t * ray.direction;
                    worst = std::max(worst, std::abs(glm::length(onRay) - 1.0));
                    if (analytic) {
                        // The nearest root, to the tolerance over the cosine at the hit: a
                        // point within the tolerance of the surface lies that far along a ray
                        // crossing it at that angle.
                        const double t = -b - std::sqrt(disc);
                        const double cosine = std::abs(glm::dot(hit->normal, ray.direction));
                        worstDepth = std::max(worstDepth, std::abs(hit->t - t) * cosine);
                    }
                }
                if (!grazing) {
                    EXPECT_EQ(hit.has_value(), analytic)
                        << "pixel " << x << ", " << y << " passes " << missDistance - 1.0
                        << " from the silhouette (" << core::toString(evaluator) << ")";
                }
            }
        EXPECT_GT(hits, W * H / 10);
        EXPECT_LT(worst, 1e-7) << core::toString(evaluator);
        EXPECT_LT(worstDepth, 1e-7) << core::toString(evaluator);
        RecordProperty("rays_in_the_grazing_band", inBand);
    }
}

TEST(DirectMethod, CoversTheSamePixelsAsTessellation) {
    const auto scene = loadScene("two-patches.s3d");
    const int W = 400, H = 300;
    const core::Camera camera = scene->effectiveCamera(double(W) / H);
    GeometrySettings direct;
    GeometrySettings tessellated;
    tessellated.method = Method::Tessellated;
    tessellated.tessellationLevel = 16;
    const auto a = coverage(RenderScene(scene, direct), camera, W, H);
    const auto b = coverage(RenderScene(scene, tessellated), camera, W, H);
    const double iou = intersectionOverUnion(a, b);
    RecordProperty("iou", std::to_string(iou));
    EXPECT_GT(iou, 0.99);
}

TEST(PatchPieces, BoxesContainTheirPieceOfSurface) {
    const auto scene = loadScene("two-patches.s3d");
    std::mt19937 rng(3);
    for (const auto& patch : scene->patches) {
        const auto pieces = subdividePatch(patch.surface, {});
        EXPECT_GE(pieces.size(), 4u);
        EXPECT_LE(pieces.size(), 256u);
        for (const PatchPiece& p : pieces.pieces) {
            std::uniform_real_distribution<double> fu(p.u0, p.u1), fv(p.v0, p.v1);
            for (int k = 0; k < 50; ++k) {
                const glm::dvec3 q = core::evaluateDeBoor(patch.surface, fu(rng), fv(rng)).position;
                for (int c = 0; c < 3; ++c) {
                    ASSERT_GE(q[c], p.bounds.lo[c] - 1e-12);
                    ASSERT_LE(q[c], p.bounds.hi[c] + 1e-12);
                }
            }
        }
    }
}

TEST(PatchPieces, FlatPatchStopsAtTheFirstSplitAndDepthIsBounded) {
    const core::BSplineSurface flat; // a plane
    const auto pieces = subdividePatch(flat, {});
    EXPECT_EQ(pieces.size(), 4u);
    const auto sphere = loadScene("rational-sphere.s3d")->patches[0].surface;
    for (int depth = 1; depth <= 5; ++depth) {
        const auto p = subdividePatch(sphere, {0.99, depth});
        // The sphere's Bezier pieces (one per knot span pair) are the first split.
        const size_t spans = core::bezierPatches(sphere).size();
        ASSERT_GT(spans, 1u);
        size_t expected = spans;
        for (int d = 1; d < depth; ++d)
            expected *= 4;
        EXPECT_EQ(p.size(), expected) << "a sphere is never flat at 0.99 until the bound";
        for (const auto& piece : p.pieces)
            EXPECT_LE(piece.depth, depth);
    }
}

TEST(Newton, ConvergesOnAPlaneAndReportsMisses) {
    const core::BSplineSurface flat; // z = 0 over [0,1]^2
    const PatchPieces wholePatch = wholePatchPiece(flat);
    const PatchPiece& whole = wholePatch.pieces[0];
    EXPECT_TRUE(whole.singleRootFor({0, 0, -1})); // a plane: one root for every ray not in it
    const PlaneRay down(core::Ray{{0.3, 0.7, 2.0}, {0, 0, -1}});
    const NewtonResult r =
        intersectPiece(flat, core::EvaluatorKind::DeBoor, whole, down, 0, 10, {});
    ASSERT_TRUE(r.hit);
    EXPECT_NEAR(r.t, 2.0, 1e-12);
    EXPECT_NEAR(r.u, 0.3, 1e-12);
    EXPECT_NEAR(r.v, 0.7, 1e-12);
    EXPECT_LE(r.iterations, 3);
    const PlaneRay outside(core::Ray{{3.0, 0.5, 2.0}, {0, 0, -1}});
    EXPECT_FALSE(intersectPiece(flat, core::EvaluatorKind::DeBoor, whole, outside, 0, 10, {}).hit);
    const PlaneRay behind(core::Ray{{0.5, 0.5, -2.0}, {0, 0, -1}});
    EXPECT_FALSE(intersectPiece(flat, core::EvaluatorKind::DeBoor, whole, behind, 0, 10, {}).hit);
    const PlaneRay parallel(core::Ray{{0.5, 0.5, 1.0}, {1, 0, 0}});
    const auto p = intersectPiece(flat, core::EvaluatorKind::DeBoor, whole, parallel, 0, 10, {});
    EXPECT_FALSE(p.hit);
    EXPECT_TRUE(p.failed || p.culled);
}

TEST(PatchPieces, RefinementIsMadeOnFirstUseWithinTheCacheAndFreedWithItsScene) {
    const auto scene = loadScene("bezier-vase.s3d");
    const size_t before = refinementCacheBytes();
    {
        const RenderScene rs(scene, GeometrySettings{});
        EXPECT_EQ(refinementCacheBytes(), before) << "nothing is refined before a ray needs it";
        size_t made = 0;
        for (const auto& g : rs.patchGeometry())
            made += refinementCount(g->pieces);
        EXPECT_EQ(made, 0u);
        RayStats stats;
        const core::Camera camera = scene->effectiveCamera(4.0 / 3.0);
        for (int y = 0; y < 60; ++y)
            for (int x = 0; x < 80; ++x)
                rs.intersect(camera.ray(x + 0.5, y + 0.5, 80, 60), 0, 1e30, stats);
        for (const auto& g : rs.patchGeometry())
            made += refinementCount(g->pieces);
        EXPECT_GT(made, 0u);
        EXPECT_GT(refinementCacheBytes(), before);
        EXPECT_LE(refinementCacheBytes(), kRefinementCacheBytes);
    }
    EXPECT_EQ(refinementCacheBytes(), before);
}

TEST(RenderScene, ReusesGeometryOfUnchangedPatchesOnly) {
    auto scene = std::make_shared<core::Scene>(*loadScene("32-patches.s3d"));
    for (Method method : {Method::Direct, Method::Tessellated}) {
        GeometrySettings g;
        g.method = method;
        const RenderScene first(scene, g);
        auto edited = std::make_shared<core::Scene>(*scene);
        auto& moved = edited->patches[5].surface;
        moved.setPoint(1, 2, moved.point(1, 2) + glm::dvec3(0, 0, 0.5));
        const RenderScene second(edited, g, &first);
        for (size_t i = 0; i < scene->patches.size(); ++i) {
            const bool shared = first.patchGeometry()[i] == second.patchGeometry()[i];
            EXPECT_EQ(shared, i != 5) << "patch " << i << " " << toString(method);
        }
        // Other settings never reuse.
        g.subdivision.maxDepth = 2;
        g.tessellationLevel = 3;
        const RenderScene third(edited, g, &second);
        EXPECT_NE(third.patchGeometry()[0], second.patchGeometry()[0]);
    }
}

// A ray can pass through a piece's convex hull beside the surface: the hull test lets it
// through, and before the boundary's winding it took the quarters (or subdivision) to prove
// the miss. A flat bicubic patch whose u-edges bow out by 3 c t (1 - t) (the middle rows of
// the net shift by c) covers exactly c 3t(1-t) <= x <= 1 + c 3t(1-t), y = t; its net's hull
// reaches x = 0 and x = 1 + c. Every ray is answered as that region says, and the misses
// inside the hull are culled by the first stage.
TEST(Newton, ProvesMissesBesideTheSurfaceInsideItsHull) {
    constexpr double c = 0.4;
    core::BSplineSurface bowed;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            bowed.setPoint(i, j, {i / 3.0 + (j == 1 || j == 2 ? c : 0.0), j / 3.0, 0.0});
    const PatchPieces wholePatch = wholePatchPiece(bowed);
    const PatchPiece& whole = wholePatch.pieces[0];
    ASSERT_TRUE(whole.hasNet());
    int beside = 0, hits = 0;
    for (int a = 0; a <= 60; ++a)
        for (int b = 0; b <= 20; ++b) {
            const double x = -0.1 + 1.6 * a / 60, y = 0.025 + 0.95 * b / 20;
            const double s = x - 3 * c * y * (1 - y); // the point's u on the plane
            if (std::abs(s) < 1e-6 || std::abs(s - 1) < 1e-6)
                continue; // on the edge: either answer is right
            const bool inside = s > 0 && s < 1;
            // Within about 0.005 of an edge its control points' hull, split three times, may
            // still hold the ray: there the search decides, and only the answer is checked.
            const bool nearEdge = std::abs(s) < 0.01 || std::abs(s - 1) < 0.01;
            const bool inHull = x > 0 && x < 1 + c;
            for (const glm::dvec3 d :
                 {glm::dvec3(0, 0, -1), glm::normalize(glm::dvec3(0.1, -0.2, -1))}) {
                const glm::dvec3 origin = glm::dvec3(x, y, 0) - 2.0 * d; // meets z = 0 at (x, y)
                const NewtonResult r = intersectPiece(bowed, core::EvaluatorKind::DeBoor, whole,
                                                      PlaneRay(core::Ray{origin, d}), 0, 10, {});
                ASSERT_EQ(r.hit, inside) << x << ", " << y;
                if (inside) {
                    ++hits;
                    EXPECT_NEAR(r.t, 2.0, 1e-9);
                    EXPECT_NEAR(r.u, s, 1e-9);
                    EXPECT_NEAR(r.v, y, 1e-9);
                } else if (inHull && !nearEdge) {
                    ++beside;
                    EXPECT_TRUE(r.culled) << "the miss at " << x << ", " << y << " was searched";
                }
            }
        }
    EXPECT_GT(beside, 100);
    EXPECT_GT(hits, 1000);
}
