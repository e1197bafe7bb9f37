#include "patchwork/core/Trim.h"

#include "CurveAlgorithms.h"

#include <algorithm>
#include <cmath>

namespace core {

std::vector<double> TrimCurve::spanBreaks() const {
    const auto [t0, t1] = domain();
    std::vector<double> breaks{t0};
    for (double k : knots)
        if (k > breaks.back() && k < t1)
            breaks.push_back(k);
    breaks.push_back(t1);
    return breaks;
}


TrimCurve TrimCurve::clamped() const {
    const auto [t0, t1] = domain();
    return segment(t0, t1);
}

TrimCurve TrimCurve::segment(double t0, double t1) const {
    std::vector<glm::dvec3> h; // (w u, w v, w): exact for rational curves
    for (size_t i = 0; i < points.size(); ++i) {
        const double w = weights.empty() ? 1.0 : weights[i];
        h.push_back({points[i] * w, w});
    }
    TrimCurve out;
    out.degree = degree;
    out.knots = knots;
    detail::segment(out.knots, h, degree, t0, t1);
    for (const glm::dvec3& q : h) {
        out.points.push_back(glm::dvec2(q) / q.z);
        if (!weights.empty())
            out.weights.push_back(q.z);
    }
    return out;
}

TrimCurve trimCircle(glm::dvec2 centre, double radius, bool clockwise) {
    const double diagonal = std::sqrt(0.5);
    const glm::dvec2 corners[9] = {{1, 0},  {1, 1},   {0, 1},  {-1, 1}, {-1, 0},
                                   {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
    TrimCurve c;
    c.degree = 2;
    c.knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    for (int i = 0; i < 9; ++i) {
        glm::dvec2 o = corners[i];
        if (clockwise)
            o.y = -o.y;
        c.points.push_back(centre + radius * o);
        c.weights.push_back(i % 2 ? diagonal : 1.0);
    }
    return c;
}

TrimCurve trimRectangle(glm::dvec2 lo, glm::dvec2 hi, bool clockwise) {
    TrimCurve c;
    c.degree = 1;
    c.points = clockwise ? std::vector<glm::dvec2>{lo, {lo.x, hi.y}, hi, {hi.x, lo.y}, lo}
                         : std::vector<glm::dvec2>{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}, lo};
    c.knots = clampedUniformTrimKnots(1, 5);
    return c;
}

std::vector<glm::dvec2> trimLoopPolygon(const TrimLoop& loop, int chordsPerSpan, double shift) {
    std::vector<glm::dvec2> points;
    for (const TrimCurve& c : loop.curves) {
        const std::vector<double> breaks = c.spanBreaks();
        for (size_t i = 0; i + 1 < breaks.size(); ++i) {
            const double t0 = breaks[i], step = (breaks[i + 1] - t0) / chordsPerSpan;
            points.push_back(c.evaluate(t0));
            for (int s = 0; s + 1 < chordsPerSpan; ++s)
                points.push_back(c.evaluate(t0 + (s + shift) * step));
        }
    }
    return points;
}

double trimLoopSignedArea(const TrimLoop& loop) {
    const std::vector<glm::dvec2> p = trimLoopPolygon(loop, 32);
    double twice = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        const glm::dvec2 a = p[i], b = p[(i + 1) % p.size()];
        twice += a.x * b.y - b.x * a.y;
    }
    return 0.5 * twice;
}

} // namespace core
