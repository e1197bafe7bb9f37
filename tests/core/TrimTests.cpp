// Trim loops against independent truth: analytic circles (the exact rational circle of the
// format's example), polygons through a textbook crossing-number test, a cubic loop through a
// dense polyline of its own points, islands in holes; and each malformed loop refused.
#include "patchwork/core/Trim.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using core::TrimCurve;
using core::TrimLoop;
using core::TrimRegion;

// The exact rational circle (nine points, degree 2) of centre c, radius r, clockwise.
TrimCurve circle(glm::dvec2 c, double r) {
    const double s = std::sqrt(0.5);
    TrimCurve curve;
    curve.degree = 2;
    curve.knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    const glm::dvec2 offsets[9] = {{1, 0}, {1, -1}, {0, -1}, {-1, -1}, {-1, 0},
                                   {-1, 1}, {0, 1},  {1, 1},  {1, 0}};
    for (int i = 0; i < 9; ++i) {
        curve.points.push_back(c + r * offsets[i]);
        curve.weights.push_back(i % 2 ? s : 1.0);
    }
    return curve;
}

TrimCurve polyline(const std::vector<glm::dvec2>& points) {
    TrimCurve c;
    c.degree = 1;
    c.points = points;
    c.knots.push_back(0);
    for (size_t i = 0; i < points.size(); ++i)
        c.knots.push_back(double(i));
    c.knots.push_back(double(points.size() - 1));
    return c;
}

// The textbook even-odd test (W. R. Franklin's pnpoly), independent of TrimRegion.
bool insidePolygon(const std::vector<glm::dvec2>& p, glm::dvec2 q) {
    bool inside = false;
    for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
        if ((p[i].y > q.y) != (p[j].y > q.y) &&
            q.x < (p[j].x - p[i].x) * (q.y - p[i].y) / (p[j].y - p[i].y) + p[i].x)
            inside = !inside;
    return inside;
}

TEST(TrimCurve, TheRationalCircleLiesOnTheCircle) {
    const TrimCurve c = circle({0.5, 0.5}, 0.25);
    ASSERT_FALSE(core::trimCurveProblem(c));
    for (int i = 0; i <= 1000; ++i)
        EXPECT_NEAR(glm::length(c.evaluate(i / 1000.0) - glm::dvec2(0.5, 0.5)), 0.25, 1e-15);
}

TEST(TrimRegion, ARoundHoleAgreesWithTheCircleOnRandomAndNearPoints) {
    const TrimRegion region({TrimLoop{TrimLoop::Kind::Hole, {circle({0.5, 0.5}, 0.25)}}}, 0, 1, 0,
                            1);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> unit(0, 1), angle(0, 2 * M_PI), near(1e-12, 1e-11);
    for (int k = 0; k < 100000; ++k) {
        const glm::dvec2 q(unit(rng), unit(rng));
        ASSERT_EQ(region.contains(q.x, q.y), glm::length(q - glm::dvec2(0.5)) > 0.25)
            << q.x << " " << q.y;
    }
    for (int k = 0; k < 20000; ++k) { // within 1e-11 of the curve, on both sides
        const double a = angle(rng), r = 0.25 + (k % 2 ? 1 : -1) * near(rng);
        const glm::dvec2 q = glm::dvec2(0.5) + r * glm::dvec2(std::cos(a), std::sin(a));
        ASSERT_EQ(region.contains(q.x, q.y), k % 2 == 1) << "angle " << a;
    }
}

TEST(TrimRegion, PointsLevelWithTheArcsJointsAreRightToo) {
    // At the height of the circle's centre two arcs meet on each side, and at its top and
    // bottom two arcs turn: the half-open rule must count each crossing once.
    const TrimRegion region({TrimLoop{TrimLoop::Kind::Hole, {circle({0.5, 0.5}, 0.25)}}}, 0, 1, 0,
                            1);
    for (double v : {0.5, 0.75, 0.25})
        for (int i = 0; i <= 1000; ++i) {
            const double u = i / 1000.0;
            const double d = std::hypot(u - 0.5, v - 0.5);
            if (std::abs(d - 0.25) < 1e-12)
                continue; // on the curve: either answer
            ASSERT_EQ(region.contains(u, v), d > 0.25) << u << " " << v;
        }
}

TEST(TrimRegion, APolygonOuterLoopAgreesWithTheTextbookTest) {
    std::vector<glm::dvec2> star;
    for (int i = 0; i < 14; ++i) {
        const double a = 2 * M_PI * i / 14, r = i % 2 ? 0.2 : 0.45;
        star.push_back({0.5 + r * std::cos(a), 0.5 + r * std::sin(a)});
    }
    star.push_back(star.front());
    const TrimRegion region({TrimLoop{TrimLoop::Kind::Outer, {polyline(star)}}}, 0, 1, 0, 1);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> unit(0, 1);
    for (int k = 0; k < 100000; ++k) {
        const glm::dvec2 q(unit(rng), unit(rng));
        ASSERT_EQ(region.contains(q.x, q.y), insidePolygon(star, q)) << q.x << " " << q.y;
    }
    // Points within 1e-12 of an edge, off its middle, on the side its normal tells.
    for (size_t i = 0; i + 1 < star.size(); ++i) {
        const glm::dvec2 a = star[i], b = star[i + 1], m = 0.5 * (a + b);
        const glm::dvec2 n = glm::normalize(glm::dvec2(b.y - a.y, a.x - b.x));
        for (double side : {1.0, -1.0}) {
            const glm::dvec2 q = m + side * 1e-12 * n;
            EXPECT_EQ(region.contains(q.x, q.y), insidePolygon(star, q)) << "edge " << i;
        }
    }
}

TEST(TrimRegion, AnIslandInAHoleIsSurfaceAgain) {
    const std::vector<glm::dvec2> square = {{0.05, 0.05}, {0.95, 0.05}, {0.95, 0.95},
                                            {0.05, 0.95}, {0.05, 0.05}};
    const TrimRegion region({TrimLoop{TrimLoop::Kind::Outer, {polyline(square)}},
                             TrimLoop{TrimLoop::Kind::Hole, {circle({0.5, 0.5}, 0.3)}},
                             TrimLoop{TrimLoop::Kind::Outer, {circle({0.5, 0.5}, 0.1)}}},
                            0, 1, 0, 1);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> unit(0, 1);
    for (int k = 0; k < 50000; ++k) {
        const glm::dvec2 q(unit(rng), unit(rng));
        const double d = glm::length(q - glm::dvec2(0.5));
        const bool inSquare = q.x > 0.05 && q.x < 0.95 && q.y > 0.05 && q.y < 0.95;
        ASSERT_EQ(region.contains(q.x, q.y), inSquare && (d > 0.3 || d < 0.1));
    }
}

TEST(TrimRegion, ACubicOuterLoopAgreesWithADensePolylineOfItself) {
    TrimCurve c;
    c.degree = 3;
    c.points = {{0.5, 0.1}, {0.95, 0.1}, {0.9, 0.9}, {0.5, 0.6}, {0.1, 0.9}, {0.05, 0.1},
                {0.5, 0.1}};
    c.knots = core::clampedUniformTrimKnots(3, int(c.points.size()));
    ASSERT_FALSE(core::trimCurveProblem(c));
    const TrimLoop loop{TrimLoop::Kind::Outer, {c}};
    ASSERT_FALSE(core::trimLoopProblem(loop, 0, 1, 0, 1));
    const TrimRegion region({loop}, 0, 1, 0, 1);
    std::vector<glm::dvec2> dense;
    for (int i = 0; i <= 20000; ++i) // chords of ~1.5e-4: within ~1e-8 of the curve
        dense.push_back(c.evaluate(i / 20000.0));
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> unit(0, 1);
    int compared = 0;
    for (int k = 0; k < 10000; ++k) {
        const glm::dvec2 q(unit(rng), unit(rng));
        double nearest = INFINITY; // keep points the polyline's chords cannot misjudge
        for (size_t i = 0; i < dense.size(); i += 5)
            nearest = std::min(nearest, glm::length(dense[i] - q));
        if (nearest < 2e-3)
            continue;
        ++compared;
        ASSERT_EQ(region.contains(q.x, q.y), insidePolygon(dense, q)) << q.x << " " << q.y;
    }
    EXPECT_GT(compared, 7000);
}

TEST(TrimRegion, UntrimmedContainsEverythingAndCrossingsAreFound) {
    const TrimRegion none;
    EXPECT_FALSE(none.trimmed());
    EXPECT_TRUE(none.contains(0.3, 0.3));
    const TrimRegion hole({TrimLoop{TrimLoop::Kind::Hole, {circle({0.5, 0.5}, 0.25)}}}, 0, 1, 0,
                          1);
    // Conservative: never "not crossed" where a curve runs; "not crossed" well away from them.
    EXPECT_TRUE(hole.crossedBy(0.7, 0.8, 0.45, 0.55));   // across the circle's right side
    EXPECT_TRUE(hole.crossedBy(0.74, 0.76, 0.49, 0.51)); // a small square on the curve
    EXPECT_FALSE(hole.crossedBy(0.0, 0.1, 0.0, 0.1));    // a corner, far from it
    EXPECT_FALSE(hole.crossedBy(0.45, 0.55, 0.45, 0.55)); // inside the hole
}

TEST(TrimLoops, MalformedLoopsAreRefusedWithTheReason) {
    TrimCurve open = polyline({{0.2, 0.2}, {0.8, 0.2}, {0.8, 0.8}});
    const auto gap = core::trimLoopProblem(TrimLoop{TrimLoop::Kind::Hole, {open}}, 0, 1, 0, 1);
    ASSERT_TRUE(gap);
    EXPECT_NE(gap->message.find("open"), std::string::npos) << gap->message;
    EXPECT_NE(gap->message.find("gap"), std::string::npos) << gap->message;
    const auto outside = core::trimLoopProblem(
        TrimLoop{TrimLoop::Kind::Hole, {circle({0.9, 0.5}, 0.25)}}, 0, 1, 0, 1);
    ASSERT_TRUE(outside);
    EXPECT_NE(outside->message.find("leaves the domain"), std::string::npos) << outside->message;
    TrimCurve shortKnots = circle({0.5, 0.5}, 0.2);
    shortKnots.knots.pop_back();
    EXPECT_TRUE(core::trimCurveProblem(shortKnots));
    TrimCurve badWeight = circle({0.5, 0.5}, 0.2);
    badWeight.weights[3] = 0;
    ASSERT_TRUE(core::trimCurveProblem(badWeight));
    EXPECT_NE(core::trimCurveProblem(badWeight)->find("> 0"), std::string::npos);
    TrimCurve decreasing = circle({0.5, 0.5}, 0.2);
    std::swap(decreasing.knots[3], decreasing.knots[6]);
    EXPECT_TRUE(core::trimCurveProblem(decreasing));
}

TEST(TrimLoops, CrossingsOfALoopWithItselfOrAnotherAreFoundAndValidLoopsPass) {
    // A figure of eight: a polyline whose third chord crosses its first.
    const TrimLoop eight{TrimLoop::Kind::Hole,
                         {polyline({{0.2, 0.2}, {0.8, 0.8}, {0.8, 0.2}, {0.2, 0.8}, {0.2, 0.2}})}};
    const auto self = core::findTrimCrossing({eight});
    ASSERT_TRUE(self);
    EXPECT_EQ(self->loopA, 0u);
    EXPECT_EQ(self->loopB, 0u);
    // The diagonals (0.2, 0.2)-(0.8, 0.8) and (0.8, 0.2)-(0.2, 0.8) cross at (0.5, 0.5).
    EXPECT_NEAR(self->at.x, 0.5, 1e-9);
    EXPECT_NEAR(self->at.y, 0.5, 1e-9);
    // Two overlapping circles cross at two points; circles side by side or nested do not.
    const TrimLoop a{TrimLoop::Kind::Hole, {circle({0.4, 0.5}, 0.2)}};
    const TrimLoop b{TrimLoop::Kind::Hole, {circle({0.6, 0.5}, 0.2)}};
    const auto both = core::findTrimCrossing({a, b});
    ASSERT_TRUE(both);
    EXPECT_EQ(both->loopA, 0u);
    EXPECT_EQ(both->loopB, 1u);
    // The crossings are at u = 0.5, v = 0.5 +- sqrt(0.2^2 - 0.1^2), on the exact circles.
    EXPECT_NEAR(both->at.x, 0.5, 1e-9);
    EXPECT_NEAR(std::abs(both->at.y - 0.5), std::sqrt(0.03), 1e-9);
    // A cubic loop crossed by a bar off any symmetry: the point reported lies on both loops'
    // curves to 1e-9 (distance to a curve: the nearest of 4,000 samples, refined by golden
    // section in its neighbourhood).
    const core::TrimCurve cubic{3, {0, 0, 0, 0, 1, 1, 1, 1}, {{0.1, 0.1}, {0.9, 0.3}, {0.1, 0.6}, {0.8, 0.9}}, {}};
    const TrimLoop wave{TrimLoop::Kind::Hole, {cubic, polyline({{0.8, 0.9}, {0.05, 0.9}, {0.05, 0.1}, {0.1, 0.1}})}};
    const TrimLoop bar{TrimLoop::Kind::Hole, {polyline({{0.3, 0.437}, {0.95, 0.437}, {0.95, 0.52}, {0.3, 0.52}, {0.3, 0.437}})}};
    const auto cut = core::findTrimCrossing({wave, bar});
    ASSERT_TRUE(cut);
    auto distance = [](const TrimLoop& loop, glm::dvec2 p) {
        double best = 1e9;
        for (const core::TrimCurve& c : loop.curves) {
            const auto [t0, t1] = c.domain();
            const int n = 4000;
            int k = 0;
            for (int i = 1; i <= n; ++i)
                if (glm::length(c.evaluate(t0 + (t1 - t0) * i / n) - p) <
                    glm::length(c.evaluate(t0 + (t1 - t0) * k / n) - p))
                    k = i;
            double lo = t0 + (t1 - t0) * std::max(0, k - 1) / n, hi = t0 + (t1 - t0) * std::min(n, k + 1) / n;
            for (int i = 0; i < 200; ++i) {
                const double m1 = lo + (hi - lo) * 0.382, m2 = lo + (hi - lo) * 0.618;
                if (glm::length(c.evaluate(m1) - p) < glm::length(c.evaluate(m2) - p))
                    hi = m2;
                else
                    lo = m1;
            }
            best = std::min(best, glm::length(c.evaluate(0.5 * (lo + hi)) - p));
        }
        return best;
    };
    EXPECT_LT(distance(wave, cut->at), 1e-9);
    EXPECT_LT(distance(bar, cut->at), 1e-9);
    const TrimLoop apart{TrimLoop::Kind::Hole, {circle({0.8, 0.5}, 0.19)}};
    const TrimLoop inner{TrimLoop::Kind::Outer, {circle({0.4, 0.5}, 0.1)}};
    EXPECT_FALSE(core::findTrimCrossing({a, apart, inner}));
    // A many-cornered polygon and a circle passing close to each other (1e-6) without touching.
    std::vector<glm::dvec2> square = {{0.1, 0.1}, {0.3, 0.1}, {0.3, 0.3}, {0.1, 0.3}, {0.1, 0.1}};
    const TrimLoop box{TrimLoop::Kind::Hole, {polyline(square)}};
    const TrimLoop near{TrimLoop::Kind::Hole, {circle({0.5, 0.2}, 0.2 - 1e-6)}};
    EXPECT_FALSE(core::findTrimCrossing({box, near}));
}

TEST(TrimShapes, CirclesAndRectanglesAreExactAndOrientedAsAsked) {
    for (bool clockwise : {false, true}) {
        const TrimCurve c = core::trimCircle({0.4, 0.6}, 0.2, clockwise);
        EXPECT_FALSE(core::trimCurveProblem(c));
        for (int k = 0; k <= 200; ++k)
            EXPECT_NEAR(glm::length(c.evaluate(k / 200.0) - glm::dvec2(0.4, 0.6)), 0.2, 1e-15);
        // 128 chords inscribed: area pi r^2 (1 - O(1e-3)), its sign the orientation.
        const double area = core::trimLoopSignedArea({TrimLoop::Kind::Hole, {c}});
        EXPECT_NEAR(std::abs(area), M_PI * 0.04, 2e-3 * M_PI * 0.04);
        EXPECT_EQ(area < 0, clockwise);
        const TrimCurve r = core::trimRectangle({0.1, 0.2}, {0.5, 0.3}, clockwise);
        EXPECT_FALSE(core::trimCurveProblem(r));
        EXPECT_NEAR(core::trimLoopSignedArea({TrimLoop::Kind::Hole, {r}}), clockwise ? -0.04 : 0.04,
                    1e-15);
    }
}

} // namespace

TEST(TrimLoops, APatchsLoopsReportTheirFirstProblemWithLoopAndCurve) {
    const TrimLoop good{TrimLoop::Kind::Hole, {circle({0.3, 0.3}, 0.1)}};
    EXPECT_FALSE(core::trimLoopsProblem({good, good}, 0, 1, 0, 1));
    TrimCurve badWeight = circle({0.7, 0.7}, 0.1);
    badWeight.weights[2] = -1;
    const TrimLoop twoCurves{TrimLoop::Kind::Hole, {polyline({{0.6, 0.6}, {0.8, 0.6}}), badWeight}};
    const auto curveProblem = core::trimLoopsProblem({good, twoCurves}, 0, 1, 0, 1);
    ASSERT_TRUE(curveProblem);
    EXPECT_EQ(curveProblem->loop, 1u);
    ASSERT_TRUE(curveProblem->curve);
    EXPECT_EQ(*curveProblem->curve, 1u);
    EXPECT_EQ(curveProblem->message, *core::trimCurveProblem(badWeight));
    const TrimLoop outside{TrimLoop::Kind::Hole, {circle({0.95, 0.5}, 0.2)}};
    const auto loopProblem = core::trimLoopsProblem({good, good, outside}, 0, 1, 0, 1);
    ASSERT_TRUE(loopProblem);
    EXPECT_EQ(loopProblem->loop, 2u);
    EXPECT_FALSE(loopProblem->curve);
    EXPECT_NE(loopProblem->message.find("leaves the domain"), std::string::npos);
}

TEST(TrimCurves, ClampingKeepsTheCurveAndClampsBothEnds) {
    // A closed uniform cubic (unclamped at both ends) and an unclamped rational quadratic.
    TrimCurve periodic;
    periodic.degree = 3;
    const glm::dvec2 ring[] = {{0.5, 0.2}, {0.8, 0.3}, {0.8, 0.7}, {0.5, 0.8}, {0.2, 0.7}, {0.2, 0.3}};
    for (int i = 0; i < 9; ++i)
        periodic.points.push_back(ring[i % 6]);
    for (int i = 0; i < 13; ++i)
        periodic.knots.push_back(0.1 * i);
    TrimCurve rational;
    rational.degree = 2;
    rational.points = {{0.1, 0.1}, {0.5, 0.9}, {0.9, 0.1}, {0.6, 0.2}};
    rational.weights = {1.0, 3.0, 0.5, 2.0};
    rational.knots = {0.0, 0.5, 1.0, 2.0, 2.5, 4.0, 5.0};
    for (const TrimCurve& original : {periodic, rational}) {
        const TrimCurve c = original.clamped();
        ASSERT_FALSE(core::trimCurveProblem(c));
        const int p = c.degree;
        EXPECT_EQ(std::count(c.knots.begin(), c.knots.end(), c.knots.front()), p + 1);
        EXPECT_EQ(std::count(c.knots.begin(), c.knots.end(), c.knots.back()), p + 1);
        EXPECT_EQ(c.domain(), original.domain());
        EXPECT_EQ(c.weights.empty(), original.weights.empty());
        const auto [t0, t1] = original.domain();
        for (int s = 0; s <= 100; ++s) {
            const double t = t0 + (t1 - t0) * s / 100;
            EXPECT_NEAR(glm::length(c.evaluate(t) - original.evaluate(t)), 0, 1e-13) << t;
        }
        EXPECT_EQ(c.points.front(), c.start()); // clamped: the ends are control points
        EXPECT_NEAR(glm::length(c.points.back() - c.end()), 0, 1e-15);
        EXPECT_EQ(c.clamped(), c); // a clamped curve is its own clamping
        // A piece from inside one span to inside another: the same points, ends clamped.
        const double a = t0 + 0.37 * (t1 - t0), b = t0 + 0.81 * (t1 - t0);
        const TrimCurve piece = original.segment(a, b);
        ASSERT_FALSE(core::trimCurveProblem(piece));
        EXPECT_EQ(piece.domain(), std::make_pair(a, b));
        for (int s = 0; s <= 50; ++s) {
            const double t = a + (b - a) * s / 50;
            EXPECT_NEAR(glm::length(piece.evaluate(t) - original.evaluate(t)), 0, 1e-13) << t;
        }
    }
}

TEST(TrimRegion, PointsWithinTheDistanceOfTheRegionCountOnASurfaceOfAnySpeed) {
    // A round hole of radius 0.25 on a plane stretched 40 x 10 (su, sv): a point at distance d
    // outside the region (inside the hole) counts when d is within 0.92 of the distance asked,
    // not beyond it; measured in world units, so the reach in (u, v) differs between u and v.
    const TrimRegion region({TrimLoop{TrimLoop::Kind::Hole, {circle({0.5, 0.5}, 0.25)}}}, 0, 1, 0, 1);
    const glm::dvec3 su(40, 0, 0), sv(0, 10, 0);
    for (int k = 0; k < 64; ++k) {
        const double a = 2 * M_PI * (k + 0.5) / 64;
        const glm::dvec2 direction(std::cos(a), std::sin(a));
        for (const double depth : {1e-5, 1e-4}) { // into the hole, in (u, v): within the reach cap
            const glm::dvec2 q = glm::dvec2(0.5) + (0.25 - depth) * direction;
            ASSERT_FALSE(region.contains(q.x, q.y));
            // The world distance to the circle on the plane: samples, then golden sections.
            auto distance = [&](double b) {
                const glm::dvec2 d = glm::dvec2(0.5) + 0.25 * glm::dvec2(std::cos(b), std::sin(b)) - q;
                return std::hypot(40 * d.x, 10 * d.y);
            };
            double nearest = 0;
            for (int s = 0; s < 4096; ++s)
                if (distance(2 * M_PI * s / 4096) < distance(nearest))
                    nearest = 2 * M_PI * s / 4096;
            double lo = nearest - 2 * M_PI / 4096, hi = nearest + 2 * M_PI / 4096;
            for (int i = 0; i < 100; ++i) {
                const double m1 = lo + 0.382 * (hi - lo), m2 = lo + 0.618 * (hi - lo);
                (distance(m1) < distance(m2) ? hi : lo) = distance(m1) < distance(m2) ? m2 : m1;
            }
            const double world = distance(0.5 * (lo + hi));
            EXPECT_TRUE(region.containsWithin(q.x, q.y, su, sv, world / 0.9)) << a << " " << depth;
            EXPECT_FALSE(region.containsWithin(q.x, q.y, su, sv, world * 0.5)) << a << " " << depth;
        }
    }
    // No distance, no reach; a vanishing speed (a pole) reaches a thousandth of the domain at most.
    EXPECT_FALSE(region.containsWithin(0.5, 0.5, su, sv, 0));
    EXPECT_FALSE(region.containsWithin(0.5, 0.5, glm::dvec3(1e-12, 0, 0), glm::dvec3(0, 1e-12, 0), 1));
    EXPECT_TRUE(region.containsWithin(0.7495, 0.5, glm::dvec3(1e-12, 0, 0), glm::dvec3(0, 1e-12, 0), 1));
}
