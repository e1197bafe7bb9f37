#pragma once
// Graphs z = a x^2 + b y^2 as exact bicubic Bezier patches, and where a ray meets them (the
// analytic truth for the exit and normal-fan tests).
#include "patchwork/core/BSplineSurface.h"

#include <glm/vec3.hpp>

#include <cmath>
#include <vector>

namespace render_test {

// z = a x^2 + b y^2 over [x0, x0 + w] x [y0, y0 + w] as one bicubic Bezier patch: x and y
// linear in (s, t), z from the blossom of x^2 (and y^2) at the degree-3 knots.
inline core::BSplineSurface quadraticGraph(double a, double b, double x0, double y0, double w) {
    auto blossom = [](double lo, double hi, int i) { // i arguments at hi, 3 - i at lo
        const double v[3] = {i > 2 ? hi : lo, i > 1 ? hi : lo, i > 0 ? hi : lo};
        return (v[0] * v[1] + v[0] * v[2] + v[1] * v[2]) / 3.0;
    };
    core::BSplineSurface s;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            s.setPoint(i, j,
                       {x0 + w * i / 3.0, y0 + w * j / 3.0,
                        a * blossom(x0, x0 + w, i) + b * blossom(y0, y0 + w, j)});
    return s;
}

// Every t > 0 where O + t d meets z = a x^2 + b y^2 with x in [xLo, xHi], y in [yLo, yHi].
inline std::vector<double> graphRoots(double a, double b, double xLo, double xHi, double yLo,
                                      double yHi, const glm::dvec3& o, const glm::dvec3& d) {
    const double qa = a * d.x * d.x + b * d.y * d.y;
    const double qb = 2 * (a * o.x * d.x + b * o.y * d.y) - d.z;
    const double qc = a * o.x * o.x + b * o.y * o.y - o.z;
    std::vector<double> candidates, roots;
    if (std::abs(qa) < 1e-300) {
        if (qb != 0)
            candidates.push_back(-qc / qb);
    } else {
        const double disc = qb * qb - 4 * qa * qc;
        if (disc < 0)
            return roots;
        const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb)); // stable pair
        candidates.push_back(q / qa);
        if (q != 0)
            candidates.push_back(qc / q);
    }
    for (const double t : candidates) {
        const glm::dvec3 p = o + t * d;
        if (t > 0 && p.x >= xLo && p.x <= xHi && p.y >= yLo && p.y <= yHi)
            roots.push_back(t);
    }
    return roots;
}

} // namespace render_test
