// Each surface edit is a curve edit applied to every row (along u) or column (along v) of the
// control net in homogeneous coordinates; all rows share the knot vector, so they stay aligned.
#include "patchwork/core/SurfaceEdits.h"

#include "patchwork/core/Text.h"

#include "HomogeneousCurve.h"

#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace core {

namespace {

using detail::Curve;
using detail::elevateClamped;
using detail::extendClamped;
using detail::extract;
using detail::insertOnce;
using detail::removeOnce;

template <class Op> BSplineSurface mapLines(const BSplineSurface& s, ParamDir dir, Op op) {
    const int nu = s.count(ParamDir::U), nv = s.count(ParamDir::V);
    const bool alongU = dir == ParamDir::U;
    const int lines = alongU ? nv : nu, length = alongU ? nu : nv;
    std::vector<Curve> results;
    results.reserve(lines);
    for (int l = 0; l < lines; ++l) {
        Curve c;
        c.degree = s.degree(dir);
        c.knots = s.knots(dir);
        for (int k = 0; k < length; ++k) {
            const int i = alongU ? k : l, j = alongU ? l : k;
            const double w = s.weight(i, j);
            c.points.emplace_back(s.point(i, j) * w, w);
        }
        results.push_back(op(std::move(c)));
    }
    SurfaceData d = s.data();
    const int di = index(dir);
    d.degree[di] = results.front().degree;
    d.knots[di] = results.front().knots;
    d.count[di] = results.front().count();
    const int newNu = d.count[0], newNv = d.count[1];
    d.points.assign(static_cast<size_t>(newNu) * newNv, glm::dvec3(0.0));
    if (s.isRational())
        d.weights.assign(d.points.size(), 1.0);
    for (int l = 0; l < lines; ++l)
        for (int k = 0; k < results[l].count(); ++k) {
            const int i = alongU ? k : l, j = alongU ? l : k;
            const glm::dvec4& h = results[l].points[k];
            const size_t idx = static_cast<size_t>(i) + static_cast<size_t>(j) * newNu;
            if (s.isRational()) {
                d.points[idx] = glm::dvec3(h) / h.w;
                d.weights[idx] = h.w;
            } else {
                d.points[idx] = glm::dvec3(h); // w stayed 1: no division, no rounding
            }
        }
    return BSplineSurface(std::move(d));
}

void requireInDomain(const BSplineSurface& s, ParamDir dir, double t) {
    const auto [lo, hi] = s.domain(dir);
    if (!(t >= lo && t <= hi))
        throw Error::refused(
            cat("knot ", t, " is outside the ", name(dir), " domain [", lo, ", ", hi, "]"));
}

} // namespace

KnotRemoval removeKnot(const BSplineSurface& s, ParamDir dir, double t, int times,
                       double tolerance) {
    KnotRemoval out{s, 0};
    for (; out.removed < times; ++out.removed) {
        // All lines share the knot vector: the knot goes only if every one of them lets it go,
        // so look first (the net unchanged), then take it out of all.
        bool everyLine = true;
        (void)mapLines(out.surface, dir, [&](Curve c) {
            Curve trial = c;
            everyLine = everyLine && removeOnce(trial, t, tolerance);
            return c;
        });
        if (!everyLine)
            break;
        out.surface = mapLines(out.surface, dir, [&](Curve c) {
            (void)removeOnce(c, t, tolerance);
            return c;
        });
    }
    return out;
}

BSplineSurface insertKnot(const BSplineSurface& s, ParamDir dir, double t, int times) {
    requireInDomain(s, dir, t);
    const int p = s.degree(dir);
    const int existing = multiplicity(s.knots(dir), t);
    if (times < 1)
        throw Error::refused("a knot must be inserted at least once");
    if (existing + times > p)
        throw Error::refused(cat("inserting ", t, " ", times, " time(s) along ", name(dir),
                              " would give multiplicity ", existing + times, ", above the degree ",
                              p));
    return mapLines(s, dir, [&](Curve c) {
        for (int i = 0; i < times; ++i)
            insertOnce(c, t);
        return c;
    });
}

BSplineSurface elevateDegree(const BSplineSurface& s, ParamDir dir) {
    if (s.degree(dir) >= kMaxDegree)
        throw Error::refused(cat("degree ", name(dir), " is already the maximum, ", kMaxDegree));
    const std::pair<double, double> domain = s.domain(dir);
    return mapLines(s, dir, [&](Curve c) {
        return elevateClamped(extract(std::move(c), domain.first, domain.second));
    });
}

BSplineSurface extractRegion(const BSplineSurface& s, double u0, double u1, double v0, double v1) {
    for (auto [dir, a, b] : {std::tuple{ParamDir::U, u0, u1}, std::tuple{ParamDir::V, v0, v1}}) {
        requireInDomain(s, dir, a);
        requireInDomain(s, dir, b);
        if (!(a < b))
            throw Error::refused(cat("the ", name(dir), " range [", a, ", ", b, "] is empty"));
    }
    const BSplineSurface alongU =
        mapLines(s, ParamDir::U, [&](Curve c) { return extract(std::move(c), u0, u1); });
    return mapLines(alongU, ParamDir::V, [&](Curve c) { return extract(std::move(c), v0, v1); });
}

BSplineSurface extendedDomain(const BSplineSurface& s, double u0, double u1, double v0, double v1) {
    for (auto [dir, a, b] : {std::tuple{ParamDir::U, u0, u1}, std::tuple{ParamDir::V, v0, v1}}) {
        const auto [lo, hi] = s.domain(dir);
        if (!(a <= lo && b >= hi) || !std::isfinite(a) || !std::isfinite(b))
            throw Error::refused(cat("the ", name(dir), " range [", a, ", ", b,
                                     "] does not contain the domain [", lo, ", ", hi, "]"));
    }
    try {
        const BSplineSurface alongU =
            mapLines(s, ParamDir::U, [&](Curve c) { return extendClamped(std::move(c), u0, u1); });
        return mapLines(alongU, ParamDir::V,
                        [&](Curve c) { return extendClamped(std::move(c), v0, v1); });
    } catch (const Error& e) { // a rational surface continued far enough for a weight to reach 0
        throw Error::refused(cat("the surface cannot be continued to [", u0, ", ", u1, "] x [", v0,
                                 ", ", v1, "]: ", e.message()));
    }
}

BSplineSurface clamped(const BSplineSurface& s) {
    const auto [u0, u1] = s.domain(ParamDir::U);
    const auto [v0, v1] = s.domain(ParamDir::V);
    return extractRegion(s, u0, u1, v0, v1);
}

} // namespace core
