// The SIMD batch against the scalar Bezier evaluator (itself checked against de Boor in
// core_tests): every degree the model allows, polynomial and rational, counts that fill whole
// vectors and counts that leave a tail.
#include "patchwork/render/BezierBatch.h"

#include "patchwork/core/Curvature.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <random>

namespace {

TEST(BezierBatch, AgreesWithTheScalarEvaluatorOnEveryDegreeAndTail) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> coordinate(-2, 2), weight(0.3, 3), unit(0, 1);
    const size_t lanes = render::bezierBatchLanes();
    ASSERT_GE(lanes, 1u);
    RecordProperty("target", render::bezierBatchTarget());
    for (int du = 1; du <= 7; ++du)
        for (int dv = 1; dv <= 7; dv += 2)
            for (bool rational : {false, true}) {
                const int n = (du + 1) * (dv + 1);
                std::vector<glm::dvec3> points(n);
                std::vector<double> weights(rational ? n : 0);
                for (auto& p : points)
                    p = {coordinate(rng), coordinate(rng), coordinate(rng)};
                for (auto& w : weights)
                    w = weight(rng);
                const core::BezierNetView net{du, dv, points.data(),
                                              rational ? weights.data() : nullptr};
                for (size_t count : {size_t(1), lanes, 3 * lanes + 1, size_t(37)}) {
                    std::vector<double> s(count), t(count), out[9];
                    for (auto& o : out)
                        o.resize(count);
                    for (size_t k = 0; k < count; ++k) {
                        s[k] = unit(rng);
                        t[k] = unit(rng);
                    }
                    render::evaluateBezierBatch(net, s.data(), t.data(), count,
                                                {out[0].data(), out[1].data(), out[2].data(),
                                                 out[3].data(), out[4].data(), out[5].data(),
                                                 out[6].data(), out[7].data(), out[8].data()});
                    for (size_t k = 0; k < count; ++k) {
                        const core::SurfacePoint e = core::evaluateBezier(net, s[k], t[k]);
                        const glm::dvec3 got[3] = {{out[0][k], out[1][k], out[2][k]},
                                                   {out[3][k], out[4][k], out[5][k]},
                                                   {out[6][k], out[7][k], out[8][k]}};
                        const glm::dvec3 want[3] = {e.position, e.du, e.dv};
                        for (int c = 0; c < 3; ++c)
                            ASSERT_LT(glm::length(got[c] - want[c]),
                                      1e-12 * (1 + glm::length(want[c])))
                                << "degree " << du << "x" << dv << (rational ? " rational" : "")
                                << " count " << count << " k " << k << " part " << c;
                    }
                }
            }
}

// The second partials against the basis-function evaluator (Piegl & Tiller A2.3 and the full
// quotient rule, core/Curvature.h) on the same net as a B-spline with Bezier knots.
TEST(BezierBatch, SecondPartialsAgreeWithTheBasisFunctionEvaluator) {
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> coordinate(-2, 2), weight(0.3, 3), unit(0, 1);
    const size_t lanes = render::bezierBatchLanes();
    for (int du = 1; du <= 6; ++du)
        for (int dv = 1; dv <= 6; ++dv)
            for (bool rational : {false, true}) {
                core::SurfaceData data;
                data.degree[0] = du;
                data.degree[1] = dv;
                data.count[0] = du + 1;
                data.count[1] = dv + 1;
                for (int k = 0; k < 2; ++k) {
                    data.knots[k].assign(size_t(data.degree[k] + 1), 0.0);
                    data.knots[k].resize(size_t(2 * data.degree[k] + 2), 1.0);
                }
                const int n = (du + 1) * (dv + 1);
                for (int k = 0; k < n; ++k) {
                    data.points.push_back({coordinate(rng), coordinate(rng), coordinate(rng)});
                    if (rational)
                        data.weights.push_back(weight(rng));
                }
                const core::BSplineSurface surface(data);
                const core::BezierNetView net{du, dv, data.points.data(),
                                              rational ? data.weights.data() : nullptr};
                const size_t count = 2 * lanes + 3; // whole vectors and a tail
                std::vector<double> s(count), t(count), out[18];
                for (auto& o : out)
                    o.resize(count);
                for (size_t k = 0; k < count; ++k) {
                    s[k] = unit(rng);
                    t[k] = unit(rng);
                }
                render::evaluateBezierBatch(
                    net, s.data(), t.data(), count,
                    {out[0].data(), out[1].data(), out[2].data(), out[3].data(), out[4].data(),
                     out[5].data(), out[6].data(), out[7].data(), out[8].data()},
                    {{out[9].data(), out[10].data(), out[11].data()},
                     {out[12].data(), out[13].data(), out[14].data()},
                     {out[15].data(), out[16].data(), out[17].data()}});
                for (size_t k = 0; k < count; ++k) {
                    const core::SurfaceDerivatives e = core::evaluateDerivativesBasis(surface, s[k], t[k]);
                    const glm::dvec3 want[6] = {e.position, e.du, e.dv, e.duu, e.duv, e.dvv};
                    for (int part = 0; part < 6; ++part) {
                        const glm::dvec3 got(out[3 * part][k], out[3 * part + 1][k], out[3 * part + 2][k]);
                        ASSERT_LT(glm::length(got - want[part]), 1e-10 * (1 + glm::length(want[part])))
                            << "degree " << du << "x" << dv << (rational ? " rational" : "")
                            << " k " << k << " part " << part;
                    }
                }
            }
}

} // namespace
