#pragma once
// The one-parameter B-spline algorithms on homogeneous control points (V: glm::dvec3 for trim
// curves (w u, w v, w), glm::dvec4 for curves in space (w x, w y, w z, w)), shared by TrimCurve
// and NurbsCurve so each exists once.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace core::detail {

// The knot span [knots[k], knots[k + 1]) holding t, k in [degree, n - 1] (n control points):
// the last k there with knots[k] <= t (a binary search: curves from files have hundreds of
// spans).
inline size_t knotSpan(const std::vector<double>& knots, int degree, size_t n, double t) {
    const size_t p = size_t(degree);
    if (p + 1 >= n)
        return p;
    const auto first = knots.begin() + std::ptrdiff_t(p + 1), last = knots.begin() + std::ptrdiff_t(n);
    return size_t(std::upper_bound(first, last, t) - knots.begin()) - 1;
}

// de Boor's algorithm: the homogeneous point at t, of the control points pointAt(i), i < n.
// Only the degree + 1 points of t's span are read, on the stack for the degrees files use.
template <class V, class PointAt>
V deBoorPointAt(const std::vector<double>& knots, int degree, size_t n, const PointAt& pointAt,
                double t) {
    const size_t p = size_t(degree), k = knotSpan(knots, degree, n, t);
    constexpr size_t kOnStack = 32;
    V stack[kOnStack];
    std::vector<V> heap(p + 1 > kOnStack ? p + 1 : 0);
    V* d = p + 1 > kOnStack ? heap.data() : stack;
    for (size_t j = 0; j <= p; ++j)
        d[j] = pointAt(k - p + j);
    for (size_t r = 1; r <= p; ++r)
        for (size_t j = p; j >= r; --j) {
            const size_t i = k - p + j;
            const double denominator = knots[i + p + 1 - r] - knots[i];
            const double alpha = denominator > 0 ? (t - knots[i]) / denominator : 0.0;
            d[j] = (1 - alpha) * d[j - 1] + alpha * d[j];
        }
    return d[p];
}

template <class V>
V deBoorPoint(const std::vector<double>& knots, int degree, const std::vector<V>& points, double t) {
    return deBoorPointAt<V>(knots, degree, points.size(), [&](size_t i) { return points[i]; }, t);
}

// Boehm's insertion of t once (t inside the domain, its multiplicity staying <= degree). k is
// the last index with knots[k] <= t, so t's existing copies sit at k - s + 1 .. k: the points
// there are carried over, never read past the one before.
template <class V>
void insertKnotOnce(std::vector<double>& knots, std::vector<V>& points, int degree, double t) {
    const size_t n = points.size(), p = size_t(degree);
    const size_t k = size_t(std::upper_bound(knots.begin(), knots.end(), t) - knots.begin()) - 1;
    std::vector<V> q(n + 1);
    for (size_t i = 0; i <= n; ++i) {
        if (i + p <= k) {
            q[i] = points[i];
        } else if (i > k || knots[i] == t) {
            q[i] = points[i - 1];
        } else {
            const double alpha = (t - knots[i]) / (knots[i + p] - knots[i]);
            q[i] = (1 - alpha) * points[i - 1] + alpha * points[i];
        }
    }
    knots.insert(knots.begin() + std::ptrdiff_t(k + 1), t);
    points = std::move(q);
}

// Starts the curve at a (inside its domain): inserts a up to multiplicity `degree`, after which
// the curve begins at one control point and the ones before it no longer matter.
template <class V>
void startAt(std::vector<double>& knots, std::vector<V>& points, int degree, double a) {
    while (std::count(knots.begin(), knots.end(), a) < degree)
        insertKnotOnce(knots, points, degree, a);
    const size_t k = size_t(std::upper_bound(knots.begin(), knots.end(), a) - knots.begin()) - 1;
    const size_t drop = k - size_t(degree);
    knots.erase(knots.begin(), knots.begin() + std::ptrdiff_t(drop));
    knots.front() = a;
    points.erase(points.begin(), points.begin() + std::ptrdiff_t(drop));
}

// The same curve run backwards, its parameter negated (t -> -t).
template <class V> void reverseCurve(std::vector<double>& knots, std::vector<V>& points) {
    std::reverse(points.begin(), points.end());
    std::reverse(knots.begin(), knots.end());
    for (double& k : knots)
        k = -k;
}

// The part over [t0, t1], clamped at both ends, same parametrisation.
template <class V>
void segment(std::vector<double>& knots, std::vector<V>& points, int degree, double t0, double t1) {
    startAt(knots, points, degree, t0);
    reverseCurve(knots, points);
    startAt(knots, points, degree, -t1);
    reverseCurve(knots, points);
}

} // namespace core::detail
