#include "patchwork/core/Trim.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace core {
namespace {

constexpr int kChordsPerCurve = 32, kMinChordsPerSpan = 4;

struct Chord {
    glm::dvec2 a, b;
    size_t loop, index; // index along the loop's closed chain
    double uLo, uHi; // its range along the sweep (in u, or in v for loops taller than wide)
    const TrimCurve* curve; // the part of the curve it stands for: [t0, t1]
    double t0, t1;
};

// A loop sampled as trimLoopPolygon samples it, each point with its curve and parameter.
struct Sample {
    glm::dvec2 p;
    const TrimCurve* curve;
    double t;
};

double cross(glm::dvec2 o, glm::dvec2 p, glm::dvec2 q) {
    return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x);
}

// A proper crossing: each chord's ends strictly on both sides of the other. Loops that only touch
// (a hole tangent to the domain's edge) are valid; crossings that happen to pass through a
// sample point are caught by sampling off the knots' symmetric points (see sampleLoop).
bool properlyCross(const Chord& c, const Chord& d) {
    const double d1 = cross(c.a, c.b, d.a), d2 = cross(c.a, c.b, d.b);
    const double d3 = cross(d.a, d.b, c.a), d4 = cross(d.a, d.b, c.b);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Shifted by an irrational fraction of a step, so that symmetric crossings (a figure of eight's
// middle) fall inside chords, not on their ends.
std::vector<Sample> sampleLoop(const TrimLoop& loop) {
    constexpr double kShift = 0.3819660112501051;
    std::vector<Sample> samples;
    for (const TrimCurve& c : loop.curves) {
        const std::vector<double> breaks = c.spanBreaks();
        // A straight span is its own chord; a curve of many spans (a pcurve approximated by a
        // CAD system has hundreds) needs fewer per span for the same fidelity.
        const int spans = int(breaks.size()) - 1;
        const int chords = c.degree == 1 && c.weights.empty()
                               ? 1
                               : std::max(kMinChordsPerSpan, (kChordsPerCurve + spans - 1) / std::max(spans, 1));
        for (size_t i = 0; i + 1 < breaks.size(); ++i) {
            const double t0 = breaks[i], step = (breaks[i + 1] - t0) / chords;
            samples.push_back({c.evaluate(t0), &c, t0});
            for (int k = 0; k + 1 < chords; ++k)
                samples.push_back({c.evaluate(t0 + (k + kShift) * step), &c, t0 + (k + kShift) * step});
        }
    }
    return samples;
}

// Where two crossing chords' curves meet: the chords' crossing, then Newton on
// c(t) - d(s) = 0 (derivatives by central differences: they steer the steps, the root is
// the curves' own). The chords' crossing when Newton leaves their parameter ranges.
glm::dvec2 crossingOf(const Chord& c, const Chord& d) {
    const glm::dvec2 e = c.b - c.a, f = d.b - d.a, g = d.a - c.a;
    const double det = e.x * f.y - e.y * f.x;
    const double alpha = (g.x * f.y - g.y * f.x) / det, beta = (g.x * e.y - g.y * e.x) / det;
    const glm::dvec2 chords = c.a + alpha * e;
    double t = c.t0 + alpha * (c.t1 - c.t0), s = d.t0 + beta * (d.t1 - d.t0);
    const double ht = 1e-7 * (c.t1 - c.t0), hs = 1e-7 * (d.t1 - d.t0);
    for (int iteration = 0; iteration < 20; ++iteration) {
        const glm::dvec2 r = c.curve->evaluate(t) - d.curve->evaluate(s);
        if (r.x == 0 && r.y == 0)
            break;
        const glm::dvec2 ct = (c.curve->evaluate(t + ht) - c.curve->evaluate(t - ht)) / (2 * ht);
        const glm::dvec2 ds = (d.curve->evaluate(s + hs) - d.curve->evaluate(s - hs)) / (2 * hs);
        const double j = -ct.x * ds.y + ct.y * ds.x; // det [ct, -ds]
        if (!(std::abs(j) > 0))
            return chords;
        const double dt = (-r.x * -ds.y + r.y * -ds.x) / j, dsStep = (ct.x * -r.y - ct.y * -r.x) / j;
        t += dt;
        s += dsStep;
        if (t < c.t0 - (c.t1 - c.t0) || t > c.t1 + (c.t1 - c.t0) || s < d.t0 - (d.t1 - d.t0) ||
            s > d.t1 + (d.t1 - d.t0))
            return chords;
    }
    return c.curve->evaluate(t);
}

} // namespace

std::optional<TrimCrossing> findTrimCrossing(const std::vector<TrimLoop>& loops) {
    std::vector<Chord> chords;
    std::vector<size_t> loopSize;
    for (size_t l = 0; l < loops.size(); ++l) {
        const std::vector<Sample> p = sampleLoop(loops[l]);
        loopSize.push_back(p.size());
        for (size_t i = 0; i < p.size(); ++i) {
            const Sample &a = p[i], &b = p[(i + 1) % p.size()];
            // The chord's part of its curve: to the next sample, or to the curve's end.
            const double t1 = b.curve == a.curve && b.t > a.t ? b.t : a.curve->domain().second;
            chords.push_back({a.p, b.p, l, i, std::min(a.p.x, b.p.x), std::max(a.p.x, b.p.x),
                              a.curve, a.t, t1});
        }
    }
    // Sweep along the loops' longer side: only chords whose ranges there overlap are compared
    // (along the short side of a long thin face, every chord overlaps every other).
    glm::dvec2 lo(INFINITY), hi(-INFINITY);
    for (const Chord& c : chords) {
        lo = glm::min(lo, glm::min(c.a, c.b));
        hi = glm::max(hi, glm::max(c.a, c.b));
    }
    const bool alongV = hi.y - lo.y > hi.x - lo.x;
    if (alongV)
        for (Chord& c : chords) {
            c.uLo = std::min(c.a.y, c.b.y);
            c.uHi = std::max(c.a.y, c.b.y);
        }
    std::sort(chords.begin(), chords.end(), [](const Chord& x, const Chord& y) { return x.uLo < y.uLo; });
    for (size_t i = 0; i < chords.size(); ++i)
        for (size_t j = i + 1; j < chords.size() && chords[j].uLo <= chords[i].uHi; ++j) {
            const Chord &c = chords[i], &d = chords[j];
            if (c.loop == d.loop) {
                const size_t n = loopSize[c.loop], gap = c.index > d.index ? c.index - d.index
                                                                             : d.index - c.index;
                if (gap <= 1 || gap == n - 1)
                    continue; // neighbours along the chain share a point
            }
            const auto across = [alongV](glm::dvec2 p) { return alongV ? p.x : p.y; };
            if (std::max(across(c.a), across(c.b)) < std::min(across(d.a), across(d.b)) ||
                std::max(across(d.a), across(d.b)) < std::min(across(c.a), across(c.b)))
                continue;
            if (properlyCross(c, d))
                return TrimCrossing{std::min(c.loop, d.loop), std::max(c.loop, d.loop),
                                    crossingOf(c, d)};
        }
    return std::nullopt;
}

} // namespace core
