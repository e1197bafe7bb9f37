#include "patchwork/tessellation/PatchTessellation.h"

#include "Internal.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace tessellation {
namespace {

// The width of the grid cell around x along one direction.
double cellWidth(const std::vector<double>& lines, double x) {
    if (lines.size() < 2)
        return 1;
    auto it = std::upper_bound(lines.begin(), lines.end(), x);
    size_t i = it == lines.begin() ? 0 : size_t(it - lines.begin()) - 1;
    i = std::min(i, lines.size() - 2);
    return lines[i + 1] - lines[i];
}

double distanceToSegment3(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 ab = b - a;
    const double length2 = glm::dot(ab, ab);
    const double t = length2 > 0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * ab));
}

struct Sampler {
    const core::BSplineSurface& surface;
    const std::vector<double>& us;
    const std::vector<double>& vs;
    double tolerance, cellFraction;
    core::EvaluatorKind evaluator;
    double deviation = 0;

    glm::dvec3 onSurface(glm::dvec2 uv) const {
        return core::evaluate(evaluator, surface, uv.x, uv.y).position;
    }

    // Appends the samples of (t0, t1]: halves the interval until its edge is short enough in
    // (u, v) and close enough to the surface along the curve.
    void refine(const core::TrimCurve& c, double t0, glm::dvec2 a, glm::dvec3 pa, double t1,
                glm::dvec2 b, glm::dvec3 pb, int depth, std::vector<glm::dvec2>& out) {
        const glm::dvec2 middle = 0.5 * (a + b);
        // Short against the grid cell in each direction on its own: measured against the
        // narrower one, an edge along a sliver face (1.8 by 1.5e-6, in a real IGES file) halved
        // 2^24 times.
        const glm::dvec2 cell(cellWidth(us, middle.x), cellWidth(vs, middle.y));
        double worst = 0;
        glm::dvec2 mid{};
        glm::dvec3 pmid{};
        for (double s : {0.25, 0.5, 0.75}) {
            const glm::dvec2 q = c.evaluate(t0 + s * (t1 - t0));
            const glm::dvec3 pq = onSurface(q);
            worst = std::max(worst, distanceToSegment3(pq, pa, pb));
            // In (u, v) too: the edge must follow the curve where the surface is flat.
            const glm::dvec2 ab = b - a;
            const double l2 = glm::dot(ab, ab);
            const double t = l2 > 0 ? std::clamp(glm::dot(q - a, ab) / l2, 0.0, 1.0) : 0.0;
            worst = std::max(worst, glm::length(q - (a + t * ab)) * worldPerUv);
            if (s == 0.5) {
                mid = q;
                pmid = pq;
            }
        }
        // And the edge itself on the surface: the mesh's edge is the straight line between the
        // ends in space, the surface's points at the same parameters bulge from it.
        worst = std::max(worst, glm::length(onSurface(middle) - 0.5 * (pa + pb)));
        const bool fine = worst <= tolerance && std::abs(b.x - a.x) <= cellFraction * cell.x &&
                          std::abs(b.y - a.y) <= cellFraction * cell.y;
        if (fine || depth >= 24) {
            deviation = std::max(deviation, worst);
            out.push_back(b);
            return;
        }
        const double tm = 0.5 * (t0 + t1);
        refine(c, t0, a, pa, tm, mid, pmid, depth + 1, out);
        refine(c, tm, mid, pmid, t1, b, pb, depth + 1, out);
    }

    // The patch's size over its larger parameter width: a (u, v) sagitta in world units.
    double worldPerUv = 0;
};

} // namespace

SampledLoops sampleTrimLoops(const core::BSplineSurface& surface,
                             const std::vector<core::TrimLoop>& loops, const std::vector<double>& us,
                             const std::vector<double>& vs, double tolerance, double cellFraction,
                             core::EvaluatorKind evaluator) {
    Sampler sampler{surface, us, vs, tolerance, cellFraction, evaluator};
    const double uWidth = us.back() - us.front(), vWidth = vs.back() - vs.front();
    sampler.worldPerUv = patchSize(surface) / std::max(std::max(uWidth, vWidth), 1e-300);

    SampledLoops result;
    for (const core::TrimLoop& loop : loops) {
        std::vector<glm::dvec2> polyline;
        for (const core::TrimCurve& c : loop.curves) {
            const std::vector<double> breaks = c.spanBreaks();
            glm::dvec2 a = c.evaluate(breaks.front());
            if (polyline.empty())
                polyline.push_back(a);
            else
                a = polyline.back(); // the chain's joint, once
            glm::dvec3 pa = sampler.onSurface(a);
            for (size_t i = 0; i + 1 < breaks.size(); ++i) {
                const glm::dvec2 b = c.evaluate(breaks[i + 1]);
                const glm::dvec3 pb = sampler.onSurface(b);
                sampler.refine(c, breaks[i], a, pa, breaks[i + 1], b, pb, 0, polyline);
                a = polyline.back();
                pa = pb;
            }
        }
        if (polyline.size() > 1)
            polyline.pop_back(); // the loop's end is its start
        result.loops.push_back(std::move(polyline));
    }
    result.deviation = sampler.deviation;
    return result;
}

} // namespace tessellation
