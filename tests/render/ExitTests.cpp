// A shadow ray leaves a surface point H from just off it: PatchPiece::liesBelow proves it
// cannot meet a piece again. Checked against analytic truth: graphs z = c (x^2 + y^2) (bicubic
// nets of the exact quadratic) curving away from the ray and towards it, and the exact rational
// unit sphere from outside and from inside.
#include "QuadraticGraphs.h"
#include "RenderTestSupport.h"

#include "patchwork/core/BezierPatch.h"
#include "patchwork/render/NewtonIntersector.h"
#include "patchwork/render/PatchPieces.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>

using namespace render;
using namespace render_test;

namespace {

constexpr double kTMin = 1e-7; // as the renderer's shadow rays, for a scene of size 1

core::BSplineSurface quadraticGraph(double c, double x0, double y0, double w) {
    return render_test::quadraticGraph(c, c, x0, y0, w);
}

// Unit tangents (e1, e2) completing the unit normal n.
void tangents(const glm::dvec3& n, glm::dvec3& e1, glm::dvec3& e2) {
    e1 = glm::normalize(
        glm::cross(std::abs(n.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0), n));
    e2 = glm::cross(n, e1);
}

constexpr double kElevations[] = {1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 0.1, 0.3, 1.0, 1.5};
// Down to where a deep quarter of a bowl is met again by a ray grazing it.
constexpr double kGrazingElevations[] = {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1, 1.0};

// Every direction leaving the tangent plane at these angles (radians), all round.
template <typename F, size_t N = std::size(kElevations)>
void forEachLeavingDirection(const glm::dvec3& n, F f,
                             const double (&elevations)[N] = kElevations) {
    glm::dvec3 e1, e2;
    tangents(n, e1, e2);
    for (const double elevation : elevations)
        for (int k = 0; k < 24; ++k) {
            const double azimuth = 2 * M_PI * k / 24;
            f(std::cos(elevation) * (std::cos(azimuth) * e1 + std::sin(azimuth) * e2) +
              std::sin(elevation) * n);
        }
}

// The nearest t > 0 where O + t d meets z = c (x^2 + y^2) inside the square, or -1.
double graphRoot(double c, double x0, double y0, double w, const glm::dvec3& o,
                 const glm::dvec3& d) {
    const std::vector<double> roots = render_test::graphRoots(c, c, x0, x0 + w, y0, y0 + w, o, d);
    return roots.empty() ? -1 : *std::min_element(roots.begin(), roots.end());
}

struct GraphPoint {
    glm::dvec3 position, normal; // the normal on the side z grows to
};
GraphPoint graphPoint(double c, double x, double y) {
    return {{x, y, c * (x * x + y * y)}, glm::normalize(glm::dvec3(-2 * c * x, -2 * c * y, 1))};
}

} // namespace

// A dome curves away from every ray leaving its top side: the ray never meets it again (the
// ray's height over the dome is convex in t, positive and rising at t = 0), and the proof
// holds at every angle, however grazing. The dome's whole net rises above the plane at H; only
// the net split at H, where H is a corner of every part, lies below it.
TEST(Exits, ADomeLiesBelowEveryRayLeavingItsTopSide) {
    constexpr double c = -1, x0 = -1, y0 = -1, w = 2;
    const PatchPieces whole = wholePatchPiece(quadraticGraph(c, x0, y0, w));
    const PatchPiece& piece = whole.pieces[0];
    ASSERT_TRUE(piece.hasNet());
    int rays = 0;
    for (const glm::dvec2 st : {glm::dvec2(0.5, 0.5), glm::dvec2(0.2, 0.7), glm::dvec2(0.93, 0.08)})
        for (const double offset : {0.0, 1e-6}) { // from H itself, and from just above it
            const GraphPoint h = graphPoint(c, x0 + w * st.x, y0 + w * st.y);
            const glm::dvec3 origin = h.position + offset * h.normal;
            forEachLeavingDirection(h.normal, [&](const glm::dvec3& d) {
                ASSERT_LT(graphRoot(c, x0, y0, w, origin, d), kTMin) << "the truth";
                EXPECT_TRUE(piece.liesBelow(origin, d, kTMin, h.normal, st.x, st.y))
                    << "H at " << st.x << "," << st.y << ", d " << d.x << " " << d.y << " " << d.z;
                ++rays;
            });
            // Split elsewhere, the parts' nets still rise above H's plane.
            const glm::dvec3 grazing =
                glm::normalize(glm::cross(h.normal, glm::dvec3(0, 1, 0)) + 0.01 * h.normal);
            EXPECT_FALSE(piece.liesBelow(origin, grazing, kTMin, h.normal, 0.5 * st.x, st.y));
        }
    EXPECT_EQ(rays, 3 * 2 * 240);
}

// A bowl curves towards rays leaving its inside: grazing ones meet it again near H. Wherever
// the exact root lies in the piece beyond tMin, the proof must fail, for pieces of every size
// down to 1e-5 (deep quarters), at angles down to 1e-6.
TEST(Exits, ABowlIsNeverProvedMissedByARayThatMeetsItAgain) {
    constexpr double c = 1;
    int meets = 0, proved = 0, missesBesideIt = 0;
    for (const double w : {1.0, 0.1, 0.01, 1e-3, 1e-4, 1e-5}) {
        const double x0 = 0.3 - 0.4 * w, y0 = -0.2 - 0.55 * w; // H at (0.3, -0.2)
        const PatchPieces whole = wholePatchPiece(quadraticGraph(c, x0, y0, w));
        const PatchPiece& piece = whole.pieces[0];
        for (const double offset : {0.0, 1e-6}) {
            const GraphPoint h = graphPoint(c, 0.3, -0.2);
            const glm::dvec3 origin = h.position + offset * h.normal;
            forEachLeavingDirection(
                h.normal,
                [&](const glm::dvec3& d) {
                    const bool below = piece.liesBelow(origin, d, kTMin, h.normal, 0.4, 0.55);
                    if (graphRoot(c, x0, y0, w, origin, d) > kTMin) {
                        ++meets;
                        EXPECT_FALSE(below)
                            << "w " << w << " d " << d.x << " " << d.y << " " << d.z;
                    } else {
                        ++missesBesideIt;
                        proved += below;
                    }
                },
                kGrazingElevations);
        }
    }
    EXPECT_GT(meets, 300); // every size has rays that meet the bowl again
    EXPECT_GT(missesBesideIt, 300);
    // The bowl lies below steep rays: those that leave the piece before it rises to them.
    EXPECT_GT(proved, 100);
}

// The exact rational sphere (positive weights: the parts' ratios bound the height). From
// outside no leaving ray meets a piece again, and the proof holds; from inside every ray meets
// the sphere again at the chord's end, and where that lies well inside the piece, it must fail.
TEST(Exits, TheRationalSphereFromOutsideAndFromInside) {
    const auto scene = loadScene("rational-sphere.s3d"); // unit sphere at the origin
    const PatchPieces pieces = subdividePatch(scene->patches.front().surface, {});
    int outside = 0, inside = 0;
    for (const PatchPiece& piece : pieces.pieces) {
        ASSERT_TRUE(piece.hasNet());
        ASSERT_NE(piece.net.weights, nullptr);
        const glm::dvec3 hPoint = core::evaluateBezier(piece.net, 0.5, 0.5).position;
        const glm::dvec3 n = glm::normalize(hPoint);
        ASSERT_NEAR(glm::length(hPoint), 1.0, 1e-12);
        // How far H lies from the piece's boundary (sampled, so halved below to be safe).
        double toBoundary = INFINITY;
        for (int k = 0; k <= 64; ++k) {
            const double a = k / 64.0;
            for (const glm::dvec2 st :
                 {glm::dvec2(a, 0), glm::dvec2(a, 1), glm::dvec2(0, a), glm::dvec2(1, a)})
                toBoundary = std::min(
                    toBoundary,
                    glm::length(core::evaluateBezier(piece.net, st.x, st.y).position - hPoint));
        }
        for (const double offset : {0.0, 1e-6}) {
            const glm::dvec3 out = hPoint + offset * n;
            forEachLeavingDirection(n, [&](const glm::dvec3& d) {
                EXPECT_TRUE(piece.liesBelow(out, d, kTMin, n, 0.5, 0.5));
                ++outside;
            });
            const glm::dvec3 in = hPoint - offset * n;
            forEachLeavingDirection(-n, [&](const glm::dvec3& d) {
                // |in + t d| = 1: the far root of the chord.
                const double b = glm::dot(in, d), k = glm::dot(in, in) - 1;
                const double t = -b + std::sqrt(b * b - k);
                const glm::dvec3 again = in + t * d;
                if (t > kTMin && glm::length(again - hPoint) < 0.5 * toBoundary) {
                    EXPECT_FALSE(piece.liesBelow(in, d, kTMin, -n, 0.5, 0.5));
                    ++inside;
                }
            });
        }
    }
    EXPECT_GT(outside, 1000);
    EXPECT_GT(inside, 500);
}

// The same proof read backwards settles a hit as the nearest root of its piece: the ray before
// the hit cannot meet a piece lying behind the hit's tangent plane (as the ray comes). A bowl
// seen over its rim is met twice by every low ray that crosses it, so a search that stopped at
// the far root would be caught: every ray, single and in packets, must get the analytic nearer
// root.
TEST(Exits, RaysCrossingABowlGetItsNearerRoot) {
    constexpr double c = 1, x0 = -1, y0 = -1, w = 2;
    auto scene = std::make_shared<core::Scene>();
    scene->addPatch(quadraticGraph(c, x0, y0, w), {});
    const RenderScene rs(scene, GeometrySettings{});
    RayStats stats;
    int crossing = 0;
    for (int a = 0; a < 16; ++a)
        for (int b = 0; b < 16; ++b) {
            core::Ray rays[8];
            double nearer[8];
            for (int k = 0; k < 8; ++k) {
                // From beyond the rim, down at 5 to 40 degrees, towards points inside the bowl.
                const double azimuth = 2 * M_PI * (a * 8 + k) / 128.0;
                const double dip = (5 + 35 * b / 15.0) * M_PI / 180;
                const glm::dvec3 target(0.3 * std::cos(3 * azimuth), 0.3 * std::sin(2 * azimuth),
                                        0.5);
                const glm::dvec3 d(-std::cos(azimuth) * std::cos(dip),
                                   -std::sin(azimuth) * std::cos(dip), -std::sin(dip));
                rays[k] = {target - 4.0 * d, d};
                nearer[k] = graphRoot(c, x0, y0, w, rays[k].origin, d);
            }
            std::optional<Hit> packet[8];
            rs.intersectPacket(rays, 8, 0, INFINITY, packet, stats);
            for (int k = 0; k < 8; ++k) {
                const auto single = rs.intersect(rays[k], 0, INFINITY, stats);
                ASSERT_EQ(single.has_value(), nearer[k] > 0);
                ASSERT_EQ(packet[k].has_value(), nearer[k] > 0);
                if (nearer[k] < 0)
                    continue;
                EXPECT_NEAR(single->t, nearer[k], 1e-7);
                EXPECT_NEAR(packet[k]->t, nearer[k], 1e-7);
                // The ray goes on and meets the bowl again beyond the nearer root.
                const glm::dvec3 past = rays[k].origin + (nearer[k] + 1e-6) * rays[k].direction;
                crossing += graphRoot(c, x0, y0, w, past, rays[k].direction) > 0;
            }
        }
    EXPECT_GT(crossing, 1000);
    // The whole bowl as one piece, its normal cone far too wide to settle anything: there the
    // first Newton run often reaches the far root, and only the proof (or the quarters) may
    // settle a hit.
    const core::BSplineSurface bowl = quadraticGraph(c, x0, y0, w);
    const PatchPieces whole = wholePatchPiece(bowl);
    NewtonSettings settings;
    settings.tolerance = 1e-9;
    int farFirst = 0;
    for (int a = 0; a < 128; ++a)
        for (int b = 0; b < 16; ++b) {
            const double azimuth = 2 * M_PI * a / 128.0, dip = (5 + 35 * b / 15.0) * M_PI / 180;
            const glm::dvec3 target(0.3 * std::cos(3 * azimuth), 0.3 * std::sin(2 * azimuth), 0.5);
            const glm::dvec3 d(-std::cos(azimuth) * std::cos(dip),
                               -std::sin(azimuth) * std::cos(dip), -std::sin(dip));
            const core::Ray ray{target - 4.0 * d, d};
            const double nearer = graphRoot(c, x0, y0, w, ray.origin, d);
            const PlaneRay planes(ray);
            const NewtonResult r = intersectPiece(bowl, core::EvaluatorKind::DeBoor,
                                                  whole.pieces[0], planes, 0, INFINITY, settings);
            ASSERT_EQ(r.hit, nearer > 0);
            if (r.hit) {
                EXPECT_NEAR(r.t, nearer, 1e-7);
            }
            const NewtonResult first =
                newtonFrom(bowl, core::EvaluatorKind::DeBoor, whole.pieces[0], planes, 0, INFINITY,
                           settings, 0.5, 0.5);
            farFirst += first.hit && first.t > nearer + 1e-6;
        }
    EXPECT_GT(farFirst, 0) << "no ray tested the proof against a far root";
}
