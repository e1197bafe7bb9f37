#include "patchwork/core/BezierPatch.h"

#include "patchwork/core/KnotVector.h"
#include "patchwork/core/SurfaceEdits.h"

#include <cassert>

namespace core {

namespace {

constexpr int kMaxOrder = 32; // degree + 1; the model allows far less

// Bernstein polynomials of degree n at x, and their derivatives. N >= 0: the degree is known
// when compiling (the loops unroll); N < 0: it is n.
template <int N>
inline void bernstein(int n, double x, double* b, double* d) {
    if constexpr (N >= 0)
        n = N;
    // Degree n - 1 first (the derivative is n (B[i-1, n-1] - B[i, n-1])), then raise once.
    double lower[kMaxOrder];
    const double y = 1.0 - x;
    lower[0] = 1.0;
    for (int k = 1; k < n; ++k) {
        double saved = 0.0;
        for (int i = 0; i < k; ++i) {
            const double term = lower[i];
            lower[i] = saved + y * term;
            saved = x * term;
        }
        lower[k] = saved;
    }
    if (n == 0) {
        b[0] = 1.0;
        d[0] = 0.0;
        return;
    }
    b[0] = y * lower[0];
    d[0] = -n * lower[0];
    for (int i = 1; i < n; ++i) {
        b[i] = x * lower[i - 1] + y * lower[i];
        d[i] = n * (lower[i - 1] - lower[i]);
    }
    b[n] = x * lower[n - 1];
    d[n] = n * lower[n - 1];
}

template <int DU, int DV>
SurfacePoint evaluateFixed(const BezierNetView& net, double s, double t) {
    const int degreeU = DU >= 0 ? DU : net.du, degreeV = DV >= 0 ? DV : net.dv;
    double bu[kMaxOrder], du[kMaxOrder], bv[kMaxOrder], dv[kMaxOrder];
    bernstein<DU>(degreeU, s, bu, du);
    bernstein<DV>(degreeV, t, bv, dv);
    const int nu = degreeU + 1;
    if (!net.weights) {
        SurfacePoint p{glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
        for (int j = 0; j <= degreeV; ++j) {
            glm::dvec3 row(0.0), rowU(0.0);
            const glm::dvec3* line = net.points + j * nu;
            for (int i = 0; i < nu; ++i) {
                row += bu[i] * line[i];
                rowU += du[i] * line[i];
            }
            p.position += bv[j] * row;
            p.du += bv[j] * rowU;
            p.dv += dv[j] * row;
        }
        return p;
    }
    // Rational: the same sums on (x w, y w, z w, w), then the quotient rule.
    glm::dvec4 h(0.0), hu(0.0), hv(0.0);
    for (int j = 0; j <= degreeV; ++j) {
        glm::dvec4 row(0.0), rowU(0.0);
        for (int i = 0; i < nu; ++i) {
            const int k = i + j * nu;
            const glm::dvec4 q(net.points[k] * net.weights[k], net.weights[k]);
            row += bu[i] * q;
            rowU += du[i] * q;
        }
        h += bv[j] * row;
        hu += bv[j] * rowU;
        hv += dv[j] * row;
    }
    const glm::dvec3 position = glm::dvec3(h) / h.w;
    return {position, (glm::dvec3(hu) - hu.w * position) / h.w,
            (glm::dvec3(hv) - hv.w * position) / h.w};
}

// Knot values strictly inside the domain, each with its multiplicity.
std::vector<KnotRun> interiorRuns(const BSplineSurface& s, ParamDir dir) {
    const auto [lo, hi] = s.domain(dir);
    std::vector<KnotRun> runs;
    for (const KnotRun& run : knotRuns(s.knots(dir)))
        if (run.value > lo && run.value < hi)
            runs.push_back(run);
    return runs;
}

} // namespace

std::vector<BezierPatch> bezierPatches(const BSplineSurface& surface) {
    BSplineSurface s = clamped(surface);
    for (ParamDir dir : {ParamDir::U, ParamDir::V})
        for (const KnotRun& run : interiorRuns(s, dir))
            if (run.multiplicity < s.degree(dir))
                s = insertKnot(s, dir, run.value, s.degree(dir) - run.multiplicity);
    const int du = s.degree(ParamDir::U), dv = s.degree(ParamDir::V);
    auto breaks = [&](ParamDir dir) {
        const auto [lo, hi] = s.domain(dir);
        std::vector<double> values{lo};
        for (const KnotRun& run : interiorRuns(s, dir))
            values.push_back(run.value);
        values.push_back(hi);
        return values;
    };
    const std::vector<double> us = breaks(ParamDir::U), vs = breaks(ParamDir::V);
    std::vector<BezierPatch> patches;
    patches.reserve((us.size() - 1) * (vs.size() - 1));
    for (size_t b = 0; b + 1 < vs.size(); ++b)
        for (size_t a = 0; a + 1 < us.size(); ++a) {
            BezierPatch p;
            p.du = du;
            p.dv = dv;
            p.u0 = us[a];
            p.u1 = us[a + 1];
            p.v0 = vs[b];
            p.v1 = vs[b + 1];
            p.points.reserve(size_t(du + 1) * (dv + 1));
            for (int j = 0; j <= dv; ++j)
                for (int i = 0; i <= du; ++i) {
                    const int ii = int(a) * du + i, jj = int(b) * dv + j;
                    p.points.push_back(s.point(ii, jj));
                    if (s.isRational())
                        p.weights.push_back(s.weight(ii, jj));
                }
            patches.push_back(std::move(p));
        }
    return patches;
}

SurfacePoint evaluateBezier(const BezierNetView& net, double s, double t) {
    assert(net.du < kMaxOrder && net.dv < kMaxOrder);
    // Bicubic, biquadratic and bilinear nets unrolled; the rest at run time.
    if (net.du == 3 && net.dv == 3)
        return evaluateFixed<3, 3>(net, s, t);
    if (net.du == 2 && net.dv == 2)
        return evaluateFixed<2, 2>(net, s, t);
    if (net.du == 1 && net.dv == 1)
        return evaluateFixed<1, 1>(net, s, t);
    return evaluateFixed<-1, -1>(net, s, t);
}

void splitBezier(const glm::dvec4* net, int du, int dv, bool alongU, double at, glm::dvec4* lower,
                 glm::dvec4* upper) {
    const int nu = du + 1, nv = dv + 1;
    const int n = alongU ? nu : nv, lines = alongU ? nv : nu;
    glm::dvec4 work[kMaxOrder];
    for (int line = 0; line < lines; ++line) {
        auto index = [&](int k) { return alongU ? k + line * nu : line + k * nu; };
        for (int k = 0; k < n; ++k)
            work[k] = net[index(k)];
        for (int level = 0; level < n; ++level) {
            lower[index(level)] = work[0];
            upper[index(n - 1 - level)] = work[n - 1 - level];
            for (int k = 0; k + 1 < n - level; ++k)
                work[k] += at * (work[k + 1] - work[k]);
        }
    }
}

} // namespace core
