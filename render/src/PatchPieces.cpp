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

// Weights w(i, j) = a(i) b(j), as surfaces of revolution and extrusions have: then each row
// of the net is one rational curve with the same weights in every row.
bool separableWeights(const core::BSplineSurface& net) {
    const int nu = net.count(core::ParamDir::U), nv = net.count(core::ParamDir::V);
    const double w00 = net.weight(0, 0);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const double product = net.weight(i, 0) * net.weight(0, j);
            if (std::abs(net.weight(i, j) * w00 - product) > 1e-12 * product)
                return false;
        }
    return true;
}

// The generators of the piece's tangent directions: S_u is a non-negative combination of the
// u-differences of the net (consecutive ones for polynomial nets; for rational ones every
// P(k, l) - P(i, j) with k > i, or with separable weights every P(k, j) - P(i, j): a rational
// curve's derivative is a non-negative combination of its control points' forward
// differences, Floater 1992), likewise S_v; so every normal S_u x S_v is a non-negative
// combination of the generators' cross products. Their cone bounds the normals.
void computeNormalCone(PatchPiece& piece, const core::BSplineSurface& net) {
    const int nu = net.count(core::ParamDir::U), nv = net.count(core::ParamDir::V);
    std::vector<glm::dvec3> alongU, alongV;
    auto add = [](std::vector<glm::dvec3>& out, const glm::dvec3& d) {
        if (glm::length(d) > 0) // coincident points (collapsed edges) add nothing
            out.push_back(glm::normalize(d));
    };
    if (!net.isRational()) {
        for (int j = 0; j < nv; ++j)
            for (int i = 0; i < nu; ++i) {
                if (i + 1 < nu)
                    add(alongU, net.point(i + 1, j) - net.point(i, j));
                if (j + 1 < nv)
                    add(alongV, net.point(i, j + 1) - net.point(i, j));
            }
    } else if (separableWeights(net)) {
        for (int j = 0; j < nv; ++j)
            for (int i = 0; i < nu; ++i) {
                for (int k = i + 1; k < nu; ++k)
                    add(alongU, net.point(k, j) - net.point(i, j));
                for (int l = j + 1; l < nv; ++l)
                    add(alongV, net.point(i, l) - net.point(i, j));
            }
    } else {
        for (int j = 0; j < nv; ++j)
            for (int i = 0; i < nu; ++i)
                for (int l = 0; l < nv; ++l)
                    for (int k = 0; k < nu; ++k) {
                        if (k > i)
                            add(alongU, net.point(k, l) - net.point(i, j));
                        if (l > j)
                            add(alongV, net.point(k, l) - net.point(i, j));
                    }
    }
    std::vector<glm::dvec3> normals;
    normals.reserve(alongU.size() * alongV.size());
    glm::dvec3 sum(0.0);
    for (const auto& a : alongU)
        for (const auto& b : alongV) {
            const glm::dvec3 c = glm::cross(a, b);
            const double length = glm::length(c);
            if (!(length > 0))
                return; // parallel generators: no cone
            normals.push_back(c / length);
            sum += c / length;
        }
    if (normals.empty() || !(glm::length(sum) > 0))
        return;
    const glm::dvec3 axis = glm::normalize(sum);
    double minCos = 1.0;
    for (const auto& n : normals)
        minCos = std::min(minCos, glm::dot(n, axis));
    if (!(minCos > 0))
        return; // a cone of 90 degrees or more certifies nothing
    piece.normalAxis = axis;
    // |d . axis| > sin(half-angle) keeps d . n away from 0 for every n in the cone; a small
    // margin covers rounding in the generators.
    piece.normalSine = std::sqrt(std::max(0.0, 1.0 - minCos * minCos)) + 1e-9;
}

PatchPiece makePiece(const core::BSplineSurface& net, double u0, double u1, double v0, double v1,
                     int depth, int refinementLevels) {
    PatchPiece p;
    p.u0 = u0;
    p.u1 = u1;
    p.v0 = v0;
    p.v1 = v1;
    p.depth = depth;
    p.hull = net.points();
    computeNormalCone(p, net);
    const int du = net.degree(core::ParamDir::U), dv = net.degree(core::ParamDir::V);
    if (net.count(core::ParamDir::U) == du + 1 && net.count(core::ParamDir::V) == dv + 1) {
        p.bezierDegree[0] = du;
        p.bezierDegree[1] = dv;
        p.weights = net.weights();
    }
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

bool PatchPiece::singleRootFor(const glm::dvec3& d) const {
    return std::abs(glm::dot(d, normalAxis)) > normalSine;
}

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

PatchPiece wholePatchPiece(const core::BSplineSurface& surface) {
    const core::BSplineSurface net = core::clamped(surface);
    const auto [u0, u1] = net.domain(core::ParamDir::U);
    const auto [v0, v1] = net.domain(core::ParamDir::V);
    return makePiece(net, u0, u1, v0, v1, 0, 0);
}

size_t refinementCount(const std::vector<PatchPiece>& pieces) {
    size_t n = 0;
    for (const auto& p : pieces)
        n += p.children.size() + refinementCount(p.children);
    return n;
}

} // namespace render
