#include "patchwork/render/BezierClip.h"

#include "patchwork/render/PlaneRay.h"

#include "HullTests.h"

#include "patchwork/core/BezierPatch.h"
#include "patchwork/core/Evaluator.h"
#include "patchwork/core/SurfaceEdits.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace render {

namespace {

constexpr int kMaxSplits = 160; // per box lineage: far below double's resolution of [0, 1]

// One box of the search: a Bezier net in the ray's frame, homogeneous (f1 w, f2 w, t w, w),
// kept in the search's arena at `offset`.
struct Box {
    size_t source; // which of the nets searched
    int depth;
    double s0, s1, r0, r1; // its part of the piece's [0, 1]^2
    size_t offset;
    double tLow, tHigh;
};

struct Later {
    bool operator()(const Box& a, const Box& b) const { return a.tLow > b.tLow; }
};

struct Extent {
    double lo[4], hi[4]; // f1, f2, f1 + f2, f1 - f2; then t separately
    double tLo, tHi;
};

Extent extentOf(const glm::dvec4* net, size_t count) {
    Extent e;
    for (int k = 0; k < 4; ++k) {
        e.lo[k] = INFINITY;
        e.hi[k] = -INFINITY;
    }
    e.tLo = INFINITY;
    e.tHi = -INFINITY;
    for (size_t k = 0; k < count; ++k) {
        const glm::dvec4& h = net[k];
        const double inverse = 1.0 / h.w;
        const double f1 = h.x * inverse, f2 = h.y * inverse, t = h.z * inverse;
        const double values[4] = {f1, f2, f1 + f2, f1 - f2};
        for (int k = 0; k < 4; ++k) {
            e.lo[k] = std::min(e.lo[k], values[k]);
            e.hi[k] = std::max(e.hi[k], values[k]);
        }
        e.tLo = std::min(e.tLo, t);
        e.tHi = std::max(e.tHi, t);
    }
    return e;
}

// The ray meets the piece only if the origin lies in the hull of the (f1, f2) points: each of
// four directions must see points on both sides.
bool mayContainRoot(const Extent& e) {
    for (int k = 0; k < 4; ++k)
        if (e.lo[k] > 0 || e.hi[k] < 0)
            return false;
    return true;
}

// How much the net varies along u and along v (in the ray's frame): split the larger.
double lengthSquared(const glm::dvec3& d) { return glm::dot(d, d); }

bool splitAlongU(const glm::dvec4* net, int nu, int nv) {
    double alongU = 0, alongV = 0;
    auto projected = [](const glm::dvec4& h) { return glm::dvec3(h) / h.w; };
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const glm::dvec3 p = projected(net[i + j * nu]);
            if (i + 1 < nu)
                alongU = std::max(alongU, lengthSquared(projected(net[i + 1 + j * nu]) - p));
            if (j + 1 < nv)
                alongV = std::max(alongV, lengthSquared(projected(net[i + (j + 1) * nu]) - p));
        }
    return alongU >= alongV;
}

// Newton on the patch from the centre of a box small enough to stop on, kept only when it
// stays inside the box (grown by its own size): the box bounds the root in 3D to the
// tolerance, Newton then gives its distance along the ray exactly even at grazing angles,
// where points within the tolerance of the ray spread far along it.
std::optional<glm::dvec3> polish(const core::BSplineSurface& surface, const PlaneRay& frame,
                                 double u, double v, double uLo, double uHi, double vLo,
                                 double vHi, double tolerance) {
    const double gu = uHi - uLo, gv = vHi - vLo;
    for (int iteration = 0; iteration < 12; ++iteration) {
        const core::SurfacePoint p = core::evaluateDeBoor(surface, u, v);
        const glm::dvec3 x = p.position - frame.origin;
        const double f1 = glm::dot(frame.n1, x), f2 = glm::dot(frame.n2, x);
        if (std::hypot(f1, f2) < 1e-3 * tolerance)
            return glm::dvec3(u, v, glm::dot(frame.direction, x));
        const double j11 = glm::dot(frame.n1, p.du), j12 = glm::dot(frame.n1, p.dv);
        const double j21 = glm::dot(frame.n2, p.du), j22 = glm::dot(frame.n2, p.dv);
        const double det = j11 * j22 - j12 * j21;
        if (!(std::abs(det) > 0))
            return std::nullopt;
        u -= (j22 * f1 - j12 * f2) / det;
        v -= (j11 * f2 - j21 * f1) / det;
        if (!(u >= uLo - gu && u <= uHi + gu && v >= vLo - gv && v <= vHi + gv))
            return std::nullopt;
    }
    return std::nullopt;
}

} // namespace

std::vector<BezierNet> bezierNets(const core::BSplineSurface& surface, double u0, double u1,
                                  double v0, double v1) {
    auto breaks = [&](core::ParamDir dir, double lo, double hi) {
        std::vector<double> values{lo};
        for (const auto& run : core::knotRuns(surface.knots(dir)))
            if (run.value > lo && run.value < hi)
                values.push_back(run.value);
        values.push_back(hi);
        return values;
    };
    const std::vector<double> us = breaks(core::ParamDir::U, u0, u1);
    const std::vector<double> vs = breaks(core::ParamDir::V, v0, v1);
    std::vector<BezierNet> nets;
    for (size_t j = 0; j + 1 < vs.size(); ++j)
        for (size_t i = 0; i + 1 < us.size(); ++i) {
            const core::BSplineSurface bezier =
                core::extractRegion(surface, us[i], us[i + 1], vs[j], vs[j + 1]);
            BezierNet net;
            net.du = bezier.degree(core::ParamDir::U);
            net.dv = bezier.degree(core::ParamDir::V);
            net.u0 = us[i];
            net.u1 = us[i + 1];
            net.v0 = vs[j];
            net.v1 = vs[j + 1];
            net.surface = &surface;
            const int nu = bezier.count(core::ParamDir::U), nv = bezier.count(core::ParamDir::V);
            for (int b = 0; b < nv; ++b)
                for (int a = 0; a < nu; ++a) {
                    const double w = bezier.weight(a, b);
                    net.points.push_back(glm::dvec4(bezier.point(a, b) * w, w));
                }
            nets.push_back(std::move(net));
        }
    return nets;
}

std::optional<ClipHit> nearestRoot(const std::vector<const BezierNet*>& nets, const PlaneRay& frame,
                                   double tMin, double tMax, double tolerance, size_t* boxes) {
    // Nets live in one arena per thread, boxes in a heap by their nearest possible distance:
    // no allocation per box.
    thread_local std::vector<glm::dvec4> arena;
    thread_local std::vector<Box> heap;
    arena.clear();
    heap.clear();
    size_t largest = 0;
    for (const BezierNet* net : nets)
        largest = std::max(largest, net->points.size());
    std::vector<glm::dvec4> work(largest);
    // Keeps the box when its net may hold a root in range (its net already at box.offset).
    auto push = [&](Box box, size_t count) {
        const Extent e = extentOf(arena.data() + box.offset, count);
        if (!mayContainRoot(e) || e.tHi <= tMin || e.tLo >= tMax)
            return false;
        const glm::dvec4* net = arena.data() + box.offset;
        if (hullMissesRay(int(count), [&](int k, double& x, double& y, double& near) {
                x = net[k].x; // (f1 w, f2 w): the same angles as (f1, f2), w > 0
                y = net[k].y;
                near = tolerance * net[k].w;
            }))
            return false;
        box.tLow = e.tLo;
        box.tHigh = e.tHi;
        heap.push_back(box);
        std::push_heap(heap.begin(), heap.end(), Later{});
        return true;
    };
    for (size_t n = 0; n < nets.size(); ++n) {
        const size_t offset = arena.size();
        for (const glm::dvec4& h : nets[n]->points) {
            const glm::dvec3 x = glm::dvec3(h) / h.w - frame.origin;
            arena.push_back(glm::dvec4(glm::dot(frame.n1, x), glm::dot(frame.n2, x),
                                       glm::dot(frame.direction, x), 1.0) *
                            h.w);
        }
        if (!push(Box{n, 0, 0, 1, 0, 1, offset, 0, 0}, nets[n]->points.size()))
            arena.resize(offset);
    }
    while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end(), Later{});
        const Box box = heap.back();
        heap.pop_back();
        if (boxes)
            ++*boxes;
        const BezierNet& net = *nets[box.source];
        const int nu = net.du + 1, nv = net.dv + 1;
        const size_t count = size_t(nu) * nv;
        const Extent e = extentOf(arena.data() + box.offset, count);
        const bool small = e.hi[0] - e.lo[0] < tolerance && e.hi[1] - e.lo[1] < tolerance &&
                           e.tHi - e.tLo < tolerance;
        if (small || box.depth >= kMaxSplits) {
            // The nearest root, to within the box: every other box starts farther.
            auto u = [&](double x) { return net.u0 + x * (net.u1 - net.u0); };
            auto v = [&](double x) { return net.v0 + x * (net.v1 - net.v0); };
            const double s = 0.5 * (box.s0 + box.s1), r = 0.5 * (box.r0 + box.r1);
            ClipHit hit{box.source, 0.5 * (e.tLo + e.tHi), u(s), v(r), small};
            if (net.surface)
                if (const auto exact = polish(*net.surface, frame, hit.u, hit.v, u(box.s0),
                                              u(box.s1), v(box.r0), v(box.r1), tolerance);
                    exact && exact->z > tMin && exact->z < tMax) {
                    hit.u = exact->x;
                    hit.v = exact->y;
                    hit.t = exact->z;
                }
            return hit;
        }
        const bool alongU = splitAlongU(arena.data() + box.offset, nu, nv);
        // The halves go to the end of the arena (the parent's net stays until the search ends).
        const size_t lowerOffset = arena.size(), upperOffset = lowerOffset + count;
        std::copy_n(arena.begin() + std::ptrdiff_t(box.offset), count, work.begin());
        arena.resize(arena.size() + 2 * count);
        core::splitBezier(work.data(), net.du, net.dv, alongU, 0.5, arena.data() + lowerOffset,
                          arena.data() + upperOffset);
        Box a = box, b = box;
        a.depth = b.depth = box.depth + 1;
        if (alongU)
            a.s1 = b.s0 = 0.5 * (box.s0 + box.s1);
        else
            a.r1 = b.r0 = 0.5 * (box.r0 + box.r1);
        a.offset = lowerOffset;
        b.offset = upperOffset;
        push(a, count);
        push(b, count);
    }
    return std::nullopt;
}

} // namespace render
