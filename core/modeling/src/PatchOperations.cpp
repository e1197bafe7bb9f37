#include "patchwork/modeling/PatchOperations.h"

#include "patchwork/core/Evaluator.h"
#include "patchwork/core/KnotVector.h"
#include "patchwork/core/SurfaceEdits.h"
#include "patchwork/core/Text.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace modeling {

using core::BSplineSurface;
using core::ParamDir;

namespace {

ParamDir other(ParamDir d) {
    return d == ParamDir::U ? ParamDir::V : ParamDir::U;
}

std::vector<double> mirroredKnots(const std::vector<double>& k, double lo, double hi) {
    std::vector<double> out(k.rbegin(), k.rend());
    for (double& x : out) // the domain's ends exactly: (lo + hi) - hi need not be lo
        x = x == lo ? hi : x == hi ? lo : lo + hi - x;
    return out;
}

double netSize(const BSplineSurface& s) {
    double size = 0;
    for (const glm::dvec3& p : s.points())
        size = std::max(size, glm::length(p - s.points().front()));
    return std::max(size, 1e-300);
}

// The knots with [lo, hi] mapped linearly onto [a, b], ends exact.
std::vector<double> mappedKnots(const std::vector<double>& k, double lo, double hi, double a,
                                double b) {
    std::vector<double> out;
    for (double x : k)
        out.push_back(x == lo ? a : x == hi ? b : a + (x - lo) / (hi - lo) * (b - a));
    return out;
}

BSplineSurface withKnots(const BSplineSurface& s, ParamDir dir, std::vector<double> knots) {
    core::SurfaceData d = s.data();
    d.knots[core::index(dir)] = std::move(knots);
    return BSplineSurface(std::move(d));
}

BSplineSurface raisedTo(BSplineSurface s, ParamDir dir, int degree) {
    return conformed(std::move(s), dir, degree, {});
}

glm::dvec3 edgePoint(const BSplineSurface& s, ParamDir dir, bool high, double fraction) {
    const auto [lo, hi] = s.domain(dir);
    const auto [olo, ohi] = s.domain(other(dir));
    const double t = high ? hi : lo, o = olo + fraction * (ohi - olo);
    const core::SurfacePoint p = dir == ParamDir::U ? core::evaluateDeBoor(s, t, o)
                                                    : core::evaluateDeBoor(s, o, t);
    return p.position;
}

} // namespace

BSplineSurface conformed(BSplineSurface s, ParamDir dir, int degree, const std::vector<double>& knots) {
    while (s.degree(dir) < degree)
        s = core::elevateDegree(s, dir);
    const auto [lo, hi] = s.domain(dir);
    for (const core::KnotRun& run : core::knotRuns(knots))
        if (run.value > lo && run.value < hi)
            if (const int have = core::multiplicity(s.knots(dir), run.value);
                have < run.multiplicity)
                s = core::insertKnot(s, dir, run.value, run.multiplicity - have);
    return s;
}

BSplineSurface reversed(const BSplineSurface& s, ParamDir dir) {
    core::SurfaceData d = s.data();
    const int nu = s.count(ParamDir::U), nv = s.count(ParamDir::V);
    const auto [lo, hi] = s.domain(dir);
    d.knots[core::index(dir)] = mirroredKnots(s.knots(dir), lo, hi);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const int si = dir == ParamDir::U ? nu - 1 - i : i;
            const int sj = dir == ParamDir::V ? nv - 1 - j : j;
            d.points[size_t(s.pointIndex(i, j))] = s.point(si, sj);
            if (s.isRational())
                d.weights[size_t(s.pointIndex(i, j))] = s.weight(si, sj);
        }
    return BSplineSurface(std::move(d));
}

BSplineSurface swapped(const BSplineSurface& s) {
    core::SurfaceData d;
    const int nu = s.count(ParamDir::U), nv = s.count(ParamDir::V);
    d.degree[0] = s.degree(ParamDir::V), d.degree[1] = s.degree(ParamDir::U);
    d.count[0] = nv, d.count[1] = nu;
    d.knots[0] = s.knots(ParamDir::V), d.knots[1] = s.knots(ParamDir::U);
    for (int i = 0; i < nu; ++i) // the new rows are the old columns
        for (int j = 0; j < nv; ++j) {
            d.points.push_back(s.point(i, j));
            if (s.isRational())
                d.weights.push_back(s.weight(i, j));
        }
    return BSplineSurface(std::move(d));
}

namespace {
core::TrimCurve reversedCurve(core::TrimCurve c) {
    const double lo = c.knots.front(), hi = c.knots.back();
    c.knots = mirroredKnots(c.knots, lo, hi);
    std::reverse(c.points.begin(), c.points.end());
    std::reverse(c.weights.begin(), c.weights.end());
    return c;
}

template <class Map> std::vector<core::TrimLoop> mirroredLoops(std::vector<core::TrimLoop> loops, Map map) {
    for (core::TrimLoop& loop : loops) {
        std::reverse(loop.curves.begin(), loop.curves.end());
        for (core::TrimCurve& c : loop.curves) {
            c = reversedCurve(std::move(c));
            for (glm::dvec2& p : c.points)
                p = map(p);
        }
    }
    return loops;
}
} // namespace

std::vector<core::TrimLoop> reversedTrims(const std::vector<core::TrimLoop>& loops, ParamDir dir,
                                          std::pair<double, double> domain) {
    const int k = core::index(dir);
    return mirroredLoops(loops, [&](glm::dvec2 p) {
        p[k] = domain.first + domain.second - p[k];
        return p;
    });
}

std::vector<core::TrimLoop> swappedTrims(const std::vector<core::TrimLoop>& loops) {
    return mirroredLoops(loops, [](glm::dvec2 p) { return glm::dvec2(p.y, p.x); });
}

std::pair<BSplineSurface, BSplineSurface> split(const BSplineSurface& s, ParamDir dir, double t) {
    const auto [lo, hi] = s.domain(dir);
    if (!(t > lo && t < hi))
        throw core::Error::refused(core::cat("a patch splits inside its ", core::name(dir),
                                             " domain (", lo, ", ", hi, "), not at ", t));
    const auto [olo, ohi] = s.domain(other(dir));
    const bool alongU = dir == ParamDir::U;
    auto piece = [&](double a, double b) {
        return alongU ? core::extractRegion(s, a, b, olo, ohi)
                      : core::extractRegion(s, olo, ohi, a, b);
    };
    return {piece(lo, t), piece(t, hi)};
}

std::pair<BSplineSurface, BSplineSurface> compatibleAlong(const BSplineSurface& a0,
                                                          const BSplineSurface& b0, ParamDir dir) {
    BSplineSurface a = a0, b = b0;
    const auto [alo, ahi] = a.domain(dir);
    const auto [blo, bhi] = b.domain(dir);
    b = withKnots(b, dir, mappedKnots(b.knots(dir), blo, bhi, alo, ahi));
    // Clamped first: elevation clamps anyway, and unclamped ends have no common meaning.
    const auto [olo, ohi] = a.domain(other(dir));
    a = dir == ParamDir::U ? core::extractRegion(a, alo, ahi, olo, ohi)
                           : core::extractRegion(a, olo, ohi, alo, ahi);
    const auto [plo, phi] = b.domain(other(dir));
    b = dir == ParamDir::U ? core::extractRegion(b, alo, ahi, plo, phi)
                           : core::extractRegion(b, plo, phi, alo, ahi);
    const int degree = std::max(a.degree(dir), b.degree(dir));
    a = raisedTo(a, dir, degree), b = raisedTo(b, dir, degree);
    const std::vector<double> ak = a.knots(dir), bk = b.knots(dir);
    return {conformed(a, dir, degree, bk), conformed(b, dir, degree, ak)};
}

BSplineSurface join(const BSplineSurface& a0, const BSplineSurface& b0, ParamDir dir,
                    double tolerance) {
    const ParamDir across = other(dir);
    auto [a, b] = compatibleAlong(a0, b0, across);
    // Clamped along dir too, at one degree, so the edge rows are the edges themselves.
    a = core::clamped(a), b = core::clamped(b);
    const int degree = std::max(a.degree(dir), b.degree(dir));
    a = raisedTo(a, dir, degree), b = raisedTo(b, dir, degree);
    const bool alongU = dir == ParamDir::U;
    const int na = a.count(dir), nb = b.count(dir), n = a.count(across);
    auto at = [&](int k, int l) { return alongU ? std::pair(k, l) : std::pair(l, k); };
    const double size = std::max(netSize(a), netSize(b));
    double gap = 0, ratio = 0;
    for (int l = 0; l < n; ++l) {
        const auto [ai, aj] = at(na - 1, l);
        const auto [bi, bj] = at(0, l);
        gap = std::max(gap, glm::length(a.point(ai, aj) - b.point(bi, bj)));
        const double r = b.weight(bi, bj) / a.weight(ai, aj);
        if (l == 0)
            ratio = r;
        else if (std::abs(r - ratio) > 1e-12 * ratio)
            throw core::Error::refused("the edges' weights differ in more than a common factor, "
                                       "so no single patch carries both");
    }
    if (gap > tolerance * size)
        throw core::Error::refused(core::cat("the edges do not meet: they are up to ", gap,
                                             " apart (", gap / size, " of the patches' size)"));
    core::SurfaceData d;
    const int di = core::index(dir), oi = core::index(across);
    d.degree[di] = degree, d.degree[oi] = a.degree(across);
    d.count[di] = na + nb - 1, d.count[oi] = n;
    d.knots[oi] = a.knots(across);
    const auto [alo, ahi] = a.domain(dir);
    const double blo = b.domain(dir).first;
    // b's knots as they are, shifted to start where a ends (a joint of multiplicity `degree`:
    // C0 until the removal below).
    std::vector<double> knots(a.knots(dir).begin(), a.knots(dir).end() - 1);
    for (size_t k = size_t(degree) + 1; k < b.knots(dir).size(); ++k)
        knots.push_back(blo == ahi ? b.knots(dir)[k] : b.knots(dir)[k] - blo + ahi); // no rounding
    d.knots[di] = knots;
    const bool rational = a.isRational() || b.isRational() || ratio != 1.0;
    const int nu = d.count[0], nv = d.count[1];
    d.points.resize(size_t(nu) * size_t(nv));
    if (rational)
        d.weights.resize(d.points.size());
    for (int k = 0; k < na + nb - 1; ++k)
        for (int l = 0; l < n; ++l) {
            const bool fromA = k < na;
            const BSplineSurface& s = fromA ? a : b;
            const auto [si, sj] = at(fromA ? k : k - na + 1, l);
            const auto [i, j] = at(k, l);
            const size_t idx = size_t(i) + size_t(j) * size_t(nu);
            d.points[idx] = s.point(si, sj);
            if (rational)
                d.weights[idx] = fromA ? s.weight(si, sj) : s.weight(si, sj) / ratio;
        }
    BSplineSurface joined(std::move(d));
    // Take back the joint knot as far as the shape allows: exact rejoins become one span.
    const double h = std::max(1.0, size) * 1e-12;
    return core::removeKnot(joined, dir, ahi, degree, h).surface;
}

BSplineSurface joinAnyEdge(const BSplineSurface& a, const BSplineSurface& b, double tolerance) {
    const double size = std::max(netSize(a), netSize(b));
    std::vector<BSplineSurface> bs;
    for (int swap = 0; swap < 2; ++swap)
        for (int ru = 0; ru < 2; ++ru)
            for (int rv = 0; rv < 2; ++rv) {
                BSplineSurface s = swap ? swapped(b) : b;
                if (ru)
                    s = reversed(s, ParamDir::U);
                if (rv)
                    s = reversed(s, ParamDir::V);
                bs.push_back(s);
            }
    for (ParamDir dir : {ParamDir::U, ParamDir::V})
        for (bool aHigh : {true, false})
            for (const BSplineSurface& s : bs) {
                double gap = 0;
                for (double f : {0.0, 0.25, 0.5, 0.75, 1.0})
                    gap = std::max(gap, glm::length(edgePoint(a, dir, aHigh, f) -
                                                    edgePoint(s, dir, !aHigh, f)));
                if (gap > tolerance * size)
                    continue;
                if (aHigh)
                    return join(a, s, dir, tolerance);
                // b comes first along dir: join b to a, then put a's parameters back.
                const BSplineSurface joined = join(s, a, dir, tolerance);
                const double shift = a.domain(dir).second - joined.domain(dir).second;
                std::vector<double> knots = joined.knots(dir);
                for (double& k : knots)
                    k += shift;
                return withKnots(joined, dir, std::move(knots));
            }
    throw core::Error::refused("no edge of one patch meets an edge of the other");
}

BSplineSurface refined(const BSplineSurface& surface, int divisionsU, int divisionsV) {
    if (divisionsU < 1 || divisionsV < 1)
        throw core::Error::refused("refine divides each span into at least one part");
    BSplineSurface s = surface;
    for (ParamDir dir : {ParamDir::U, ParamDir::V}) {
        const int parts = dir == ParamDir::U ? divisionsU : divisionsV;
        const auto [lo, hi] = s.domain(dir);
        std::vector<double> breaks;
        for (const core::KnotRun& run : core::knotRuns(s.knots(dir)))
            if (run.value >= lo && run.value <= hi)
                breaks.push_back(run.value);
        for (size_t k = 0; k + 1 < breaks.size(); ++k)
            for (int m = 1; m < parts; ++m)
                s = core::insertKnot(s, dir, breaks[k] + (breaks[k + 1] - breaks[k]) * m / parts);
    }
    return s;
}

} // namespace modeling
