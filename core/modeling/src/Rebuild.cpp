// Rebuild (PatchOperations.h): a tensor-product least-squares fit, row by row then column by
// column (the normal equations of the tensor problem separate), and an honest deviation.
#include "patchwork/modeling/PatchOperations.h"

#include "patchwork/core/Evaluator.h"
#include "patchwork/core/KnotVector.h"
#include "patchwork/core/SurfaceEdits.h"
#include "patchwork/core/Text.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace modeling {

using core::BSplineSurface;
using core::ParamDir;

namespace {

// Solves (N^T N) x = N^T b for every right-hand side column of `rhs` (rows: samples), N the
// samples x count basis matrix; Cholesky, the matrix is symmetric positive definite when every
// basis function has samples in its support.
std::vector<glm::dvec3> leastSquares(const std::vector<std::vector<double>>& N, int count,
                                     const std::vector<glm::dvec3>& samples) {
    const size_t m = N.size(), n = size_t(count);
    std::vector<double> A(n * n, 0.0);
    std::vector<glm::dvec3> b(n, glm::dvec3(0.0));
    for (size_t s = 0; s < m; ++s)
        for (size_t i = 0; i < n; ++i) {
            if (N[s][i] == 0)
                continue;
            b[i] += N[s][i] * samples[s];
            for (size_t j = 0; j < n; ++j)
                A[i * n + j] += N[s][i] * N[s][j];
        }
    for (size_t j = 0; j < n; ++j) { // A = L L^T, in place (lower triangle)
        double d = A[j * n + j];
        for (size_t k = 0; k < j; ++k)
            d -= A[j * n + k] * A[j * n + k];
        if (!(d > 0))
            throw core::Error::refused("the fit is singular: too many control points for the "
                                       "samples (fewer points, please)");
        A[j * n + j] = std::sqrt(d);
        for (size_t i = j + 1; i < n; ++i) {
            double v = A[i * n + j];
            for (size_t k = 0; k < j; ++k)
                v -= A[i * n + k] * A[j * n + k];
            A[i * n + j] = v / A[j * n + j];
        }
    }
    for (size_t i = 0; i < n; ++i) { // L y = b
        for (size_t k = 0; k < i; ++k)
            b[i] -= A[i * n + k] * b[k];
        b[i] /= A[i * n + i];
    }
    for (size_t i = n; i-- > 0;) { // L^T x = y
        for (size_t k = i + 1; k < n; ++k)
            b[i] -= A[k * n + i] * b[k];
        b[i] /= A[i * n + i];
    }
    return b;
}

std::vector<double> knotsOver(int degree, int count, double lo, double hi) {
    std::vector<double> k = core::clampedUniformKnots(degree, count);
    for (double& x : k)
        x = x == 0 ? lo : x == 1 ? hi : lo + x * (hi - lo);
    return k;
}

std::vector<double> samplesOver(int n, double lo, double hi) {
    std::vector<double> t(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k)
        t[size_t(k)] = k + 1 == n ? hi : lo + (hi - lo) * k / (n - 1);
    return t;
}

} // namespace

Rebuilt rebuild(const BSplineSurface& s, int pu, int pv, int nu, int nv) {
    using Check = std::tuple<int, int, const char*>;
    for (const auto& [p, n, dir] : {Check(pu, nu, "u"), Check(pv, nv, "v")}) {
        if (p < 1 || p > core::kMaxDegree)
            throw core::Error::refused(core::cat("degree ", p, " in ", dir, " is outside 1..",
                                                 core::kMaxDegree));
        if (n < p + 1 || n > 512)
            throw core::Error::refused(core::cat(n, " control points in ", dir, ": degree ", p,
                                                 " needs ", p + 1, " to 512"));
    }
    const auto [ulo, uhi] = s.domain(ParamDir::U);
    const auto [vlo, vhi] = s.domain(ParamDir::V);
    core::SurfaceData d;
    d.degree[0] = pu, d.degree[1] = pv;
    d.count[0] = nu, d.count[1] = nv;
    d.knots[0] = knotsOver(pu, nu, ulo, uhi);
    d.knots[1] = knotsOver(pv, nv, vlo, vhi);
    // Samples: several per new span and per old span, so every basis function is seen.
    const int spansU = int(core::knotRuns(s.knots(ParamDir::U)).size());
    const int spansV = int(core::knotRuns(s.knots(ParamDir::V)).size());
    const std::vector<double> us = samplesOver(std::max({4 * nu, 8 * spansU, 32}), ulo, uhi);
    const std::vector<double> vs = samplesOver(std::max({4 * nv, 8 * spansV, 32}), vlo, vhi);
    std::vector<std::vector<double>> Nu, Nv;
    for (double u : us)
        Nu.push_back(core::basisValues(d.knots[0], pu, nu, u));
    for (double v : vs)
        Nv.push_back(core::basisValues(d.knots[1], pv, nv, v));
    // Along u for each sampled v, then along v for each new u index.
    std::vector<std::vector<glm::dvec3>> rows; // [v sample][i]
    for (double v : vs) {
        std::vector<glm::dvec3> q;
        for (double u : us)
            q.push_back(core::evaluateDeBoor(s, u, v).position);
        rows.push_back(leastSquares(Nu, nu, q));
    }
    d.points.assign(size_t(nu) * size_t(nv), glm::dvec3(0.0));
    for (int i = 0; i < nu; ++i) {
        std::vector<glm::dvec3> q;
        for (const auto& row : rows)
            q.push_back(row[size_t(i)]);
        const std::vector<glm::dvec3> column = leastSquares(Nv, nv, q);
        for (int j = 0; j < nv; ++j)
            d.points[size_t(i) + size_t(j) * size_t(nu)] = column[size_t(j)];
    }
    Rebuilt out{BSplineSurface(std::move(d)), 0.0, !s.isRational()};
    if (out.bounded) {
        // The difference is a B-spline on the common knots and degrees: its control points
        // bound it (convex hull); refined, the bound closes in on the true maximum.
        auto [a, b] = compatibleAlong(core::clamped(s), out.surface, ParamDir::U);
        std::tie(a, b) = compatibleAlong(a, b, ParamDir::V);
        a = refined(a, 4, 4), b = refined(b, 4, 4);
        for (size_t k = 0; k < a.points().size(); ++k)
            out.maxDeviation = std::max(out.maxDeviation, glm::length(a.points()[k] - b.points()[k]));
        out.maxDeviation *= 1 + 1e-12; // and what evaluating either surface rounds away
    } else {
        for (double v : samplesOver(4 * int(vs.size()) + 1, vlo, vhi))
            for (double u : samplesOver(4 * int(us.size()) + 1, ulo, uhi))
                out.maxDeviation = std::max(
                    out.maxDeviation, glm::length(core::evaluateDeBoor(s, u, v).position -
                                                  core::evaluateDeBoor(out.surface, u, v).position));
    }
    return out;
}

} // namespace modeling
