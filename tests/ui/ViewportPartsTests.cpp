// The viewport's parts that need no GL: overlay builders, the display-mesh cache and the drag
// geometry, checked against the model they draw.
#include "patchwork/ui/views/DisplayMeshCache.h"
#include "patchwork/ui/views/DragController.h"
#include "patchwork/ui/views/Gizmo.h"
#include "patchwork/ui/views/Overlays.h"

#include "patchwork/editor/Picking.h"

#include "patchwork/core/Evaluator.h"
#include "patchwork/core/KnotVector.h"
#include "patchwork/editor/Document.h"
#include "patchwork/editor/Editor.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace ui;

namespace {

core::BSplineSurface net(int nu, int nv) {
    core::SurfaceData d;
    d.degree[0] = d.degree[1] = 2;
    d.count[0] = nu;
    d.count[1] = nv;
    d.knots[0] = core::clampedUniformKnots(2, nu);
    d.knots[1] = core::clampedUniformKnots(2, nv);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i)
            d.points.push_back({double(i), double(j), 0.1 * i * j});
    return core::BSplineSurface(d);
}

glm::dvec3 at(const ColoredVertex& v) {
    return {v.x, v.y, v.z};
}

} // namespace

TEST(Overlays, EachViewsGridLiesInItsPlaneBehindTheScene) {
    core::Bounds b;
    b.add({-1.0, 0.5, 0.2}), b.add({3.0, 2.5, 1.7});
    const double radius = 0.5 * glm::length(b.extent());
    EXPECT_EQ(gridStep(radius), 1.0);
    EXPECT_EQ(gridStep(0.03), 0.01);
    struct Case {
        GridPlane plane;
        double expected; // the plane's coordinate
    };
    // Ground at 0 (the scene is above it); front: beyond y's highest; right: x below 0.
    for (const Case& c : {Case{{2, -1}, 0.0}, Case{{1, +1}, 2.5}, Case{{0, -1}, -1.0}}) {
        LineList lines;
        addGrid(lines, b, radius, c.plane);
        ASSERT_GT(lines.size(), 40u);
        size_t inPlane = 0;
        for (size_t k = 0; k + 6 < lines.size(); ++k) // the last six vertices: the axes
            inPlane += std::abs(double(at(lines[k])[c.plane.normalAxis]) - c.expected) < 1e-6;
        EXPECT_EQ(inPlane, lines.size() - 6) << "axis " << c.plane.normalAxis;
    }
}

TEST(Overlays, ControlNetJoinsNeighboursAndMarksEveryPoint) {
    const core::BSplineSurface s = net(5, 4);
    LineList lines;
    std::vector<ColoredVertex> points;
    addControlNet(lines, points, s, colours::kNet);
    EXPECT_EQ(points.size(), 20u);
    EXPECT_EQ(lines.size(), 2u * ((5 - 1) * 4 + 5 * (4 - 1)));
    // Every segment joins two control points one index apart in exactly one direction.
    for (size_t k = 0; k < lines.size(); k += 2) {
        const glm::dvec3 a = at(lines[k]), b = at(lines[k + 1]);
        const double di = std::abs(a.x - b.x), dj = std::abs(a.y - b.y);
        EXPECT_DOUBLE_EQ(di + dj, 1.0);
    }
}

TEST(Overlays, BoxesAreTwelveEdgesOnEachPiecesBounds) {
    const core::BSplineSurface s = net(4, 4);
    const auto pieces = render::subdividePatch(s, {0.8, 2, 0});
    LineList lines;
    addBoxes(lines, pieces);
    ASSERT_EQ(lines.size(), pieces.size() * 24);
    for (size_t b = 0; b < pieces.size(); ++b) {
        const core::Bounds& box = pieces.pieces[b].bounds;
        for (size_t k = b * 24; k < (b + 1) * 24; k += 2) {
            const glm::dvec3 p = at(lines[k]), q = at(lines[k + 1]);
            int changed = 0;
            for (int c = 0; c < 3; ++c) {
                changed += p[c] != q[c];
                for (double v : {p[c], q[c]}) // float storage of the corners
                    EXPECT_TRUE(std::abs(v - box.lo[c]) < 1e-6 || std::abs(v - box.hi[c]) < 1e-6);
            }
            EXPECT_EQ(changed, 1) << "an edge runs along one axis";
        }
    }
}

// An imported assembly's thousands of faces: with the option off, only the current patch's net
// and trims are drawn, and choosing another patch moves them there.
TEST(Overlays, NetsOfOnlyTheCurrentPatchWhenNotAllAreAsked) {
    editor::Document document;
    editor::Editor edits(&document);
    const auto a = edits.addPatch(net(4, 4), "A");
    const auto b = edits.addPatch(net(5, 4), "B");
    ASSERT_TRUE(a.ok() && b.ok());
    DisplayMeshCache cache;
    core::Bounds bounds;
    bounds.add({0, 0, 0}), bounds.add({4, 3, 1});
    OverlayOptions options;
    options.grid = false;
    OverlayGeometry all, current;
    buildOverlays(document, cache, options, bounds, 3, all);
    EXPECT_EQ(all.points.size(), 16u + 20u);
    options.allPatches = false;
    document.setCurrentPatch(*a);
    buildOverlays(document, cache, options, bounds, 3, current);
    EXPECT_EQ(current.points.size(), 16u);
    document.setCurrentPatch(*b);
    buildOverlays(document, cache, options, bounds, 3, current);
    EXPECT_EQ(current.points.size(), 20u);
    for (const ColoredVertex& v : current.points)
        EXPECT_EQ(glm::vec3(v.r, v.g, v.b), colours::kCurrentNet);
}

// A pcurve of many spans (as CAD systems write them) is drawn with fewer samples a span, every
// one on the surface at the curve's point.
TEST(Overlays, TrimCurvesOfManySpansStayOnTheSurfaceWithinABudget) {
    core::PatchObject patch;
    patch.surface = net(5, 5);
    core::TrimCurve circle; // a polygon of 200 straight spans round the domain's middle
    circle.degree = 1;
    for (int k = 0; k <= 200; ++k) {
        const double a = 2 * 3.14159265358979 * k / 200;
        circle.points.push_back({0.5 + 0.3 * std::cos(a), 0.5 + 0.3 * std::sin(a)});
    }
    circle.points.back() = circle.points.front();
    circle.knots = core::clampedUniformTrimKnots(1, int(circle.points.size()));
    patch.trims.push_back({core::TrimLoop::Kind::Outer, {circle}});
    LineList lines;
    addTrimCurves(lines, patch, colours::kTrimCurve);
    EXPECT_EQ(lines.size(), 2u * 200 * 4); // four a span, not kIsolineSamples
    for (size_t k = 0; k < lines.size(); k += 97) {
        const glm::dvec3 p = at(lines[k]);
        double nearest = 1e300;
        for (int s = 0; s <= 16000; ++s) {
            const glm::dvec2 uv = circle.evaluate(double(s) / 16000);
            nearest = std::min(nearest, glm::length(core::evaluateDeBoor(patch.surface, uv.x, uv.y).position - p));
        }
        EXPECT_LT(nearest, 1e-3);
    }
}

TEST(DisplayMeshCache, RebuildsOnlyTheEditedPatch) {
    editor::Document document;
    editor::Editor edits(&document);
    const auto a = edits.addPatch(net(4, 4), "A");
    const auto b = edits.addPatch(net(5, 4), "B");
    ASSERT_TRUE(a.ok() && b.ok());
    DisplayMeshCache cache;
    ASSERT_EQ(cache.meshes(document).size(), 2u);
    const uint64_t va = cache.version(*a), vb = cache.version(*b);
    const auto* p = document.patch(*b);
    const glm::dvec3 q = p->surface.point(1, 1);
    ASSERT_TRUE(edits.moveControlPoints({{*b, 1, 1}}, {q}, {q + glm::dvec3(0, 0, 1)}).ok());
    cache.invalidate(*b); // what the viewport does on patchChanged
    const auto& meshes = cache.meshes(document);
    EXPECT_EQ(cache.version(*a), va);
    EXPECT_NE(cache.version(*b), vb);
    // The rebuilt mesh is the new surface's tessellation.
    const core::TriangleMesh fresh = core::tessellateUniform(document.patch(*b)->surface, 8);
    EXPECT_EQ(meshes.at(*b).positions, fresh.positions);
    document.setVisible(*a, false);
    cache.invalidate(*a);
    EXPECT_EQ(cache.meshes(document).count(*a), 0u);
}

// The continuity overlay's edges are kept per patch: each lies on the exact surface's edge,
// and an edit (invalidate) makes it again from the new surface.
TEST(DisplayMeshCache, KeepsEachPatchEdgeOnTheSurfaceUntilThePatchChanges) {
    DisplayMeshCache cache;
    core::PatchObject patch;
    patch.id = 7;
    patch.surface = net(4, 3);
    for (int edge = 0; edge < 4; ++edge) {
        const std::vector<glm::vec3>& points = cache.edge(patch, edge);
        ASSERT_EQ(int(points.size()), kIsolineSamples + 1);
        const auto [u0, u1] = patch.surface.domain(core::ParamDir::U);
        const auto [v0, v1] = patch.surface.domain(core::ParamDir::V);
        for (int k = 0; k <= kIsolineSamples; k += 8) {
            const double t = double(k) / kIsolineSamples;
            const double u = edge == 0 ? u0 : edge == 1 ? u1 : u0 + t * (u1 - u0);
            const double v = edge == 2 ? v0 : edge == 3 ? v1 : v0 + t * (v1 - v0);
            const glm::dvec3 exact = core::evaluateDeBoor(patch.surface, u, v).position;
            EXPECT_LT(glm::length(glm::dvec3(points[size_t(k)]) - exact), 1e-6);
        }
    }
    const glm::vec3 before = cache.edge(patch, 2)[0]; // the corner (u0, v0)
    patch.surface.setPoint(0, 0, {-1.0, -2.0, 3.0});
    EXPECT_EQ(cache.edge(patch, 2)[0], before); // kept: nothing said the patch changed
    cache.invalidate(patch.id);
    EXPECT_LT(glm::length(glm::dvec3(cache.edge(patch, 2)[0]) - glm::dvec3(-1.0, -2.0, 3.0)),
              1e-6); // a clamped net's corner is on the surface
}

TEST(DragController, MovesInTheViewPlaneOrAlongOneAxis) {
    const core::Camera camera{{0, -10, 0}, {0, 0, 0}, {0, 0, 1}, 40};
    const glm::dvec3 anchor(1, 0, 1);
    const int W = 200, H = 150;
    DragController drag;
    const core::Ray press = camera.ray(120, 40, W, H);
    drag.begin({{1, 0, 0}}, {anchor}, anchor, press);
    const core::Ray now = camera.ray(150, 90, W, H);
    const auto free = drag.delta(camera, now);
    ASSERT_TRUE(free.has_value());
    EXPECT_NEAR(glm::dot(*free, camera.forward()), 0.0, 1e-12); // stays in the plane
    // Independent: both rays meet the plane y = 0 (through the anchor, facing the camera).
    auto onPlane = [](const core::Ray& r) { return r.origin + r.direction * (-r.origin.y / r.direction.y); };
    const glm::dvec3 expected = onPlane(now) - onPlane(press);
    EXPECT_NEAR(glm::length(*free - expected), 0.0, 1e-12);
    drag.setAxis('z');
    const auto alongZ = drag.delta(camera, now);
    EXPECT_EQ(alongZ->x, 0.0);
    EXPECT_EQ(alongZ->y, 0.0);
    EXPECT_NEAR(alongZ->z, expected.z, 1e-12);
    EXPECT_EQ(drag.positions(*alongZ).front(), anchor + *alongZ);
    const int id = drag.id();
    drag.end();
    drag.begin({{1, 0, 0}}, {anchor}, anchor, press);
    EXPECT_NE(drag.id(), id); // the next drag is a new undo step
    // ... and a drag in another view never shares an id with this one (the undo stack would
    // merge them into one step).
    DragController other;
    other.begin(drag.points(), drag.start(), anchor, press);
    EXPECT_NE(other.id(), drag.id());
}

TEST(Gizmo, KeepsItsSizeOnScreenAndOffersOnlyArrowsThatCanBeDragged) {
    core::Camera perspective;
    perspective.eye = {4, -6, 3};
    perspective.target = {0, 0, 0};
    core::Camera top;
    top.eye = {0, 0, 10};
    top.target = {0, 0, 0};
    top.up = {0, 1, 0};
    top.orthographicHeight = 8;
    const glm::dvec3 pivot(0.5, -0.25, 0.75);
    for (const core::Camera& c : {perspective, top}) {
        const Gizmo g = gizmoFor(c, pivot, 600);
        const auto o = editor::projectToWindow(c, pivot, 800, 600);
        ASSERT_TRUE(o);
        int offered = 0;
        for (int k = 0; k < 3; ++k) {
            glm::dvec3 tip = pivot;
            tip[k] += g.length;
            const glm::dvec2 t = *editor::projectToWindow(c, tip, 800, 600);
            const glm::dvec2 onArrow = *o + 0.7 * (t - *o);
            const int picked = pickGizmoAxis(g, c, onArrow, 800, 600);
            offered += picked == k;
            if (picked == k) { // a whole arrow on screen is at most kGizmoPixels long
                EXPECT_LE(glm::length(t - *o), kGizmoPixels + 1e-6);
            }
        }
        // Seen from above, z points at the eye: only x and y can be dragged.
        EXPECT_EQ(offered, c.orthographic() ? 2 : 3);
        EXPECT_EQ(pickGizmoAxis(g, c, *o + glm::dvec2(-60, 70), 800, 600), -1); // beside them
    }
    EXPECT_EQ(snapToGrid({0.26, -0.74, 0.3}, 0.5, {true, true, false}), glm::dvec3(0.5, -0.5, 0.3));
}
