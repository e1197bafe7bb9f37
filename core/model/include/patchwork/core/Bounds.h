#pragma once
#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <limits>

namespace core {

// Axis-aligned box; empty until a point is added.
struct Bounds {
    glm::dvec3 lo{std::numeric_limits<double>::infinity()};
    glm::dvec3 hi{-std::numeric_limits<double>::infinity()};

    bool empty() const { return lo.x > hi.x; }
    void add(const glm::dvec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void add(const Bounds& b) {
        if (!b.empty()) {
            add(b.lo);
            add(b.hi);
        }
    }
    glm::dvec3 center() const { return 0.5 * (lo + hi); }
    glm::dvec3 extent() const { return hi - lo; }
};

} // namespace core
