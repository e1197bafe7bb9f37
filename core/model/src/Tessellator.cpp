#include "patchwork/core/Tessellator.h"

#include "patchwork/core/SurfaceEdits.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace core {

std::vector<double> uniformParameters(const BSplineSurface& s, ParamDir dir, int steps) {
    const auto& k = s.knots(dir);
    const int p = s.degree(dir), n = s.count(dir);
    std::vector<double> params;
    for (int i = p; i < n; ++i) {
        if (!(k[i] < k[i + 1]))
            continue;
        for (int step = 0; step < steps; ++step)
            params.push_back(k[i] + (k[i + 1] - k[i]) * step / steps);
    }
    params.push_back(k[n]);
    return params;
}

TriangleMesh tessellateGrid(const BSplineSurface& s, const std::vector<double>& us,
                            const std::vector<double>& vs, EvaluatorKind kind) {
    TriangleMesh mesh;
    const size_t cols = us.size(), rows = vs.size();
    mesh.positions.reserve(cols * rows);
    mesh.normals.reserve(cols * rows);
    mesh.uvs.reserve(cols * rows);
    for (double v : vs)
        for (double u : us) {
            const SurfacePoint sp = evaluate(kind, s, u, v);
            mesh.positions.push_back(sp.position);
            mesh.normals.push_back(unitNormal(kind, s, u, v, sp));
            mesh.uvs.push_back({u, v});
        }
    mesh.indices.reserve((cols - 1) * (rows - 1) * 6);
    for (size_t j = 0; j + 1 < rows; ++j)
        for (size_t i = 0; i + 1 < cols; ++i) {
            const auto a = static_cast<uint32_t>(i + j * cols);
            const auto b = a + 1, c = a + static_cast<uint32_t>(cols), d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
        }
    return mesh;
}

TriangleMesh tessellateUniform(const BSplineSurface& s, int stepsPerSpan, EvaluatorKind kind) {
    return tessellateGrid(s, uniformParameters(s, ParamDir::U, std::max(1, stepsPerSpan)),
                          uniformParameters(s, ParamDir::V, std::max(1, stepsPerSpan)), kind);
}

namespace {

// Sampled deviation of one cell: surface against its two triangles (a, b, d) and (a, d, c), at
// n x n interior parameter points and at the midpoints of its edges.
double sampledCellError(const BSplineSurface& s, EvaluatorKind kind, double u0, double u1, double v0,
                        double v1, const glm::dvec3& p00, const glm::dvec3& p10, const glm::dvec3& p01,
                        const glm::dvec3& p11, int n) {
    double worst = 0;
    auto at = [&](double u, double v) { return evaluate(kind, s, u, v).position; };
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            const double x = (a + 0.5) / n, y = (b + 0.5) / n; // cell-local parameters
            // The triangle under (x, y): below the diagonal (a, b, d), above it (a, d, c).
            const glm::dvec3 flat = y <= x ? p00 + x * (p10 - p00) + y * (p11 - p10)
                                           : p00 + y * (p01 - p00) + x * (p11 - p01);
            worst = std::max(worst,
                             glm::length(at(u0 + x * (u1 - u0), v0 + y * (v1 - v0)) - flat));
        }
    const double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
    return std::max({worst, glm::length(at(um, v0) - 0.5 * (p00 + p10)),
                     glm::length(at(um, v1) - 0.5 * (p01 + p11)),
                     glm::length(at(u0, vm) - 0.5 * (p00 + p01)),
                     glm::length(at(u1, vm) - 0.5 * (p10 + p11))});
}

glm::dvec3 bilinear(const glm::dvec3& c00, const glm::dvec3& c10, const glm::dvec3& c01,
                    const glm::dvec3& c11, double x, double y) {
    return (1 - y) * ((1 - x) * c00 + x * c10) + y * ((1 - x) * c01 + x * c11);
}

} // namespace

CellBound cellDeviationBound(const BSplineSurface& s, double u0, double u1, double v0,
                             double v1) {
    // The cell's Bezier net (a cell never straddles a knot).
    const BSplineSurface net = extractRegion(s, u0, u1, v0, v1);
    const int p = net.degree(ParamDir::U), q = net.degree(ParamDir::V);
    const int nu = net.count(ParamDir::U), nv = net.count(ParamDir::V);
    const glm::dvec3 c00 = net.point(0, 0), c10 = net.point(nu - 1, 0);
    const glm::dvec3 c01 = net.point(0, nv - 1), c11 = net.point(nu - 1, nv - 1);
    // The bilinear patch of the corners is a Bezier patch of degree (p, q) with points at
    // (i / p, j / q) (degree elevation), so for a polynomial net |S - L| <= max |P - L_ij|.
    double offNet = 0, spread = 0, wLo = INFINITY, wHi = 0;
    const glm::dvec3 centre = 0.25 * (c00 + c10 + c01 + c11);
    CellBound bound;
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const glm::dvec3 l = bilinear(c00, c10, c01, c11, double(i) / p, double(j) / q);
            offNet = std::max(offNet, glm::length(net.point(i, j) - l));
            spread = std::max(spread, glm::length(l - centre));
            wLo = std::min(wLo, net.weight(i, j));
            wHi = std::max(wHi, net.weight(i, j));
            if (i > 0 && i + 1 < nu)
                bound.bendU = std::max(bound.bendU, glm::length(net.point(i + 1, j) -
                                                                2.0 * net.point(i, j) +
                                                                net.point(i - 1, j)));
            if (j > 0 && j + 1 < nv)
                bound.bendV = std::max(bound.bendV, glm::length(net.point(i, j + 1) -
                                                                2.0 * net.point(i, j) +
                                                                net.point(i, j - 1)));
        }
    // A rational net weighs its points by w B / W instead of B: the difference moves the point
    // by at most (w_max - w_min) / w_min times the net's spread around its centre.
    const double reparametrisation = net.isRational() ? (wHi - wLo) / wLo * spread : 0.0;
    // The two triangles (a, b, d), (a, d, c) differ from the bilinear patch by at most a
    // quarter of the twist.
    bound.twist = 0.25 * glm::length(c00 - c10 - c01 + c11);
    bound.total = offNet + reparametrisation + bound.twist;
    return bound;
}

double deviationBound(const BSplineSurface& s, const std::vector<double>& us,
                      const std::vector<double>& vs) {
    double worst = 0;
    for (size_t j = 0; j + 1 < vs.size(); ++j)
        for (size_t i = 0; i + 1 < us.size(); ++i)
            worst = std::max(worst, cellDeviationBound(s, us[i], us[i + 1], vs[j], vs[j + 1]).total);
    return worst;
}

double measuredDeviation(const BSplineSurface& s, const std::vector<double>& us,
                         const std::vector<double>& vs, int samplesPerCell, EvaluatorKind kind) {
    const TriangleMesh grid = tessellateGrid(s, us, vs, kind);
    const size_t cols = us.size();
    double worst = 0;
    for (size_t j = 0; j + 1 < vs.size(); ++j)
        for (size_t i = 0; i + 1 < cols; ++i) {
            const auto& p = grid.positions;
            worst = std::max(worst,
                             sampledCellError(s, kind, us[i], us[i + 1], vs[j], vs[j + 1],
                                              p[i + j * cols], p[i + 1 + j * cols],
                                              p[i + (j + 1) * cols], p[i + 1 + (j + 1) * cols],
                                              samplesPerCell));
        }
    return worst;
}

AdaptiveResult tessellateAdaptive(const BSplineSurface& s, double tolerance, EvaluatorKind kind,
                                  int maxLines) {
    AdaptiveResult r;
    r.us = uniformParameters(s, ParamDir::U, 1);
    r.vs = uniformParameters(s, ParamDir::V, 1);
    for (;;) {
        std::vector<bool> splitU(r.us.size() - 1, false), splitV(r.vs.size() - 1, false);
        double worst = 0;
        for (size_t j = 0; j + 1 < r.vs.size(); ++j)
            for (size_t i = 0; i + 1 < r.us.size(); ++i) {
                const CellBound b = cellDeviationBound(s, r.us[i], r.us[i + 1], r.vs[j], r.vs[j + 1]);
                worst = std::max(worst, b.total);
                if (b.total <= tolerance)
                    continue;
                // Split along the direction that bends most; both where the twist dominates.
                const double bend = std::max(b.bendU, b.bendV);
                const bool twisted = b.twist >= 0.5 * b.total;
                splitU[i] = splitU[i] || twisted || b.bendU >= 0.5 * bend;
                splitV[j] = splitV[j] || twisted || b.bendV >= 0.5 * bend;
            }
        r.deviation = worst;
        r.converged = worst <= tolerance;
        const bool room = r.us.size() < size_t(maxLines) && r.vs.size() < size_t(maxLines);
        if (r.converged || !room) {
            r.mesh = tessellateGrid(s, r.us, r.vs, kind);
            return r;
        }
        auto refine = [](const std::vector<double>& t, const std::vector<bool>& split) {
            std::vector<double> out;
            for (size_t k = 0; k + 1 < t.size(); ++k) {
                out.push_back(t[k]);
                if (split[k])
                    out.push_back(0.5 * (t[k] + t[k + 1]));
            }
            out.push_back(t.back());
            return out;
        };
        r.us = refine(r.us, splitU);
        r.vs = refine(r.vs, splitV);
    }
}

} // namespace core
