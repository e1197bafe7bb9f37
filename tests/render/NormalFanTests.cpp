// A piece's normal fan (PatchPiece::normalFan) sharpens its round normal cone: a direction it
// keeps off every tangent plane must be off every normal the piece has (checked on the actual
// normals of random polynomial and rational nets, and on the generators' cross products), and
// where the round cone is too wide the fan must prove single roots and exits that analytic
// truth confirms: on the parabolic cylinder z = x^2, whose normals all lie in one plane.
#include "QuadraticGraphs.h"

#include "patchwork/core/BezierPatch.h"
#include "patchwork/render/NewtonIntersector.h"
#include "patchwork/render/PatchPieces.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace render;
using namespace render_test;

namespace {

SubdivisionSettings oneSplit() {
    SubdivisionSettings s;
    s.maxDepth = 1; // the four quarters of the patch, whatever their flatness
    return s;
}

glm::dvec3 randomDirection(std::mt19937& random) {
    std::normal_distribution<double> normal;
    for (;;) {
        const glm::dvec3 d(normal(random), normal(random), normal(random));
        if (glm::length(d) > 1e-3)
            return glm::normalize(d);
    }
}

// The round cone's own verdicts, to tell where only the fan proves something.
bool coneKeepsOff(const PatchPiece& piece, const glm::dvec3& d) {
    const PatchPiece::NormalCone cone = piece.normalCone();
    return std::abs(glm::dot(d, cone.axis)) > cone.sine;
}
bool coneKeepsOnOneSide(const PatchPiece& piece, const glm::dvec3& d, const glm::dvec3& side) {
    const PatchPiece::NormalCone cone = piece.normalCone();
    const double alongD = glm::dot(d, cone.axis), alongSide = glm::dot(side, cone.axis);
    return std::abs(alongD) > cone.sine && std::abs(alongSide) > cone.sine &&
           (alongD > 0) == (alongSide > 0);
}

// The piece's normals S_s x S_t on a grid (zero ones at collapsed points left out).
std::vector<glm::dvec3> sampledNormals(const PatchPiece& piece) {
    std::vector<glm::dvec3> normals;
    for (int j = 0; j <= 24; ++j)
        for (int i = 0; i <= 24; ++i) {
            const core::SurfacePoint p = core::evaluateBezier(piece.net, i / 24.0, j / 24.0);
            const glm::dvec3 n = glm::cross(p.du, p.dv);
            if (glm::length(n) > 1e-12)
                normals.push_back(glm::normalize(n));
        }
    return normals;
}

// For a polynomial net: the cross products of its u and v control point differences, which
// every normal is a non-negative combination of.
std::vector<glm::dvec3> generatorProducts(const PatchPiece& piece) {
    const int nu = piece.net.du + 1, nv = piece.net.dv + 1;
    auto point = [&](int i, int j) { return piece.net.points[i + j * nu]; };
    std::vector<glm::dvec3> alongU, alongV, products;
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            if (i + 1 < nu)
                alongU.push_back(point(i + 1, j) - point(i, j));
            if (j + 1 < nv)
                alongV.push_back(point(i, j + 1) - point(i, j));
        }
    for (const glm::dvec3& a : alongU)
        for (const glm::dvec3& b : alongV)
            if (glm::length(glm::cross(a, b)) > 0)
                products.push_back(glm::normalize(glm::cross(a, b)));
    return products;
}

// All of `vectors` strictly on one side of the plane normal to d, the same side as `sign`.
bool allOnSide(const std::vector<glm::dvec3>& vectors, const glm::dvec3& d, double sign) {
    for (const glm::dvec3& v : vectors)
        if (!(sign * glm::dot(d, v) > 0))
            return false;
    return true;
}

} // namespace

TEST(NormalFans, KeepEveryNormalOfThePieceOnTheSideTheySay) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-0.08, 0.08), weight(0.4, 2.5);
    int fans = 0, provedOff = 0, provedOnlyByFan = 0, provedOneSide = 0;
    for (int net = 0; net < 60; ++net) {
        const bool rational = net % 3 == 2;
        const double bend = 0.2 + 0.6 * (net % 5) / 4.0; // gently to strongly curved
        const double ax = bend * jitter(random) * 12, ay = bend * jitter(random) * 12;
        core::BSplineSurface s;
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                const double x = i / 3.0 + jitter(random), y = j / 3.0 + jitter(random);
                s.setPoint(i, j, {x, y, ax * x * x + ay * y * y + bend * jitter(random)});
                if (rational)
                    s.setWeight(i, j, weight(random));
            }
        const PatchPieces pieces = subdividePatch(s, oneSplit());
        for (const PatchPiece& piece : pieces.pieces) {
            const PatchPiece::NormalFan* fan = piece.normalFan();
            ASSERT_EQ(fan != nullptr, piece.normalCone().sine < 1); // a fan where a cone is
            if (!fan)
                continue;
            ASSERT_GT(fan->count, 0);
            ++fans;
            const std::vector<glm::dvec3> normals = sampledNormals(piece);
            const std::vector<glm::dvec3> products =
                rational ? std::vector<glm::dvec3>{} : generatorProducts(piece);
            for (int k = 0; k < 400; ++k) {
                const glm::dvec3 d = randomDirection(random);
                if (fan->keepsOff(d)) {
                    ++provedOff;
                    provedOnlyByFan += !coneKeepsOff(piece, d);
                    const double sign = glm::dot(d, normals[0]) > 0 ? 1.0 : -1.0;
                    ASSERT_TRUE(allOnSide(normals, d, sign)) << "net " << net;
                    ASSERT_TRUE(allOnSide(products, d, sign)) << "net " << net;
                }
                const glm::dvec3 side = randomDirection(random);
                if (fan->keepsOnOneSide(d, side)) {
                    ++provedOneSide;
                    const double sign = glm::dot(d, normals[0]) > 0 ? 1.0 : -1.0;
                    ASSERT_TRUE(allOnSide(normals, d, sign) && allOnSide(normals, side, sign))
                        << "net " << net;
                    ASSERT_TRUE(allOnSide(products, d, sign) && allOnSide(products, side, sign))
                        << "net " << net;
                }
            }
        }
    }
    EXPECT_GT(fans, 150);
    EXPECT_GT(provedOff, 5000);
    EXPECT_GT(provedOnlyByFan, 500) << "the fan is no tighter than the round cone";
    EXPECT_GT(provedOneSide, 1000);
}

// z = x^2 over [-1, 1]^2: every normal lies in the xz-plane, up to 63 degrees from z. The round
// cone of a quarter is some 32 degrees wide all round, so it gives up on rays tilted further
// than 58 degrees from its axis; the fan is a sliver in the xz-plane, and a ray tilted along
// the cylinder (towards y) stays off every tangent plane at any tilt short of 90 degrees.
TEST(NormalFans, ProveSingleRootsAndExitsOnAParabolicCylinderWhereTheRoundConeCannot) {
    constexpr double a = 1, b = 0, x0 = -1, y0 = -1, w = 2;
    const core::BSplineSurface cylinder = quadraticGraph(a, b, x0, y0, w);
    const PatchPieces pieces = subdividePatch(cylinder, oneSplit());
    ASSERT_EQ(pieces.size(), 4u);
    NewtonSettings settings;
    settings.tolerance = 1e-10;
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(0, 1);
    int singleOnlyByFan = 0, twoRoots = 0, exitsOnlyByFan = 0, exits = 0;
    for (const PatchPiece& piece : pieces.pieces) {
        // The piece's square (the patch's parameters run over [0, 1]^2 linearly in x and y).
        const double xLo = x0 + w * piece.u0, xHi = x0 + w * piece.u1;
        const double yLo = y0 + w * piece.v0, yHi = y0 + w * piece.v1;
        for (int k = 0; k < 3000; ++k) {
            // Down onto the piece, tilted up to 85 degrees towards y (along the cylinder); and
            // every fourth ray along a chord of the parabola inside the piece, across the
            // cylinder, so it meets the piece twice.
            glm::dvec3 d, origin;
            if (k % 4 == 0) {
                const double x1 = xLo + (xHi - xLo) * unit(random);
                const double x2 = xLo + (xHi - xLo) * unit(random);
                const double y = yLo + 0.1 + (yHi - yLo - 0.2) * unit(random);
                d = glm::normalize(glm::dvec3(1, 0.05 * (unit(random) - 0.5), x1 + x2));
                const double start = xLo - 0.5; // on the chord's line z = (x1 + x2) x - x1 x2
                origin = {start, y, (x1 + x2) * start - x1 * x2};
            } else {
                const glm::dvec3 target(xLo + (xHi - xLo) * unit(random),
                                        yLo + (yHi - yLo) * unit(random), 0);
                const double tilt = 85 * unit(random) * M_PI / 180;
                const double azimuth = M_PI / 2 + 0.3 * (unit(random) - 0.5);
                d = {std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth),
                     -std::cos(tilt)};
                origin = glm::dvec3(target.x, target.y, a * target.x * target.x + 0.5) - 3.0 * d;
            }
            const std::vector<double> roots = graphRoots(a, b, xLo, xHi, yLo, yHi, origin, d);
            twoRoots += roots.size() > 1;
            if (piece.singleRootFor(d)) {
                ASSERT_LE(roots.size(), 1u) << "a ray proved to meet the piece once meets it twice";
                singleOnlyByFan += !coneKeepsOff(piece, d);
            }
            // The piece search (its proofs now use the fan) finds the analytic nearest root.
            const NewtonResult r =
                intersectPiece(cylinder, core::EvaluatorKind::DeBoor, piece,
                               PlaneRay(core::Ray{origin, d}), 0, INFINITY, settings);
            ASSERT_EQ(r.hit, !roots.empty());
            if (r.hit) {
                // The tolerance is a distance from the surface: along a grazing ray it is
                // 1 / cos(angle) times longer.
                const double nearest = *std::min_element(roots.begin(), roots.end());
                const double x = origin.x + nearest * d.x;
                const double rise =
                    std::abs(glm::dot(d, glm::normalize(glm::dvec3(-2 * a * x, 0, 1))));
                EXPECT_NEAR(r.t, nearest, 1e-9 + 1e-9 / rise);
            }
        }
        // Rays leaving the piece from H, from either side: where the fan proves the exit, the
        // ray meets the piece nowhere beyond its start.
        for (int k = 0; k < 3000; ++k) {
            const double u = piece.u0 + (piece.u1 - piece.u0) * unit(random);
            const double v = piece.v0 + (piece.v1 - piece.v0) * unit(random);
            const double x = x0 + w * u, y = y0 + w * v;
            const glm::dvec3 h(x, y, a * x * x);
            glm::dvec3 side = glm::normalize(glm::dvec3(-2 * a * x, 0, 1));
            if (k % 2)
                side = -side;
            glm::dvec3 d = randomDirection(random);
            if (glm::dot(d, side) < 0)
                d = -d;
            if (!piece.leavesForGood(d, side, u, v))
                continue;
            ++exits;
            exitsOnlyByFan += !coneKeepsOnOneSide(piece, d, side);
            const glm::dvec3 origin = h + 1e-7 * side;
            ASSERT_TRUE(graphRoots(a, b, xLo, xHi, yLo, yHi, origin, d).empty())
                << "a ray proved to leave for good meets the piece again";
        }
    }
    EXPECT_GT(singleOnlyByFan, 1000) << "the fan proves no more single roots than the cone";
    EXPECT_GT(twoRoots, 50) << "no ray met a piece twice: the single-root proof was not tested";
    EXPECT_GT(exits, 1000);
    EXPECT_GT(exitsOnlyByFan, 300) << "the fan proves no more exits than the cone";
}
