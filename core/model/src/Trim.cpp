#include "patchwork/core/Trim.h"

#include "patchwork/core/Text.h"

#include "CurveAlgorithms.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace core {

namespace {

constexpr int kMaxTrimDegree = 25;

glm::dvec3 homogeneous(const TrimCurve& c, size_t i) {
    const double w = c.weights.empty() ? 1.0 : c.weights[i];
    return {c.points[i].x * w, c.points[i].y * w, w};
}

glm::dvec2 project(const glm::dvec3& h) {
    return {h.x / h.z, h.y / h.z};
}

// The curve's Bezier arcs (homogeneous control points), in parameter order.
std::vector<std::vector<glm::dvec3>> bezierArcs(const TrimCurve& c) {
    std::vector<double> knots = c.knots;
    std::vector<glm::dvec3> points;
    for (size_t i = 0; i < c.points.size(); ++i)
        points.push_back(homogeneous(c, i));
    const int p = c.degree;
    const auto [lo, hi] = c.domain();
    // Every distinct knot value of the domain to multiplicity >= p.
    std::vector<double> values;
    for (double k : c.knots)
        if (k >= lo && k <= hi && (values.empty() || values.back() != k))
            values.push_back(k);
    for (double value : values) {
        const auto count = std::count(knots.begin(), knots.end(), value);
        for (auto m = count; m < p; ++m)
            detail::insertKnotOnce(knots, points, p, value);
    }
    std::vector<std::vector<glm::dvec3>> arcs;
    for (size_t k = size_t(p); k + 1 < knots.size() && k < points.size(); ++k)
        if (knots[k] >= lo && knots[k + 1] <= hi && knots[k] < knots[k + 1])
            arcs.emplace_back(points.begin() + std::ptrdiff_t(k - p),
                              points.begin() + std::ptrdiff_t(k + 1));
    return arcs;
}

glm::dvec3 deCasteljau(std::vector<glm::dvec3> work, double t) {
    for (size_t level = 1; level < work.size(); ++level)
        for (size_t i = 0; i + level < work.size(); ++i)
            work[i] += t * (work[i + 1] - work[i]);
    return work[0];
}

void splitArc(const std::vector<glm::dvec3>& arc, std::vector<glm::dvec3>& lower,
              std::vector<glm::dvec3>& upper) {
    std::vector<glm::dvec3> work = arc;
    const size_t n = arc.size();
    lower.resize(n);
    upper.resize(n);
    for (size_t level = 0; level < n; ++level) {
        lower[level] = work[0];
        upper[n - 1 - level] = work[n - 1 - level];
        for (size_t i = 0; i + 1 < n - level; ++i)
            work[i] = 0.5 * (work[i] + work[i + 1]);
    }
}

bool monotoneInV(const std::vector<glm::dvec3>& arc) {
    bool up = true, down = true;
    for (size_t i = 0; i + 1 < arc.size(); ++i) {
        const double a = arc[i].y / arc[i].z, b = arc[i + 1].y / arc[i + 1].z;
        up &= b >= a;
        down &= b <= a;
    }
    return up || down;
}

} // namespace

std::pair<double, double> TrimCurve::domain() const {
    return {knots[size_t(degree)], knots[points.size()]};
}

glm::dvec2 TrimCurve::evaluate(double t) const {
    return project(detail::deBoorPointAt<glm::dvec3>(
        knots, degree, points.size(), [&](size_t i) { return homogeneous(*this, i); }, t));
}

std::vector<double> clampedUniformTrimKnots(int degree, int count) {
    std::vector<double> k(size_t(degree) + 1, 0.0);
    const int interior = count - degree - 1;
    for (int i = 1; i <= interior; ++i)
        k.push_back(double(i) / (interior + 1));
    k.insert(k.end(), size_t(degree) + 1, 1.0);
    return k;
}

std::optional<std::string> trimCurveProblem(const TrimCurve& c) {
    if (c.degree < 1 || c.degree > kMaxTrimDegree)
        return cat("trim curve degree is ", c.degree, ", expected 1..", kMaxTrimDegree);
    const size_t m = c.points.size();
    if (m < size_t(c.degree) + 1)
        return cat("trim curve of degree ", c.degree, " has ", m, " control point(s), needs at least ",
                   c.degree + 1);
    if (c.knots.size() != m + size_t(c.degree) + 1)
        return cat("trim curve knot vector has ", c.knots.size(), " values, expected m + d + 1 = ",
                   m + size_t(c.degree) + 1);
    for (size_t i = 0; i < c.knots.size(); ++i) {
        if (!std::isfinite(c.knots[i]))
            return cat("trim curve knot ", i, " is not a finite number");
        if (i > 0 && c.knots[i] < c.knots[i - 1])
            return cat("trim curve knots decrease at value ", i, " (", c.knots[i - 1], " then ",
                       c.knots[i], ")");
    }
    for (size_t i = 1; i + 1 < c.knots.size(); ++i) {
        const auto multiplicity = std::count(c.knots.begin(), c.knots.end(), c.knots[i]);
        if (multiplicity > c.degree + 1)
            return cat("trim curve knot ", c.knots[i], " has multiplicity ", multiplicity,
                       ", above degree + 1");
    }
    const auto [lo, hi] = c.domain();
    if (!(lo < hi))
        return cat("trim curve has an empty parameter range [", lo, ", ", hi, "]");
    if (!c.weights.empty() && c.weights.size() != m)
        return cat("trim curve has ", c.weights.size(), " weights for ", m, " points");
    for (size_t i = 0; i < c.weights.size(); ++i)
        if (!(c.weights[i] > 0))
            return cat("trim curve weight ", i, " is ", c.weights[i], ", must be > 0");
    for (const glm::dvec2& p : c.points)
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            return std::string("trim curve control point is not finite");
    return std::nullopt;
}

std::optional<TrimLoopProblem> trimLoopProblem(const TrimLoop& loop, double u0, double u1,
                                               double v0, double v1) {
    if (loop.curves.empty())
        return TrimLoopProblem{0, "trim loop has no curves"};
    const double tolerance = 1e-9 * std::hypot(u1 - u0, v1 - v0);
    for (size_t i = 0; i < loop.curves.size(); ++i) {
        const TrimCurve& c = loop.curves[i];
        const glm::dvec2 end = c.end();
        const glm::dvec2 next = loop.curves[(i + 1) % loop.curves.size()].start();
        const double gap = glm::length(next - end);
        if (gap > tolerance)
            return TrimLoopProblem{
                i, cat("trim loop is open: curve ", i + 1, " ends at (", end.x, ", ", end.y,
                       ") but curve ", (i + 1) % loop.curves.size() + 1, " starts at (", next.x,
                       ", ", next.y, "), a gap of ", gap)};
        // Inside the domain: checked on the curve itself, 16 samples per knot span.
        const auto [lo, hi] = c.domain();
        for (size_t k = size_t(c.degree); k < c.points.size(); ++k) {
            const double a = std::max(lo, c.knots[k]), b = std::min(hi, c.knots[k + 1]);
            if (!(a < b))
                continue;
            for (int s = 0; s <= 16; ++s) {
                const glm::dvec2 p = c.evaluate(a + (b - a) * s / 16.0);
                if (p.x < u0 - tolerance || p.x > u1 + tolerance || p.y < v0 - tolerance ||
                    p.y > v1 + tolerance)
                    return TrimLoopProblem{
                        i, cat("trim curve ", i + 1, " leaves the domain [", u0, ", ", u1, "] x [",
                               v0, ", ", v1, "] at (", p.x, ", ", p.y, ")")};
            }
        }
    }
    return std::nullopt;
}

std::optional<TrimLoopsProblem> trimLoopsProblem(const std::vector<TrimLoop>& loops, double u0,
                                                 double u1, double v0, double v1) {
    for (size_t i = 0; i < loops.size(); ++i) {
        for (size_t c = 0; c < loops[i].curves.size(); ++c)
            if (auto problem = trimCurveProblem(loops[i].curves[c]))
                return TrimLoopsProblem{i, c, std::move(*problem)};
        if (auto problem = trimLoopProblem(loops[i], u0, u1, v0, v1))
            return TrimLoopsProblem{i, std::nullopt, std::move(problem->message)};
    }
    return std::nullopt;
}

TrimRegion::TrimRegion(const std::vector<TrimLoop>& loops, double u0, double u1, double v0,
                       double v1)
    : m_u0(u0), m_u1(u1), m_v0(v0), m_v1(v1) {
    m_trimmed = !loops.empty();
    m_domainCounts = std::none_of(loops.begin(), loops.end(), [](const TrimLoop& l) {
        return l.kind == TrimLoop::Kind::Outer;
    });
    std::vector<std::vector<glm::dvec3>> pending;
    for (const TrimLoop& loop : loops)
        for (const TrimCurve& curve : loop.curves)
            for (auto& arc : bezierArcs(curve))
                pending.push_back(std::move(arc));
    // Split until monotone in v (variation diminishing: a monotone control polygon makes a
    // monotone arc, rational ones too).
    struct Work {
        std::vector<glm::dvec3> arc;
        int depth;
    };
    std::vector<Work> stack;
    for (auto& arc : pending)
        stack.push_back({std::move(arc), 0});
    while (!stack.empty()) {
        Work w = std::move(stack.back());
        stack.pop_back();
        if (!monotoneInV(w.arc) && w.depth < 40) {
            std::vector<glm::dvec3> lower, upper;
            splitArc(w.arc, lower, upper);
            stack.push_back({std::move(upper), w.depth + 1});
            stack.push_back({std::move(lower), w.depth + 1});
            continue;
        }
        Piece piece;
        piece.uLo = piece.vLo = INFINITY;
        piece.uHi = piece.vHi = -INFINITY;
        for (const glm::dvec3& h : w.arc) {
            const glm::dvec2 p = project(h);
            piece.uLo = std::min(piece.uLo, p.x);
            piece.uHi = std::max(piece.uHi, p.x);
            piece.vLo = std::min(piece.vLo, p.y);
            piece.vHi = std::max(piece.vHi, p.y);
        }
        // Boxes of eighths of the arc for crossedBy: tight enough to tell a piece of surface
        // well inside a hole from one the curve crosses.
        std::vector<std::vector<glm::dvec3>> parts{w.arc};
        for (int level = 0; level < 3; ++level) {
            std::vector<std::vector<glm::dvec3>> halves;
            for (const auto& part : parts) {
                std::vector<glm::dvec3> lower, upper;
                splitArc(part, lower, upper);
                halves.push_back(std::move(lower));
                halves.push_back(std::move(upper));
            }
            parts = std::move(halves);
        }
        for (const auto& part : parts) {
            glm::dvec4 box(INFINITY, -INFINITY, INFINITY, -INFINITY);
            for (const glm::dvec3& h : part) {
                const glm::dvec2 q = project(h);
                box = {std::min(box[0], q.x), std::max(box[1], q.x), std::min(box[2], q.y),
                       std::max(box[3], q.y)};
            }
            m_boxes.push_back(box);
        }
        const double first = project(w.arc.front()).y, last = project(w.arc.back()).y;
        if (first == last)
            continue; // horizontal: a ray along +u never crosses it
        piece.rising = last > first;
        // The v range of a monotone arc is that of its ends (tighter than its hull's).
        piece.vLo = std::min(first, last);
        piece.vHi = std::max(first, last);
        piece.points = std::move(w.arc);
        m_pieces.push_back(std::move(piece));
    }
    const size_t bands = std::clamp<size_t>(m_pieces.size(), 1, 512);
    m_buckets.assign(bands, {});
    const double height = std::max(m_v1 - m_v0, 1e-300);
    for (size_t i = 0; i < m_pieces.size(); ++i) {
        const auto band = [&](double v) {
            return size_t(std::clamp((v - m_v0) / height * double(bands), 0.0, double(bands - 1)));
        };
        for (size_t b = band(m_pieces[i].vLo); b <= band(m_pieces[i].vHi); ++b)
            m_buckets[b].push_back(int(i));
    }
}

double TrimRegion::crossingU(const Piece& piece, double v) const {
    // The point at height v of an arc monotone in v: regula falsi with the Illinois rule on
    // f(t) = v(t) - v, which keeps a bracket (so it cannot leave the arc) and converges
    // superlinearly; it stops when the bracket no longer shrinks or f is exactly zero.
    double lo = 0, hi = 1;
    double fLo = project(piece.points.front()).y - v, fHi = project(piece.points.back()).y - v;
    if (fLo == 0)
        return project(piece.points.front()).x; // the arc starts (or ends) at height v
    if (fHi == 0)
        return project(piece.points.back()).x;
    glm::dvec2 p = project(piece.points.front());
    int side = 0;
    for (int i = 0; i < 100; ++i) {
        double t = (lo * fHi - hi * fLo) / (fHi - fLo);
        if (!(t > lo && t < hi))
            t = 0.5 * (lo + hi);
        if (!(t > lo && t < hi))
            break; // the bracket is down to adjacent doubles
        p = project(deCasteljau(piece.points, t));
        const double f = p.y - v;
        if (f == 0)
            break;
        if ((f < 0) == (fLo < 0)) {
            lo = t;
            fLo = f;
            if (side == -1)
                fHi *= 0.5; // Illinois: the stale end's weight halves
            side = -1;
        } else {
            hi = t;
            fHi = f;
            if (side == 1)
                fLo *= 0.5;
            side = 1;
        }
        if (hi - lo < 1e-15)
            break;
    }
    return p.x;
}

bool TrimRegion::contains(double u, double v) const {
    if (!m_trimmed)
        return true;
    const size_t bands = m_buckets.size();
    const double height = std::max(m_v1 - m_v0, 1e-300);
    const size_t band =
        size_t(std::clamp((v - m_v0) / height * double(bands), 0.0, double(bands - 1)));
    int crossings = m_domainCounts ? 1 : 0;
    for (int index : m_buckets[band]) {
        const Piece& piece = m_pieces[size_t(index)];
        if (!(v >= piece.vLo && v < piece.vHi)) // half-open: a joint counts once
            continue;
        if (u < piece.uLo)
            ++crossings;
        else if (u < piece.uHi && u < crossingU(piece, v))
            ++crossings;
    }
    return crossings % 2 == 1;
}

bool TrimRegion::containsWithin(double u, double v, const glm::dvec3& su, const glm::dvec3& sv,
                                double distance) const {
    if (contains(u, v))
        return true;
    const double speedU = std::sqrt(su.x * su.x + su.y * su.y + su.z * su.z);
    const double speedV = std::sqrt(sv.x * sv.x + sv.y * sv.y + sv.z * sv.z);
    // The surface is linear only near (u, v): a reach of a thousandth of the domain at most
    // (near a pole, where the speed vanishes, distance / speed would span the domain).
    const double du = speedU > 0 ? std::min(distance / speedU, 1e-3 * (m_u1 - m_u0)) : 0;
    const double dv = speedV > 0 ? std::min(distance / speedV, 1e-3 * (m_v1 - m_v0)) : 0;
    if (!(distance > 0) || (du == 0 && dv == 0))
        return false;
    constexpr double k = 0.70710678118654752;
    constexpr double kProbes[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {k, k}, {k, -k}, {-k, k}, {-k, -k}};
    for (const auto& p : kProbes)
        if (contains(std::clamp(u + p[0] * du, m_u0, m_u1), std::clamp(v + p[1] * dv, m_v0, m_v1)))
            return true;
    return false;
}

bool TrimRegion::crossedBy(double u0, double u1, double v0, double v1) const {
    for (const glm::dvec4& b : m_boxes)
        if (b[0] <= u1 && b[1] >= u0 && b[2] <= v1 && b[3] >= v0)
            return true;
    return false;
}

} // namespace core
