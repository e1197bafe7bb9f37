#include "patchwork/ui/views/Overlays.h"

#include "patchwork/editor/CameraControl.h"

#include "patchwork/core/KnotVector.h"

#include "patchwork/ui/views/DisplayMeshCache.h"

#include "patchwork/core/Evaluator.h"
#include "patchwork/editor/Document.h"

#include <algorithm>
#include <cmath>

namespace ui {

void addPoint(std::vector<ColoredVertex>& out, const glm::dvec3& p, const glm::vec3& c) {
    out.push_back({float(p.x), float(p.y), float(p.z), c.x, c.y, c.z});
}

void addSegment(LineList& out, const glm::dvec3& a, const glm::dvec3& b, const glm::vec3& c) {
    addPoint(out, a, c);
    addPoint(out, b, c);
}

double gridStep(double radius) {
    return std::pow(10.0, std::floor(std::log10(std::max(radius, 1e-12))));
}

GridPlane gridPlaneOf(editor::StandardView view) {
    switch (view) {
    case editor::StandardView::Front:
        return {1, +1};
    case editor::StandardView::Right:
        return {0, -1};
    default:
        return {2, -1};
    }
}

double sceneGridStep(core::Bounds bounds) {
    if (bounds.empty())
        bounds.add(glm::dvec3(-1.0)), bounds.add(glm::dvec3(1.0));
    return gridStep(std::max(0.5 * glm::length(bounds.extent()), 1e-3));
}

void addGrid(LineList& lines, const core::Bounds& bounds, double radius, GridPlane plane) {
    const double step = gridStep(radius);
    const int n = int(std::ceil(2.0 * radius / step)) + 1;
    const int k0 = plane.normalAxis, a = (k0 + 1) % 3, b = (k0 + 2) % 3; // in-plane axes
    glm::dvec3 c(0.0);
    c[a] = std::round(bounds.center()[a] / step) * step;
    c[b] = std::round(bounds.center()[b] / step) * step;
    c[k0] = plane.side < 0 ? std::min(0.0, bounds.lo[k0]) : std::max(0.0, bounds.hi[k0]);
    glm::dvec3 ea(0.0), eb(0.0);
    ea[a] = step, eb[b] = step;
    for (int k = -n; k <= n; ++k) {
        addSegment(lines, c + double(k) * ea - double(n) * eb, c + double(k) * ea + double(n) * eb,
                   colours::kGrid);
        addSegment(lines, c + double(k) * eb - double(n) * ea, c + double(k) * eb + double(n) * ea,
                   colours::kGrid);
    }
    const double axis = n * step;
    glm::dvec3 o(0.0);
    o[k0] = c[k0];
    addSegment(lines, o, o + glm::dvec3(axis, 0, 0), {0.8f, 0.25f, 0.25f});
    addSegment(lines, o, o + glm::dvec3(0, axis, 0), {0.3f, 0.75f, 0.3f});
    addSegment(lines, o, o + glm::dvec3(0, 0, axis), {0.3f, 0.45f, 0.9f});
}

void addKnotIsolines(LineList& lines, const core::BSplineSurface& s) {
    for (core::ParamDir dir : {core::ParamDir::U, core::ParamDir::V}) {
        const auto other = dir == core::ParamDir::U ? core::ParamDir::V : core::ParamDir::U;
        const auto [lo, hi] = s.domain(other);
        const auto [d0, d1] = s.domain(dir);
        for (const auto& run : core::knotRuns(s.knots(dir))) {
            if (run.value < d0 || run.value > d1)
                continue;
            auto at = [&](double t) {
                return dir == core::ParamDir::U ? core::evaluateDeBoor(s, run.value, t).position
                                                : core::evaluateDeBoor(s, t, run.value).position;
            };
            for (int k = 0; k < kIsolineSamples; ++k)
                addSegment(lines, at(lo + (hi - lo) * k / kIsolineSamples),
                           at(lo + (hi - lo) * (k + 1) / kIsolineSamples), colours::kIsoline);
        }
    }
}

std::vector<glm::vec3> patchEdgePolyline(const core::BSplineSurface& s, int edge) {
    const auto [u0, u1] = s.domain(core::ParamDir::U);
    const auto [v0, v1] = s.domain(core::ParamDir::V);
    std::vector<glm::vec3> points;
    points.reserve(kIsolineSamples + 1);
    for (int k = 0; k <= kIsolineSamples; ++k) {
        const double t = double(k) / kIsolineSamples;
        const double u = edge == 0 ? u0 : edge == 1 ? u1 : u0 + t * (u1 - u0);
        const double v = edge == 2 ? v0 : edge == 3 ? v1 : v0 + t * (v1 - v0);
        points.emplace_back(core::evaluateDeBoor(s, u, v).position);
    }
    return points;
}

void addPolyline(LineList& lines, const std::vector<glm::vec3>& points, const glm::vec3& colour) {
    for (size_t k = 0; k + 1 < points.size(); ++k) // (float -> double -> float is exact)
        addSegment(lines, glm::dvec3(points[k]), glm::dvec3(points[k + 1]), colour);
}

glm::vec3 continuityColour(int continuity) {
    switch (continuity) {
    case 2:
        return {0.2f, 0.85f, 1.0f}; // G2: cyan
    case 1:
        return {0.55f, 0.95f, 0.3f}; // G1: green
    case 0:
        return {1.0f, 0.6f, 0.1f}; // G0: orange, a crease
    default:
        return {1.0f, 0.15f, 0.15f}; // a gap: red
    }
}

void addControlNet(LineList& lines, std::vector<ColoredVertex>& points,
                   const core::BSplineSurface& s, const glm::vec3& colour) {
    const int nu = s.count(core::ParamDir::U), nv = s.count(core::ParamDir::V);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            if (i + 1 < nu)
                addSegment(lines, s.point(i, j), s.point(i + 1, j), colour);
            if (j + 1 < nv)
                addSegment(lines, s.point(i, j), s.point(i, j + 1), colour);
            addPoint(points, s.point(i, j), colour);
        }
}

void addCurve(LineList& lines, std::vector<ColoredVertex>& points, const core::NurbsCurve& curve,
              bool controlPolygon, bool selected) {
    const glm::vec3 colour = selected ? colours::kSelectedCurve : colours::kCurve;
    const auto [t0, t1] = curve.domain();
    std::vector<double> breaks;
    for (const core::KnotRun& run : core::knotRuns(curve.knots()))
        if (run.value >= t0 && run.value <= t1)
            breaks.push_back(run.value);
    glm::dvec3 last = curve.evaluate(t0);
    for (size_t k = 0; k + 1 < breaks.size(); ++k)
        for (int s = 1; s <= kIsolineSamples; ++s) {
            const double t = s == kIsolineSamples
                                 ? breaks[k + 1]
                                 : breaks[k] + (breaks[k + 1] - breaks[k]) * s / kIsolineSamples;
            const glm::dvec3 p = curve.evaluate(t);
            addSegment(lines, last, p, colour);
            last = p;
        }
    if (!controlPolygon)
        return;
    const glm::vec3 net = selected ? colours::kCurrentNet : colours::kNet;
    for (size_t k = 0; k < curve.points().size(); ++k) {
        if (k + 1 < curve.points().size())
            addSegment(lines, curve.points()[k], curve.points()[k + 1], net);
        addPoint(points, curve.points()[k], net);
    }
}

void addWireframe(LineList& lines, const core::TriangleMesh& mesh) {
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        for (int e = 0; e < 3; ++e)
            addSegment(lines, mesh.positions[mesh.indices[t + e]],
                       mesh.positions[mesh.indices[t + (e + 1) % 3]], colours::kIsoline);
}

glm::vec3 depthColour(int depth) {
    // Depth 1 green through yellow and orange to red at kMaxDepthColours and beyond.
    static constexpr glm::vec3 kDepthColours[kMaxDepthColours] = {{0.3f, 0.85f, 0.4f},
                                                                  {0.75f, 0.85f, 0.3f},
                                                                  {0.95f, 0.7f, 0.25f},
                                                                  {0.95f, 0.45f, 0.2f},
                                                                  {0.9f, 0.2f, 0.2f}};
    return kDepthColours[std::clamp(depth, 1, kMaxDepthColours) - 1];
}

void addBoxes(LineList& lines, const render::PatchPieces& pieces) {
    for (const render::PatchPiece& piece : pieces.pieces) {
        const glm::vec3 colour = depthColour(piece.depth);
        const glm::dvec3 lo = piece.bounds.lo, hi = piece.bounds.hi;
        auto corner = [&](int k) {
            return glm::dvec3(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
        };
        for (int k = 0; k < 8; ++k)
            for (int bit : {1, 2, 4})
                if (!(k & bit))
                    addSegment(lines, corner(k), corner(k | bit), colour);
    }
}

void addTrimCurves(LineList& lines, const core::PatchObject& patch, const glm::vec3& colour) {
    for (const core::TrimLoop& loop : patch.trims)
        for (const core::TrimCurve& c : loop.curves) {
            const std::vector<double> breaks = c.spanBreaks();
            auto onSurface = [&](double t) {
                const glm::dvec2 uv = c.evaluate(t);
                return core::evaluateDeBoor(patch.surface, uv.x, uv.y).position;
            };
            // A pcurve a CAD system approximated has hundreds of spans, each nearly straight.
            const int spans = int(breaks.size()) - 1;
            const int samples = std::max(4, kIsolineSamples / std::max(spans, 1));
            glm::dvec3 previous = onSurface(breaks.front());
            for (size_t i = 0; i + 1 < breaks.size(); ++i)
                for (int s = 1; s <= samples; ++s) {
                    const glm::dvec3 next =
                        onSurface(breaks[i] + (breaks[i + 1] - breaks[i]) * s / samples);
                    addSegment(lines, previous, next, colour);
                    previous = next;
                }
        }
}

void buildOverlays(const editor::Document& document, DisplayMeshCache& cache,
                   const OverlayOptions& options, const core::Bounds& bounds, double radius,
                   OverlayGeometry& out) {
    out.lines.clear();
    out.points.clear();
    out.selected.clear();
    out.boxes = 0;
    const core::Scene& scene = document.scene();
    if (options.grid)
        addGrid(out.lines, bounds, radius, options.gridPlane);
    for (const auto& m : scene.meshes)
        if (m.mesh.kind == core::Mesh::Kind::Polyline && document.isVisible(m.id))
            for (size_t k = 0; k + 1 < m.mesh.positions.size(); ++k)
                addSegment(out.lines, m.mesh.positions[k], m.mesh.positions[k + 1],
                           glm::vec3(m.material.diffuse));
    for (const auto& p : scene.patches) {
        if (!document.isVisible(p.id))
            continue;
        if (options.isolines)
            addKnotIsolines(out.lines, p.surface);
        const bool picked = options.allPatches || p.id == document.currentPatch();
        if (options.trimCurves && picked)
            addTrimCurves(out.lines, p, colours::kTrimCurve);
        if (options.controlNet && picked)
            addControlNet(out.lines, out.points, p.surface,
                          p.id == document.currentPatch() ? colours::kCurrentNet : colours::kNet);
        if (options.boxes) {
            const auto& pieces = cache.boxes(p);
            addBoxes(out.lines, pieces);
            out.boxes += pieces.size();
        }
    }
    for (const ContinuityEdgeMark& mark : options.continuityEdges)
        if (const auto* p = document.patch(mark.patch); p && document.isVisible(mark.patch))
            addPolyline(out.lines, cache.edge(*p, mark.edge),
                        mark.highlighted ? glm::vec3(1.0f) : continuityColour(mark.continuity));
    for (const auto& c : scene.curves)
        if (document.isVisible(c.id))
            addCurve(out.lines, out.points, c.curve, options.controlNet,
                     std::find(document.selectedCurves().begin(), document.selectedCurves().end(),
                               c.id) != document.selectedCurves().end());
    for (const auto& ref : document.selectedPoints())
        if (document.isVisible(ref.patch))
            if (const auto q = document.pointPosition(ref))
                addPoint(out.selected, *q, colours::kSelectedPoint);
    if (options.wireframe)
        for (const auto& [id, mesh] : cache.meshes(document))
            addWireframe(out.lines, mesh);
}

} // namespace ui
