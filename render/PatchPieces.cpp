#include "PatchPieces.h"

#include "core/SurfaceEdits.h"

#include <glm/geometric.hpp>

namespace render {

namespace {

glm::dvec3 normalAt(const core::BSplineSurface& s, core::EvaluatorKind kind, double u, double v) {
    return core::unitNormal(kind, s, u, v, core::evaluate(kind, s, u, v));
}

void split(const core::BSplineSurface& piece, core::EvaluatorKind kind,
           const SubdivisionSettings& settings, int depth, std::vector<PatchPiece>& out) {
    const auto [u0, u1] = piece.domain(core::ParamDir::U);
    const auto [v0, v1] = piece.domain(core::ParamDir::V);
    const double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
    const double us[3] = {u0, um, u1}, vs[3] = {v0, vm, v1};
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            // Each child is extracted from its parent, so nets shrink with the regions.
            const core::BSplineSurface child =
                core::extractRegion(piece, us[i], us[i + 1], vs[j], vs[j + 1]);
            if (depth < settings.maxDepth &&
                !isFlat(child, kind, us[i], us[i + 1], vs[j], vs[j + 1], settings.flatness)) {
                split(child, kind, settings, depth + 1, out);
                continue;
            }
            PatchPiece p{us[i], us[i + 1], vs[j], vs[j + 1], {}, depth, child.points()};
            for (const auto& q : child.points())
                p.bounds.add(q);
            out.push_back(p);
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

} // namespace render
