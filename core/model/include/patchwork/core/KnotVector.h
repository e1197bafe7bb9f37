#pragma once
// Knot-vector helpers shared by the evaluators and the exact edits.
#include <algorithm>
#include <span>
#include <vector>

namespace core {

enum class ParamDir { U = 0, V = 1 };

inline constexpr int kMinDegree = 1;
inline constexpr int kMaxDegree = 25; // Open CASCADE's limit; IGES files carry 9 x 12 and more
// The degrees the de Boor evaluator unrolls at compile time; above them it runs the same
// arithmetic in loops.
inline constexpr int kMaxUnrolledDegree = 7;

inline constexpr int index(ParamDir dir) {
    return static_cast<int>(dir);
}
inline constexpr char name(ParamDir dir) {
    return dir == ParamDir::U ? 'u' : 'v';
}

// The span k with knots[k] <= t < knots[k+1], restricted to degree <= k <= count-1; at or
// beyond the upper domain end it returns the last non-empty span, below the lower end the first.
// Precondition: a valid knot vector for `count` control points of `degree`.
// Inline: it runs twice per surface evaluation.
inline int findSpan(std::span<const double> knots, int degree, int count, double t) {
    // Search knots[degree+1 .. count-1] for the first value above t.
    const double* first = knots.data() + degree + 1;
    const double* last = knots.data() + count;
    int span = static_cast<int>(std::upper_bound(first, last, t) - knots.data()) - 1;
    // At the upper end a repeated knot can leave span empty: step back to a non-empty one.
    while (span > degree && !(knots[span] < knots[span + 1]))
        --span;
    return span;
}

// How often `t` occurs in the knot vector (exact comparison: knots are data, not measurements).
int multiplicity(std::span<const double> knots, double t);

// Distinct values with their multiplicities, in order.
struct KnotRun {
    double value;
    int multiplicity;
    bool operator==(const KnotRun&) const = default;
};
std::vector<KnotRun> knotRuns(std::span<const double> knots);

// The values at t of all `count` B-spline basis functions of `degree` (zero outside their
// support; Piegl & Tiller A2.2 on the span of t): for interpolation and fitting.
std::vector<double> basisValues(std::span<const double> knots, int degree, int count, double t);

// Knot vectors for `count` control points of `degree` over [0, 1].
std::vector<double> clampedUniformKnots(int degree, int count);
std::vector<double> uniformKnots(int degree, int count); // unclamped, domain [0, 1]

} // namespace core
