#include "TestSurfaces.h"

#include "patchwork/core/Tessellator.h"

#include <gtest/gtest.h>

using namespace core;
using namespace testing_support;

TEST(Tessellator, UniformGridHasStepsPerSpanAndExactVertices) {
    std::mt19937 rng(21);
    const BSplineSurface s = randomSurface(rng, 3, 2, {false, true, true});
    const int steps = 4;
    const TriangleMesh mesh = tessellateUniform(s, steps);
    const auto us = uniformParameters(s, ParamDir::U, steps);
    const auto vs = uniformParameters(s, ParamDir::V, steps);
    const auto spans = [&](ParamDir d) {
        int n = 0;
        for (int i = s.degree(d); i < s.count(d); ++i)
            n += s.knots(d)[i] < s.knots(d)[i + 1];
        return n;
    };
    EXPECT_EQ(us.size(), size_t(spans(ParamDir::U) * steps + 1));
    EXPECT_EQ(vs.size(), size_t(spans(ParamDir::V) * steps + 1));
    ASSERT_EQ(mesh.positions.size(), us.size() * vs.size());
    EXPECT_EQ(mesh.triangleCount(), (us.size() - 1) * (vs.size() - 1) * 2);
    for (size_t k = 0; k < mesh.positions.size(); ++k) {
        const SurfacePoint p = evaluateBasis(s, mesh.uvs[k].x, mesh.uvs[k].y);
        EXPECT_LT(distance(mesh.positions[k], p.position), 1e-12);
        EXPECT_NEAR(glm::length(mesh.normals[k]), 1.0, 1e-12);
        EXPECT_GT(glm::dot(mesh.normals[k], glm::cross(p.du, p.dv)), 0.0);
    }
}

TEST(Tessellator, TrianglesFaceTheNormalSide) {
    // Winding (a, b, d) and (a, d, c) is counter-clockwise seen from Su x Sv.
    const BSplineSurface flat; // z = 0 plane, u along x, v along y: normal +z
    const TriangleMesh mesh = tessellateUniform(flat, 3);
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        const auto& a = mesh.positions[mesh.indices[t]];
        const auto& b = mesh.positions[mesh.indices[t + 1]];
        const auto& c = mesh.positions[mesh.indices[t + 2]];
        EXPECT_GT(glm::cross(b - a, c - a).z, 0.0);
    }
}

#include "patchwork/core/S3dReader.h"

#include <filesystem>
#include <map>

TEST(Tessellator, AdaptiveMeetsItsToleranceOnEveryScene) {
    std::mt19937 rng(22);
    int patches = 0;
    for (const auto& entry : std::filesystem::directory_iterator(PATCHWORK_SCENES_DIR)) {
        if (entry.path().extension() != ".s3d")
            continue;
        const Scene scene = readS3dFile(entry.path().string()).scene;
        const double size = glm::length(scene.bounds().extent());
        for (const auto& patch : scene.patches) {
            ++patches;
            const BSplineSurface& s = patch.surface;
            for (double relative : {1e-2, 1e-3}) {
                const double tolerance = relative * size;
                const AdaptiveResult r = tessellateAdaptive(s, tolerance);
                ASSERT_TRUE(r.converged) << entry.path() << " " << patch.name;
                EXPECT_LE(r.deviation, tolerance);
                // Independent check at random points: the triangle under (u, v) at the same
                // parameters is within the tolerance of the exact surface point.
                const size_t cols = r.us.size();
                for (int k = 0; k < 2000; ++k) {
                    const auto [u, v] = randomParameters(rng, s);
                    const size_t i = std::min<size_t>(
                        std::upper_bound(r.us.begin(), r.us.end(), u) - r.us.begin() - 1, cols - 2);
                    const size_t j = std::min<size_t>(
                        std::upper_bound(r.vs.begin(), r.vs.end(), v) - r.vs.begin() - 1,
                        r.vs.size() - 2);
                    const double x = (u - r.us[i]) / (r.us[i + 1] - r.us[i]);
                    const double y = (v - r.vs[j]) / (r.vs[j + 1] - r.vs[j]);
                    const auto& p = r.mesh.positions;
                    const glm::dvec3 p00 = p[i + j * cols], p10 = p[i + 1 + j * cols];
                    const glm::dvec3 p01 = p[i + (j + 1) * cols], p11 = p[i + 1 + (j + 1) * cols];
                    const glm::dvec3 flat = y <= x ? p00 + x * (p10 - p00) + y * (p11 - p10)
                                                   : p00 + y * (p01 - p00) + x * (p11 - p01);
                    ASSERT_LE(distance(evaluateDeBoor(s, u, v).position, flat), tolerance)
                        << entry.path() << " " << patch.name << " at " << u << ", " << v;
                }
                // Crack-free, checked in the parameter plane rather than from how the grid
                // was built: the triangles' (u, v) images tile the domain exactly (same
                // orientation, areas summing to the domain's), and every edge used by a single
                // triangle lies on the domain's boundary. A T-junction or a gap leaves an
                // interior edge with one triangle; an overlap or a fold breaks the area sum.
                const auto [u0, u1] = s.domain(ParamDir::U);
                const auto [v0, v1] = s.domain(ParamDir::V);
                const auto& uv = r.mesh.uvs;
                ASSERT_EQ(uv.size(), r.mesh.positions.size());
                double area = 0;
                std::map<std::pair<uint32_t, uint32_t>, int> edges;
                for (size_t t = 0; t < r.mesh.indices.size(); t += 3) {
                    const glm::dvec2 a = uv[r.mesh.indices[t]], b = uv[r.mesh.indices[t + 1]],
                                     c = uv[r.mesh.indices[t + 2]];
                    const double signedArea =
                        0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
                    ASSERT_GT(signedArea, 0.0) << "a flipped or empty triangle";
                    area += signedArea;
                    for (int e = 0; e < 3; ++e) {
                        uint32_t p = r.mesh.indices[t + e], q = r.mesh.indices[t + (e + 1) % 3];
                        ++edges[{std::min(p, q), std::max(p, q)}];
                    }
                }
                EXPECT_NEAR(area, (u1 - u0) * (v1 - v0), 1e-9 * (u1 - u0) * (v1 - v0));
                auto onBoundary = [&](const glm::dvec2& a, const glm::dvec2& b) {
                    return (a.x == u0 && b.x == u0) || (a.x == u1 && b.x == u1) ||
                           (a.y == v0 && b.y == v0) || (a.y == v1 && b.y == v1);
                };
                for (const auto& [edge, count] : edges) {
                    ASSERT_LE(count, 2);
                    if (count == 1) {
                        ASSERT_TRUE(onBoundary(uv[edge.first], uv[edge.second]))
                            << "an open edge inside the domain at (" << uv[edge.first].x << ", "
                            << uv[edge.first].y << ")";
                    }
                }
            }
        }
    }
    EXPECT_GE(patches, 40);
}

TEST(Tessellator, AdaptiveUsesFewerTrianglesWhereTheSurfaceIsFlat) {
    const BSplineSurface flat; // a plane: the first grid is already exact
    const AdaptiveResult r = tessellateAdaptive(flat, 1e-6);
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.mesh.triangleCount(), 2u);
    EXPECT_LT(r.deviation, 1e-12);
}

TEST(Tessellator, NeighboursShareBitIdenticalBoundaryVertices) {
    // 32-patches.s3d is one surface cut into patches: where two meet, their tessellations'
    // boundary vertices at the same place must be the same doubles, or exported meshes crack.
    const Scene scene = readS3dFile(std::string(PATCHWORK_SCENES_DIR) + "/32-patches.s3d").scene;
    std::vector<std::vector<glm::dvec3>> boundaries;
    for (const auto& patch : scene.patches) {
        const TriangleMesh mesh = tessellateUniform(patch.surface, 4);
        const auto [u0, u1] = patch.surface.domain(ParamDir::U);
        const auto [v0, v1] = patch.surface.domain(ParamDir::V);
        std::vector<glm::dvec3> edge;
        for (size_t i = 0; i < mesh.uvs.size(); ++i) {
            const glm::dvec2 uv = mesh.uvs[i];
            if (uv.x == u0 || uv.x == u1 || uv.y == v0 || uv.y == v1)
                edge.push_back(mesh.positions[i]);
        }
        boundaries.push_back(std::move(edge));
    }
    size_t shared = 0, differing = 0;
    for (size_t a = 0; a < boundaries.size(); ++a)
        for (size_t b = a + 1; b < boundaries.size(); ++b)
            for (const glm::dvec3& p : boundaries[a])
                for (const glm::dvec3& q : boundaries[b])
                    if (distance(p, q) < 1e-9) {
                        ++shared;
                        differing += p != q;
                    }
    EXPECT_GT(shared, 100u);
    EXPECT_EQ(differing, 0u) << differing << " of " << shared << " shared vertices differ";
}

TEST(Tessellator, AdaptiveBoundHoldsOnASurfaceBuiltToHideItsDeviation) {
    // z(u) = c (u - 0)(u - 1/8)(u - 3/8)(u - 1/2)(u - 5/8)(u - 7/8)(u - 1): degree 7 in u,
    // linear in v, zero at every parameter a 4 x 4 sampler and the edge midpoints look at,
    // yet 0.05 away from the flat pair of triangles in between.
    const double roots[7] = {0, 0.125, 0.375, 0.5, 0.625, 0.875, 1.0};
    std::vector<long double> power{1.0L}; // coefficients of prod (u - r), lowest first
    for (double r : roots) {
        std::vector<long double> next(power.size() + 1, 0.0L);
        for (size_t k = 0; k < power.size(); ++k) {
            next[k + 1] += power[k];
            next[k] -= r * power[k];
        }
        power = next;
    }
    auto zAt = [&](double u) {
        long double z = 0;
        for (size_t k = power.size(); k-- > 0;)
            z = z * u + power[k];
        return double(z);
    };
    double peak = 0;
    for (int k = 0; k <= 4000; ++k)
        peak = std::max(peak, std::abs(zAt(k / 4000.0)));
    const double scale = 0.05 / peak;
    // Bernstein coefficients from the power basis: b_i = sum_k C(i, k) / C(7, k) a_k.
    auto choose = [](int n, int k) {
        double c = 1;
        for (int m = 1; m <= k; ++m)
            c = c * (n - k + m) / m;
        return c;
    };
    SurfaceData d;
    d.degree[0] = 7;
    d.degree[1] = 1;
    d.count[0] = 8;
    d.count[1] = 2;
    d.knots[0] = clampedUniformKnots(7, 8);
    d.knots[1] = clampedUniformKnots(1, 2);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 8; ++i) {
            long double b = 0;
            for (int k = 0; k <= i; ++k)
                b += choose(i, k) / choose(7, k) * power[k];
            d.points.push_back({i / 7.0, double(j), scale * double(b)});
        }
    const BSplineSurface s(d);
    ASSERT_NEAR(s.point(0, 0).z, 0.0, 1e-15);
    // The sampler is blind here: the grid of the single span reads as exact.
    const auto us = uniformParameters(s, ParamDir::U, 1), vs = uniformParameters(s, ParamDir::V, 1);
    EXPECT_LT(measuredDeviation(s, us, vs), 1e-12);
    // The bound is not.
    EXPECT_GE(deviationBound(s, us, vs), 0.05 * 0.999);
    // Adaptive to 1e-3: the reported bound holds against dense sampling.
    const AdaptiveResult r = tessellateAdaptive(s, 1e-3);
    ASSERT_TRUE(r.converged);
    EXPECT_LE(r.deviation, 1e-3);
    EXPECT_GT(r.mesh.triangleCount(), 2u);
    EXPECT_LE(measuredDeviation(s, r.us, r.vs, 32), r.deviation * (1 + 1e-9));
}
