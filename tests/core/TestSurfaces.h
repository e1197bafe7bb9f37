#pragma once
// Random and analytic surfaces for property tests.
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/core/Evaluator.h"

#include <glm/geometric.hpp>

#include <random>

namespace testing_support {

struct RandomSurfaceOptions {
    bool rational = false;
    bool clampedKnots = true;
    bool repeatedInteriorKnots = false;
};

// A knot vector for `count` points of `degree`: clamped or not, optionally with repeated
// interior knots (multiplicity up to the degree), non-uniform spacing.
inline std::vector<double> randomKnots(std::mt19937& rng, int degree, int count,
                                       const RandomSurfaceOptions& o) {
    std::uniform_real_distribution<double> gap(0.2, 1.0);
    double t = -gap(rng);
    std::vector<double> k;
    // Appends `total` knots in runs of random multiplicity (1 unless repeats are asked for).
    auto appendRuns = [&](int total) {
        for (int added = 0; added < total;) {
            int mult = o.repeatedInteriorKnots && rng() % 3 == 0 ? 1 + int(rng() % degree) : 1;
            mult = std::min(mult, total - added);
            k.insert(k.end(), mult, t);
            added += mult;
            t += gap(rng);
        }
    };
    if (o.clampedKnots) {
        k.assign(degree + 1, t);
        t += gap(rng);
        appendRuns(count - degree - 1);
        k.insert(k.end(), degree + 1, t);
    } else {
        appendRuns(count + degree + 1);
    }
    return k;
}

inline core::BSplineSurface randomSurface(std::mt19937& rng, int du, int dv,
                                          const RandomSurfaceOptions& o = {}) {
    std::uniform_real_distribution<double> coord(-2.0, 2.0);
    std::uniform_real_distribution<double> weight(0.3, 3.0);
    for (;;) {
        core::SurfaceData d;
        d.degree[0] = du;
        d.degree[1] = dv;
        d.count[0] = du + 1 + static_cast<int>(rng() % 5);
        d.count[1] = dv + 1 + static_cast<int>(rng() % 5);
        d.knots[0] = randomKnots(rng, du, d.count[0], o);
        d.knots[1] = randomKnots(rng, dv, d.count[1], o);
        for (int j = 0; j < d.count[1]; ++j)
            for (int i = 0; i < d.count[0]; ++i)
                d.points.push_back({i + 0.3 * coord(rng), j + 0.3 * coord(rng), coord(rng)});
        if (o.rational)
            for (size_t i = 0; i < d.points.size(); ++i)
                d.weights.push_back(weight(rng));
        if (!core::validate(d))
            return core::BSplineSurface(std::move(d));
    }
}

// A parameter pair drawn uniformly from the domain.
inline std::pair<double, double> randomParameters(std::mt19937& rng,
                                                  const core::BSplineSurface& s) {
    const auto [u0, u1] = s.domain(core::ParamDir::U);
    const auto [v0, v1] = s.domain(core::ParamDir::V);
    std::uniform_real_distribution<double> fu(u0, u1), fv(v0, v1);
    return {fu(rng), fv(rng)};
}

// Scale of the control net, for relative tolerances.
inline double netScale(const core::BSplineSurface& s) {
    double m = 1.0;
    for (const auto& p : s.points())
        m = std::max(m, glm::length(p));
    return m;
}

inline double distance(const glm::dvec3& a, const glm::dvec3& b) {
    return glm::length(a - b);
}

} // namespace testing_support
