#include "patchwork/core/KnotVector.h"

#include <algorithm>

namespace core {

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

std::vector<double> basisValues(std::span<const double> knots, int degree, int count, double t) {
    const int k = findSpan(knots, degree, count, t);
    std::vector<double> n(size_t(degree) + 1, 0.0), left(size_t(degree) + 1), right(size_t(degree) + 1);
    n[0] = 1.0;
    for (int j = 1; j <= degree; ++j) {
        left[size_t(j)] = t - knots[size_t(k + 1 - j)];
        right[size_t(j)] = knots[size_t(k + j)] - t;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            const double temp = n[size_t(r)] / (right[size_t(r + 1)] + left[size_t(j - r)]);
            n[size_t(r)] = saved + right[size_t(r + 1)] * temp;
            saved = left[size_t(j - r)] * temp;
        }
        n[size_t(j)] = saved;
    }
    std::vector<double> all(size_t(count), 0.0);
    for (int j = 0; j <= degree; ++j)
        all[size_t(k - degree + j)] = n[size_t(j)];
    return all;
}

} // namespace core
