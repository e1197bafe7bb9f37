#include "TestSurfaces.h"

#include "core/Tessellator.h"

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
