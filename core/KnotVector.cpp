#include "KnotVector.h"

#include <algorithm>

namespace core {

int findSpan(std::span<const double> knots, int degree, int count, double t) {
    // Search knots[degree+1 .. count-1] for the first value above t.
    const auto first = knots.begin() + degree + 1;
    const auto last = knots.begin() + count;
    int span = static_cast<int>(std::upper_bound(first, last, t) - knots.begin()) - 1;
    // At the upper end a repeated knot can leave span empty: step back to a non-empty one.
    while (span > degree && !(knots[span] < knots[span + 1]))
        --span;
    return span;
}

int multiplicity(std::span<const double> knots, double t) {
    const auto range = std::equal_range(knots.begin(), knots.end(), t);
    return static_cast<int>(range.second - range.first);
}

std::vector<KnotRun> knotRuns(std::span<const double> knots) {
    std::vector<KnotRun> runs;
    for (double k : knots) {
        if (!runs.empty() && runs.back().value == k)
            ++runs.back().multiplicity;
        else
            runs.push_back({k, 1});
    }
    return runs;
}

std::vector<double> clampedUniformKnots(int degree, int count) {
    std::vector<double> knots;
    const int spans = count - degree;
    knots.insert(knots.end(), degree + 1, 0.0);
    for (int i = 1; i < spans; ++i)
        knots.push_back(static_cast<double>(i) / spans);
    knots.insert(knots.end(), degree + 1, 1.0);
    return knots;
}

std::vector<double> uniformKnots(int degree, int count) {
    // Equal spacing, scaled so the domain [knots[degree], knots[count]] is [0, 1].
    const int spans = count - degree;
    std::vector<double> knots;
    for (int i = 0; i < count + degree + 1; ++i)
        knots.push_back(static_cast<double>(i - degree) / spans);
    return knots;
}

} // namespace core
