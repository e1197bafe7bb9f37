// sweep (SurfaceTools.h): rotation-minimising frames along the rail, rigid copies of the
// profile, a loft through them, and the deviation from the ideal sweep measured densely.
#include "patchwork/modeling/SurfaceTools.h"

#include "patchwork/core/Evaluator.h"
#include "patchwork/core/KnotVector.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace modeling {

namespace {

struct Frame {
    glm::dvec3 origin, tangent, normal, binormal;
};

glm::dvec3 tangentAt(const core::NurbsCurve& c, double t) {
    const auto [t0, t1] = c.domain();
    const double h = 1e-6 * (t1 - t0);
    const double a = std::max(t0, t - h), b = std::min(t1, t + h);
    const glm::dvec3 d = c.evaluate(b) - c.evaluate(a);
    if (!(glm::length(d) > 0))
        throw core::Error::refused("the rail stops (its tangent vanishes), so no frame follows it");
    return glm::normalize(d);
}

// Frames at increasing rail parameters, the first normal chosen across the tangent, each next
// one by the double reflection (exact for a frame along a circle or a line; O(h^4) otherwise).
std::vector<Frame> frames(const core::NurbsCurve& rail, const std::vector<double>& ts) {
    std::vector<Frame> out;
    for (double t : ts) {
        const glm::dvec3 x = rail.evaluate(t), tan = tangentAt(rail, t);
        if (out.empty()) {
            glm::dvec3 axis(0.0); // the world axis least along the tangent
            axis[std::abs(tan.x) <= std::abs(tan.y) && std::abs(tan.x) <= std::abs(tan.z) ? 0
                 : std::abs(tan.y) <= std::abs(tan.z)                                   ? 1
                                                                                        : 2] = 1;
            const glm::dvec3 n = glm::normalize(glm::cross(tan, axis));
            out.push_back({x, tan, n, glm::cross(tan, n)});
            continue;
        }
        const Frame& f = out.back();
        const glm::dvec3 v1 = x - f.origin;
        const double c1 = glm::dot(v1, v1);
        glm::dvec3 rL = f.normal, tL = f.tangent;
        if (c1 > 0) {
            rL -= (2.0 / c1) * glm::dot(v1, f.normal) * v1;
            tL -= (2.0 / c1) * glm::dot(v1, f.tangent) * v1;
        }
        const glm::dvec3 v2 = tan - tL;
        const double c2 = glm::dot(v2, v2);
        glm::dvec3 n = c2 > 0 ? rL - (2.0 / c2) * glm::dot(v2, rL) * v2 : rL;
        n = glm::normalize(n - glm::dot(n, tan) * tan); // rounding back into the normal plane
        out.push_back({x, tan, n, glm::cross(tan, n)});
    }
    return out;
}

glm::dvec3 place(const Frame& from, const Frame& to, const glm::dvec3& p) {
    const glm::dvec3 d = p - from.origin;
    return to.origin + glm::dot(d, from.tangent) * to.tangent + glm::dot(d, from.normal) * to.normal +
           glm::dot(d, from.binormal) * to.binormal;
}

std::vector<double> spanBreaks(const core::NurbsCurve& c) {
    const auto [t0, t1] = c.domain();
    std::vector<double> out;
    for (const core::KnotRun& run : core::knotRuns(c.knots()))
        if (run.value >= t0 && run.value <= t1)
            out.push_back(run.value);
    return out;
}

} // namespace

Sweep sweep(const core::NurbsCurve& profile, const core::NurbsCurve& rail, int sections) {
    const std::vector<double> breaks = spanBreaks(rail);
    const int spans = int(breaks.size()) - 1;
    if (sections == 0)
        sections = std::max(5, 4 * spans + 1);
    if (sections < 2)
        throw core::Error::refused("a sweep needs at least two sections");
    const auto [s0, s1] = rail.domain();
    // Section parameters evenly in the rail's parameter, and a fine set between them that the
    // frames are carried along (the reflection is accurate for short steps) and measured at.
    constexpr int kFine = 8;
    std::vector<double> fine;
    for (int k = 0; k < (sections - 1) * kFine; ++k)
        fine.push_back(s0 + (s1 - s0) * k / ((sections - 1) * kFine));
    fine.push_back(s1);
    const std::vector<Frame> F = frames(rail, fine);
    std::vector<core::NurbsCurve> copies;
    for (int k = 0; k < sections; ++k) {
        core::CurveData d = profile.data();
        for (glm::dvec3& p : d.points)
            p = place(F.front(), F[size_t(k * kFine)], p); // rigid: exactly the profile, moved
        copies.emplace_back(std::move(d));
    }
    Loft lofted = loft(copies, 3);
    Sweep out{std::move(lofted.surface), 0.0, sections};
    // The loft's v runs through sectionV[k] at section k; between sections, v follows the rail
    // parameter linearly: the matching parameters the deviation is measured at.
    const auto [u0, u1] = out.surface.domain(core::ParamDir::U);
    const auto [p0, p1] = profile.domain();
    for (size_t f = 0; f < fine.size(); ++f) {
        const int k = std::min(int(f) / kFine, sections - 2);
        const double local = (double(f) - k * kFine) / kFine;
        const double v = lofted.sectionV[size_t(k)] +
                         local * (lofted.sectionV[size_t(k) + 1] - lofted.sectionV[size_t(k)]);
        for (int i = 0; i <= 32; ++i) {
            const double a = double(i) / 32;
            const glm::dvec3 ideal = place(F.front(), F[f], profile.evaluate(p0 + a * (p1 - p0)));
            const glm::dvec3 got = core::evaluateDeBoor(out.surface, u0 + a * (u1 - u0), v).position;
            out.maxDeviation = std::max(out.maxDeviation, glm::length(got - ideal));
        }
    }
    return out;
}

} // namespace modeling
