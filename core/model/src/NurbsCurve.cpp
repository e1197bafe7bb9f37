#include "patchwork/core/NurbsCurve.h"

#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/KnotVector.h"
#include "patchwork/core/Text.h"

#include "CurveAlgorithms.h"
#include "HomogeneousCurve.h"

#include <algorithm>
#include <cmath>

namespace core {

namespace {

detail::Curve homogeneousOf(const NurbsCurve& c) {
    detail::Curve h{c.degree(), c.knots(), {}};
    for (size_t i = 0; i < c.points().size(); ++i) {
        const double w = c.weight(i);
        h.points.push_back({c.points()[i] * w, w});
    }
    return h;
}

NurbsCurve fromHomogeneous(const detail::Curve& h, bool rational) {
    CurveData d;
    d.degree = h.degree;
    d.knots = h.knots;
    for (const glm::dvec4& q : h.points) {
        d.points.push_back(glm::dvec3(q) / q.w);
        if (rational)
            d.weights.push_back(q.w);
    }
    return NurbsCurve(std::move(d));
}

} // namespace

std::string curveMessage(std::string surfaceMessage) {
    // The knot-vector rules are a surface direction's: a curve has one direction, unnamed.
    for (const char* named : {"knot vector u ", "nu + du", "du + 1"})
        if (const size_t at = surfaceMessage.find(named); at != std::string::npos)
            surfaceMessage.replace(at, std::string(named).size(),
                                   named[0] == 'k' ? "knot vector " : named[0] == 'n' ? "m + d" : "d + 1");
    return surfaceMessage;
}

std::optional<std::string> curveProblem(const CurveData& d) {
    if (d.degree < 1 || d.degree > kMaxDegree)
        return cat("curve degree is ", d.degree, ", expected 1..", kMaxDegree);
    const int m = int(d.points.size());
    if (m < d.degree + 1)
        return cat("a curve of degree ", d.degree, " needs at least ", d.degree + 1,
                   " control points, it has ", m);
    for (const glm::dvec3& p : d.points)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return std::string("a control point is not finite");
    if (!d.weights.empty()) {
        if (d.weights.size() != d.points.size())
            return cat("the curve has ", d.weights.size(), " weights for ", m, " points");
        for (double w : d.weights)
            if (!(w > 0) || !std::isfinite(w))
                return cat("weight is ", w, ", must be > 0");
    }
    if (const auto problem = validateKnotVector(d.knots, d.degree, m, ParamDir::U))
        return curveMessage(problem->message);
    return std::nullopt;
}

NurbsCurve::NurbsCurve(CurveData data) : m_data(std::move(data)) {
    if (m_data.knots.empty())
        m_data.knots = clampedUniformKnots(m_data.degree, int(m_data.points.size()));
    if (const auto problem = curveProblem(m_data))
        throw Error::badInput(*problem);
}

std::pair<double, double> NurbsCurve::domain() const {
    return {m_data.knots[size_t(m_data.degree)], m_data.knots[m_data.points.size()]};
}

glm::dvec3 NurbsCurve::evaluate(double t) const {
    const glm::dvec4 h = detail::deBoorPointAt<glm::dvec4>(
        m_data.knots, m_data.degree, m_data.points.size(),
        [&](size_t i) { return glm::dvec4(m_data.points[i] * weight(i), weight(i)); }, t);
    return glm::dvec3(h) / h.w;
}

NurbsCurve insertKnot(const NurbsCurve& c, double t, int times) {
    const auto [lo, hi] = c.domain();
    if (!(t >= lo && t <= hi))
        throw Error::refused(cat("knot ", t, " is outside the curve's domain [", lo, ", ", hi, "]"));
    if (multiplicity(c.knots(), t) + times > c.degree())
        throw Error::refused(cat("inserting ", t, " ", times, " time(s) would give multiplicity ",
                                 multiplicity(c.knots(), t) + times, ", above the degree ",
                                 c.degree()));
    detail::Curve h = homogeneousOf(c);
    for (int i = 0; i < times; ++i)
        detail::insertOnce(h, t);
    return fromHomogeneous(h, c.isRational());
}

NurbsCurve clamped(const NurbsCurve& c) {
    const auto [lo, hi] = c.domain();
    return fromHomogeneous(detail::extract(homogeneousOf(c), lo, hi), c.isRational());
}

NurbsCurve segment(const NurbsCurve& c, double a, double b) {
    const auto [lo, hi] = c.domain();
    if (!(a >= lo && b <= hi && a < b))
        throw Error::refused(cat("[", a, ", ", b, "] is not a range inside the curve's domain [", lo, ", ", hi, "]"));
    return fromHomogeneous(detail::extract(homogeneousOf(c), a, b), c.isRational());
}

NurbsCurve elevateDegree(const NurbsCurve& c) {
    if (c.degree() >= kMaxDegree)
        throw Error::refused(cat("the curve's degree is already the maximum, ", kMaxDegree));
    return fromHomogeneous(detail::elevateClamped(homogeneousOf(clamped(c))), c.isRational());
}

NurbsCurve reparametrized(const NurbsCurve& c, double a, double b) {
    const auto [lo, hi] = c.domain();
    CurveData d = c.data();
    for (double& k : d.knots)
        k = a + (k - lo) * (b - a) / (hi - lo);
    d.knots[size_t(d.degree)] = a; // exactly, whatever the rounding
    d.knots[d.points.size()] = b;
    for (size_t i = 0; i < size_t(d.degree); ++i) // clamped ends stay clamped
        if (c.knots()[i] == lo)
            d.knots[i] = a;
    for (size_t i = d.points.size() + 1; i < d.knots.size(); ++i)
        if (c.knots()[i] == hi)
            d.knots[i] = b;
    return NurbsCurve(std::move(d));
}

NurbsCurve reversed(const NurbsCurve& c) {
    CurveData d = c.data();
    std::reverse(d.points.begin(), d.points.end());
    std::reverse(d.weights.begin(), d.weights.end());
    std::reverse(d.knots.begin(), d.knots.end());
    const auto [lo, hi] = c.domain();
    for (double& k : d.knots)
        k = lo + hi - k;
    return NurbsCurve(std::move(d));
}

} // namespace core
