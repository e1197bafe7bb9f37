#include "patchwork/core/BezierPatch.h"

#include "patchwork/core/BezierEvaluation.h"

#include "patchwork/core/KnotVector.h"
#include "patchwork/core/SurfaceEdits.h"

#include <cassert>

namespace core {

namespace {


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
    assert(net.du < bezier::kMaxOrder && net.dv < bezier::kMaxOrder);
    const auto p = bezier::evaluateAny(net.du, net.dv, net.points, net.weights, s, t);
    return {p.position, p.ds, p.dt};
}

void splitBezier(const glm::dvec4* net, int du, int dv, bool alongU, double at, glm::dvec4* lower,
                 glm::dvec4* upper) {
    const int nu = du + 1, nv = dv + 1;
    const int n = alongU ? nu : nv, lines = alongU ? nv : nu;
    glm::dvec4 work[bezier::kMaxOrder];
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
