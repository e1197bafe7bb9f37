// Knot insertion, degree elevation, region extraction and domain extension leave the surface unchanged.
#include "TestSurfaces.h"

#include "patchwork/core/Bounds.h"
#include "patchwork/core/SurfaceEdits.h"

#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

using namespace core;
using namespace testing_support;

namespace {

// Max distance between a and b at `samples` random (u, v), relative to the net size.
double maxDeviation(const BSplineSurface& a, const BSplineSurface& b, std::mt19937& rng,
                    int samples = 1000) {
    double worst = 0;
    for (int n = 0; n < samples; ++n) {
        const auto [u, v] = randomParameters(rng, a);
        worst = std::max(
            worst, distance(evaluateDeBoor(a, u, v).position, evaluateDeBoor(b, u, v).position));
    }
    return worst / netScale(a);
}

RandomSurfaceOptions variant(int k) {
    return {k % 2 == 1, k % 3 != 2, k % 4 == 3};
}

} // namespace

TEST(KnotInsertion, LeavesTheSurfaceUnchanged) {
    std::mt19937 rng(11);
    for (int k = 0; k < 60; ++k) {
        const int du = 1 + k % kMaxDegree, dv = 1 + (k / 3) % kMaxDegree;
        const BSplineSurface s = randomSurface(rng, du, dv, variant(k));
        const ParamDir dir = k % 2 ? ParamDir::V : ParamDir::U;
        const auto [lo, hi] = s.domain(dir);
        const double t = lo + (hi - lo) * std::uniform_real_distribution<double>(0.05, 0.95)(rng);
        const BSplineSurface r = insertKnot(s, dir, t);
        EXPECT_EQ(r.count(dir), s.count(dir) + 1);
        EXPECT_EQ(multiplicity(r.knots(dir), t), multiplicity(s.knots(dir), t) + 1);
        EXPECT_EQ(r.domain(dir), s.domain(dir));
        EXPECT_LT(maxDeviation(s, r, rng), 1e-13) << du << "x" << dv << " case " << k;
    }
}

TEST(KnotInsertion, UpToFullMultiplicityAtAnExistingKnot) {
    std::mt19937 rng(12);
    const BSplineSurface s = randomSurface(rng, 3, 3);
    const double t = s.knots(ParamDir::U)[4]; // first interior knot
    const int have = multiplicity(s.knots(ParamDir::U), t);
    const BSplineSurface r = insertKnot(s, ParamDir::U, t, 3 - have);
    EXPECT_EQ(multiplicity(r.knots(ParamDir::U), t), 3);
    EXPECT_LT(maxDeviation(s, r, rng), 1e-13);
    EXPECT_THROW(insertKnot(r, ParamDir::U, t), core::Error);
}

TEST(KnotInsertion, RefusesOutsideTheDomain) {
    std::mt19937 rng(13);
    const BSplineSurface s = randomSurface(rng, 2, 2);
    const auto [lo, hi] = s.domain(ParamDir::V);
    EXPECT_THROW(insertKnot(s, ParamDir::V, hi + 1), core::Error);
    EXPECT_THROW(insertKnot(s, ParamDir::V, lo - 1), core::Error);
}

TEST(DegreeElevation, LeavesTheSurfaceUnchanged) {
    std::mt19937 rng(14);
    for (int k = 0; k < 96; ++k) { // degrees 1..24 in each direction, all four variants
        const int du = 1 + k % (kMaxDegree - 1), dv = 1 + (k / 2) % (kMaxDegree - 1);
        const BSplineSurface s = randomSurface(rng, du, dv, variant(k));
        const ParamDir dir = k % 2 ? ParamDir::V : ParamDir::U;
        const BSplineSurface e = elevateDegree(s, dir);
        EXPECT_EQ(e.degree(dir), s.degree(dir) + 1);
        EXPECT_EQ(e.domain(dir), s.domain(dir));
        EXPECT_LT(maxDeviation(s, e, rng), 1e-12) << du << "x" << dv << " case " << k;
        // Every distinct knot gains one multiplicity (clamped input keeps its knot values).
        if (variant(k).clampedKnots) {
            const auto before = knotRuns(s.knots(dir)), after = knotRuns(e.knots(dir));
            ASSERT_EQ(before.size(), after.size());
            for (size_t r = 0; r < before.size(); ++r)
                EXPECT_EQ(after[r].multiplicity, before[r].multiplicity + 1);
        }
    }
}

TEST(DegreeElevation, RefusedAtTheMaximumDegree) {
    std::mt19937 rng(15);
    const BSplineSurface s = randomSurface(rng, kMaxDegree, 2);
    EXPECT_THROW(elevateDegree(s, ParamDir::U), core::Error);
    EXPECT_NO_THROW(elevateDegree(s, ParamDir::V));
}

TEST(RegionExtraction, PieceEqualsTheSurfaceOnItsRegion) {
    std::mt19937 rng(16);
    for (int k = 0; k < 40; ++k) {
        const int du = 1 + k % kMaxDegree, dv = 1 + (k / 2) % kMaxDegree;
        const BSplineSurface s = randomSurface(rng, du, dv, variant(k));
        auto [ua, va] = randomParameters(rng, s);
        auto [ub, vb] = randomParameters(rng, s);
        if (ua > ub)
            std::swap(ua, ub);
        if (va > vb)
            std::swap(va, vb);
        const BSplineSurface piece = extractRegion(s, ua, ub, va, vb);
        EXPECT_EQ(piece.domain(ParamDir::U), std::make_pair(ua, ub));
        EXPECT_EQ(piece.domain(ParamDir::V), std::make_pair(va, vb));
        double worst = 0;
        for (int n = 0; n < 200; ++n) {
            const auto [u, v] = randomParameters(rng, piece);
            worst = std::max(worst, distance(evaluateDeBoor(s, u, v).position,
                                             evaluateDeBoor(piece, u, v).position));
        }
        EXPECT_LT(worst / netScale(s), 1e-12) << "case " << k;
    }
}

TEST(RegionExtraction, ControlNetBoundsThePiece) {
    std::mt19937 rng(17);
    for (int k = 0; k < 20; ++k) {
        const BSplineSurface s = randomSurface(rng, 3, 2, variant(k));
        const auto [u0, u1] = s.domain(ParamDir::U);
        const auto [v0, v1] = s.domain(ParamDir::V);
        const double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
        const BSplineSurface piece = extractRegion(s, um, u1, v0, vm);
        Bounds box;
        for (const auto& p : piece.points())
            box.add(p);
        for (int n = 0; n < 500; ++n) {
            const auto [u, v] = randomParameters(rng, piece);
            const glm::dvec3 p = evaluateDeBoor(s, u, v).position;
            for (int c = 0; c < 3; ++c) {
                EXPECT_GE(p[c], box.lo[c] - 1e-12);
                EXPECT_LE(p[c], box.hi[c] + 1e-12);
            }
        }
    }
}

TEST(Clamping, UnclampedSurfaceBecomesClampedAndStaysTheSame) {
    std::mt19937 rng(18);
    const BSplineSurface s = randomSurface(rng, 3, 4, {false, false, false});
    const BSplineSurface c = clamped(s);
    for (ParamDir dir : {ParamDir::U, ParamDir::V}) {
        const auto& k = c.knots(dir);
        EXPECT_EQ(multiplicity(k, k.front()), c.degree(dir) + 1);
        EXPECT_EQ(multiplicity(k, k.back()), c.degree(dir) + 1);
    }
    EXPECT_LT(maxDeviation(s, c, rng), 1e-12);
}

TEST(KnotRemoval, UndoesInsertionAndKeepsKnotsTheShapeNeeds) {
    std::mt19937 rng(23);
    for (int k = 0; k < 24; ++k) {
        const BSplineSurface s = randomSurface(rng, 1 + k % 5, 1 + (k / 2) % 4, variant(k));
        for (ParamDir dir : {ParamDir::U, ParamDir::V}) {
            const auto [lo, hi] = s.domain(dir);
            const double t = lo + 0.4137 * (hi - lo);
            const int times = s.degree(dir) - multiplicity(s.knots(dir), t);
            if (times < 1)
                continue;
            const BSplineSurface inserted = insertKnot(s, dir, t, times);
            const KnotRemoval back = removeKnot(inserted, dir, t, times + 1, 1e-10 * netScale(s));
            EXPECT_EQ(back.removed, times); // all inserted copies, and no more
            EXPECT_EQ(back.surface.knots(dir), s.knots(dir));
            ASSERT_EQ(back.surface.points().size(), s.points().size());
            for (size_t i = 0; i < s.points().size(); ++i)
                EXPECT_LT(distance(back.surface.points()[i], s.points()[i]), 1e-9 * netScale(s));
        }
    }
    // A kink (a knot of full multiplicity with an off-line point) cannot go.
    core::SurfaceData d;
    d.degree[0] = d.degree[1] = 1;
    d.count[0] = 3, d.count[1] = 2;
    d.knots[0] = {0, 0, 0.5, 1, 1};
    d.knots[1] = {0, 0, 1, 1};
    d.points = {{0, 0, 0}, {1, 0, 1}, {2, 0, 0}, {0, 1, 0}, {1, 1, 1}, {2, 1, 0}};
    const BSplineSurface kink(d);
    EXPECT_EQ(removeKnot(kink, ParamDir::U, 0.5, 1, 1e-9).removed, 0);
    d.points[1].z = d.points[4].z = 0; // straightened: now it can
    EXPECT_EQ(removeKnot(BSplineSurface(d), ParamDir::U, 0.5, 1, 1e-9).removed, 1);
}

namespace {

// A second evaluator for the continued surface: de Boor's algorithm on the boundary span's
// polynomial at a parameter outside the domain (extrapolation), in homogeneous coordinates.
glm::dvec4 deBoorAt(int p, const std::vector<double>& U, const std::vector<glm::dvec4>& P, double t) {
    const int n = static_cast<int>(P.size());
    const int k = std::clamp(findSpan(U, p, n, std::clamp(t, U[size_t(p)], U[size_t(n)])), p, n - 1);
    std::vector<glm::dvec4> d(P.begin() + (k - p), P.begin() + k + 1);
    for (int r = 1; r <= p; ++r)
        for (int j = p; j >= r; --j) {
            const int i = k - p + j;
            const double a = (t - U[size_t(i)]) / (U[size_t(i + p + 1 - r)] - U[size_t(i)]);
            d[size_t(j)] = (1 - a) * d[size_t(j - 1)] + a * d[size_t(j)];
        }
    return d[size_t(p)];
}

glm::dvec3 extrapolated(const BSplineSurface& s, double u, double v) {
    std::vector<glm::dvec4> column;
    for (int j = 0; j < s.count(ParamDir::V); ++j) {
        std::vector<glm::dvec4> row;
        for (int i = 0; i < s.count(ParamDir::U); ++i)
            row.emplace_back(s.point(i, j) * s.weight(i, j), s.weight(i, j));
        column.push_back(deBoorAt(s.degree(ParamDir::U), s.knots(ParamDir::U), row, u));
    }
    const glm::dvec4 h = deBoorAt(s.degree(ParamDir::V), s.knots(ParamDir::V), column, v);
    return glm::dvec3(h) / h.w;
}

} // namespace

TEST(DomainExtension, InsideUnchangedOutsideTheBoundarySpansContinued) {
    std::mt19937 rng(17);
    for (int k = 0; k < 48; ++k) {
        const int du = 1 + k % 7, dv = 1 + (k / 2) % 6;
        const BSplineSurface s = randomSurface(rng, du, dv, variant(k));
        const auto [u0, u1] = s.domain(ParamDir::U);
        const auto [v0, v1] = s.domain(ParamDir::V);
        // Far out a random rational net's weights reach 0: continue those a little only.
        const double reach = s.isRational() ? 1e-3 : 1.0;
        const double eu = (k % 3 == 0 ? 1e-5 : 0.1) * reach * (u1 - u0), ev = 0.07 * reach * (v1 - v0);
        const BSplineSurface e = extendedDomain(s, u0 - eu, u1 + eu, v0 - ev, v1 + ev);
        EXPECT_EQ(e.domain(ParamDir::U), std::pair(u0 - eu, u1 + eu));
        EXPECT_EQ(e.domain(ParamDir::V), std::pair(v0 - ev, v1 + ev));
        EXPECT_LT(maxDeviation(s, e, rng), 1e-12) << "inside, case " << k;
        double worst = 0;
        for (int n = 0; n < 200; ++n) { // on the rim the old domain does not cover
            std::uniform_real_distribution<double> side(0, 1);
            const bool low = n % 2 == 0, alongU = n % 4 < 2;
            const double u = alongU ? (low ? u0 - eu * side(rng) : u1 + eu * side(rng))
                                    : u0 + (u1 - u0) * side(rng);
            const double v = alongU ? v0 - ev + (v1 - v0 + 2 * ev) * side(rng)
                                    : (low ? v0 - ev * side(rng) : v1 + ev * side(rng));
            worst = std::max(worst, distance(evaluateDeBoor(e, u, v).position, extrapolated(s, u, v)));
        }
        EXPECT_LT(worst / netScale(s), 1e-10) << "outside, case " << k;
    }
}

TEST(DomainExtension, ACircularCylinderContinuedStaysOnItsCircle) {
    SurfaceData d; // a quarter of the unit cylinder, rational quadratic in u, linear in v
    d.degree[0] = 2;
    d.degree[1] = 1;
    d.count[0] = 3;
    d.count[1] = 2;
    d.knots[0] = {0, 0, 0, 1, 1, 1};
    d.knots[1] = {0, 0, 1, 1};
    for (double z : {0.0, 1.0})
        for (glm::dvec3 p : {glm::dvec3(1, 0, z), glm::dvec3(1, 1, z), glm::dvec3(0, 1, z)})
            d.points.push_back(p);
    const double w = std::sqrt(0.5);
    d.weights = {1, w, 1, 1, w, 1};
    const BSplineSurface e = extendedDomain(BSplineSurface(d), -0.2, 1.2, -0.5, 1.5);
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 4; ++j) {
            const double u = -0.2 + 1.4 * i / 20, v = -0.5 + 2.0 * j / 4;
            const glm::dvec3 p = evaluateDeBoor(e, u, v).position;
            EXPECT_NEAR(std::hypot(p.x, p.y), 1.0, 1e-13) << u;
            EXPECT_NEAR(p.z, v, 1e-13);
        }
    EXPECT_THROW(extendedDomain(BSplineSurface(d), 0.1, 1.2, 0, 1), core::Error); // inside the domain
}
