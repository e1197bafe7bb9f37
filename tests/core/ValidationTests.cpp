// Every validation failure is detected with its own code and a readable message.
#include "patchwork/core/BSplineSurface.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace core;

namespace {

SurfaceData bicubic() {
    SurfaceData d;
    d.knots[0] = clampedUniformKnots(3, 4);
    d.knots[1] = clampedUniformKnots(3, 4);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            d.points.push_back({double(i), double(j), 0.0});
    return d;
}

void expectError(const SurfaceData& d, SurfaceErrorCode code, const std::string& fragment) {
    const auto error = validate(d);
    ASSERT_TRUE(error.has_value()) << "expected " << fragment;
    EXPECT_EQ(error->code, code) << error->message;
    EXPECT_NE(error->message.find(fragment), std::string::npos) << error->message;
    EXPECT_THROW(BSplineSurface{d}, core::Error);
}

} // namespace

TEST(Validation, AcceptsAValidSurface) {
    EXPECT_FALSE(validate(bicubic()).has_value());
    EXPECT_NO_THROW(BSplineSurface{bicubic()});
}

TEST(Validation, DegreeOutOfRange) {
    SurfaceData d = bicubic();
    d.degree[0] = 0;
    expectError(d, SurfaceErrorCode::DegreeOutOfRange, "degree u = 0");
    d.degree[0] = 26;
    expectError(d, SurfaceErrorCode::DegreeOutOfRange, "out of range 1..25");
}

TEST(Validation, TooFewControlPointsForTheDegree) {
    SurfaceData d = bicubic();
    d.degree[1] = 4;
    expectError(d, SurfaceErrorCode::TooFewControlPoints, "cannot carry degree 4");
}

TEST(Validation, ControlPointCount) {
    SurfaceData d = bicubic();
    d.points.pop_back();
    expectError(d, SurfaceErrorCode::ControlPointCount, "expected nu * nv = 4 * 4 = 16");
}

TEST(Validation, KnotCount) {
    SurfaceData d = bicubic();
    d.knots[1].push_back(1.0);
    expectError(d, SurfaceErrorCode::KnotCount, "knot vector v has 9 values");
}

TEST(Validation, DecreasingKnots) {
    SurfaceData d = bicubic();
    d.count[0] = 5;
    d.points.clear();
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 5; ++i)
            d.points.push_back({double(i), double(j), 0.0});
    d.knots[0] = {0, 0, 0, 0, 0.6, 0.5, 1, 1, 1};
    expectError(d, SurfaceErrorCode::DecreasingKnots, "decreases at index 5");
}

TEST(Validation, InteriorMultiplicityAboveDegree) {
    SurfaceData d = bicubic();
    d.count[0] = 8;
    d.points.clear();
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 8; ++i)
            d.points.push_back({double(i), double(j), 0.0});
    d.knots[0] = {0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1};
    expectError(d, SurfaceErrorCode::KnotMultiplicity, "multiplicity 4, at most 3");
}

TEST(Validation, EndMultiplicityAboveDegreePlusOne) {
    SurfaceData d = bicubic();
    d.count[1] = 5;
    d.points.clear();
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 4; ++i)
            d.points.push_back({double(i), double(j), 0.0});
    d.knots[1] = {0, 0, 0, 0, 0, 1, 1, 1, 1};
    expectError(d, SurfaceErrorCode::KnotMultiplicity, "at most 4 allowed for an end knot");
}

TEST(Validation, EmptyDomain) {
    SurfaceData d;
    d.degree[0] = 2;
    d.degree[1] = 1;
    d.count[0] = 3;
    d.count[1] = 2;
    d.knots[0] = {0, 1, 2, 2, 3, 4}; // domain [knots[2], knots[3]] = [2, 2]
    d.knots[1] = {0, 0, 1, 1};
    d.points.assign(6, glm::dvec3(0.0));
    expectError(d, SurfaceErrorCode::EmptyDomain, "domain [2, 2] is empty");
}

TEST(Validation, NonPositiveWeight) {
    SurfaceData d = bicubic();
    d.weights.assign(16, 1.0);
    d.weights[5] = 0.0;
    expectError(d, SurfaceErrorCode::NonPositiveWeight, "control point 5 is 0");
    d.weights[5] = -2.0;
    expectError(d, SurfaceErrorCode::NonPositiveWeight, "must be > 0");
}

TEST(Validation, WeightCount) {
    SurfaceData d = bicubic();
    d.weights.assign(15, 1.0);
    expectError(d, SurfaceErrorCode::WeightCount, "15 weights for 16 control points");
}

TEST(Validation, NonFiniteValues) {
    SurfaceData d = bicubic();
    d.points[3].y = std::nan("");
    expectError(d, SurfaceErrorCode::NonFinite, "control point 3 is not finite");
    d = bicubic();
    d.knots[0][7] = INFINITY;
    expectError(d, SurfaceErrorCode::NonFinite, "knot 7 of vector u");
    d = bicubic();
    d.weights.assign(16, 1.0);
    d.weights[0] = INFINITY;
    expectError(d, SurfaceErrorCode::NonFinite, "weight of control point 0");
}

TEST(Validation, EditsKeepTheSurfaceValid) {
    BSplineSurface s;
    EXPECT_THROW(s.setPoint(0, 0, {0, NAN, 0}), core::Error);
    EXPECT_THROW(s.setWeight(1, 1, 0.0), core::Error);
    EXPECT_FALSE(s.isRational());
    s.setWeight(1, 1, 2.0);
    EXPECT_TRUE(s.isRational());
    EXPECT_EQ(s.weight(1, 1), 2.0);
    EXPECT_EQ(s.weight(0, 0), 1.0);
}
