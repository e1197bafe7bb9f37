#include "patchwork/render/PatchPieces.h"

#include "patchwork/core/SurfaceEdits.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace render {

namespace {

glm::dvec3 normalAt(const core::BSplineSurface& s, core::EvaluatorKind kind, double u, double v) {
    return core::unitNormal(kind, s, u, v, core::evaluate(kind, s, u, v));
}

// Where to split a region along `dir`: at a crease inside it (an interior knot of multiplicity
// >= degree, where the surface is only C0 and Newton cannot cross), the one nearest the middle;
// otherwise in the middle. Pieces then never straddle a crease.
double splitValue(const core::BSplineSurface& net, core::ParamDir dir, double lo, double hi,
                  bool* crease = nullptr) {
    const double middle = 0.5 * (lo + hi);
    double best = middle, distance = INFINITY;
    for (const auto& run : core::knotRuns(net.knots(dir)))
        if (run.value > lo && run.value < hi && run.multiplicity >= net.degree(dir) &&
            std::abs(run.value - middle) < distance) {
            best = run.value;
            distance = std::abs(run.value - middle);
        }
    if (crease)
        *crease = distance < INFINITY;
    return best;
}

PatchPiece makePiece(const core::BSplineSurface& net, double u0, double u1, double v0, double v1,
                     int depth, int refinementLevels) {
    PatchPiece p{u0, u1, v0, v1, {}, depth, net.points(), {}};
    for (const auto& q : net.points())
        p.bounds.add(q);
    if (refinementLevels > 0) {
        const double um = splitValue(net, core::ParamDir::U, u0, u1);
        const double vm = splitValue(net, core::ParamDir::V, v0, v1);
        const double us[3] = {u0, um, u1}, vs[3] = {v0, vm, v1};
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i)
                p.children.push_back(
                    makePiece(core::extractRegion(net, us[i], us[i + 1], vs[j], vs[j + 1]), us[i],
                              us[i + 1], vs[j], vs[j + 1], depth + 1, refinementLevels - 1));
    }
    return p;
}

void split(const core::BSplineSurface& piece, core::EvaluatorKind kind,
           const SubdivisionSettings& settings, int depth, std::vector<PatchPiece>& out) {
    const auto [u0, u1] = piece.domain(core::ParamDir::U);
    const auto [v0, v1] = piece.domain(core::ParamDir::V);
    const double um = splitValue(piece, core::ParamDir::U, u0, u1);
    const double vm = splitValue(piece, core::ParamDir::V, v0, v1);
    const double us[3] = {u0, um, u1}, vs[3] = {v0, vm, v1};
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            // Each child is extracted from its parent, so nets shrink with the regions.
            const core::BSplineSurface child =
                core::extractRegion(piece, us[i], us[i + 1], vs[j], vs[j + 1]);
            bool creaseU = false, creaseV = false;
            splitValue(child, core::ParamDir::U, us[i], us[i + 1], &creaseU);
            splitValue(child, core::ParamDir::V, vs[j], vs[j + 1], &creaseV);
            const bool crease = creaseU || creaseV; // a crease inside: never flat
            if (depth < settings.maxDepth &&
                (crease ||
                 !isFlat(child, kind, us[i], us[i + 1], vs[j], vs[j + 1], settings.flatness))) {
                split(child, kind, settings, depth + 1, out);
                continue;
            }
            out.push_back(makePiece(child, us[i], us[i + 1], vs[j], vs[j + 1], depth,
                                    settings.refinementLevels));
        }
}

} // namespace

bool isFlat(const core::BSplineSurface& s, core::EvaluatorKind kind, double u0, double u1,
            double v0, double v1, double threshold) {
    const glm::dvec3 n00 = normalAt(s, kind, u0, v0), n11 = normalAt(s, kind, u1, v1);
    const glm::dvec3 n10 = normalAt(s, kind, u1, v0), n01 = normalAt(s, kind, u0, v1);
    return glm::dot(n00, n11) > threshold && glm::dot(n10, n01) > threshold;
}

std::vector<PatchPiece> subdividePatch(const core::BSplineSurface& surface,
                                       core::EvaluatorKind evaluator,
                                       const SubdivisionSettings& settings) {
    std::vector<PatchPiece> pieces;
    split(core::clamped(surface), evaluator, settings, 1, pieces);
    return pieces;
}

size_t refinementCount(const std::vector<PatchPiece>& pieces) {
    size_t n = 0;
    for (const auto& p : pieces)
        n += p.children.size() + refinementCount(p.children);
    return n;
}

} // namespace render
