#include "patchwork/render/NewtonIntersector.h"

#include "patchwork/render/PieceSearch.h"

#include "patchwork/render/BezierClip.h"

#include "HullTests.h"

#include "patchwork/core/BezierEvaluation.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace render {

PlaneRay::PlaneRay(const core::Ray& ray) : origin(ray.origin), direction(ray.direction) {
    const glm::dvec3& d = direction;
    // Any unit vector orthogonal to d: drop the smallest component's axis. Then d x n1 is unit
    // already (both unit and orthogonal).
    // (One division and three products: the packet kernel repeats this, eight rays at once.)
    if (std::abs(d.x) > std::abs(d.y))
        n1 = glm::dvec3(d.z, 0, -d.x) * (1.0 / std::sqrt(d.z * d.z + d.x * d.x));
    else
        n1 = glm::dvec3(0, d.z, -d.y) * (1.0 / std::sqrt(d.z * d.z + d.y * d.y));
    n2 = glm::cross(d, n1);
    d1 = -glm::dot(n1, origin);
    d2 = -glm::dot(n2, origin);
    inverseDirection = 1.0 / d;
}

namespace detail {

const NewtonResult kFreshResult{};
const NewtonResult kCulledResult = [] {
    NewtonResult r;
    r.culled = true;
    return r;
}();

NewtonStepper::Outcome NewtonStepper::step(const Residual& r, const NewtonSettings& settings,
                                           NewtonResult& result) {
    const double squared = r.f1 * r.f1 + r.f2 * r.f2;
    m_closestSquared = std::min(m_closestSquared, squared);
    result.closest = std::sqrt(m_closestSquared); // sqrt is monotone: the smallest |F|
    if (squared < settings.tolerance * settings.tolerance) {
        result.u = u;
        result.v = v;
        return Outcome::Root;
    }
    if (squared > m_previousSquared) { // diverging
        result.failed = true;
        return Outcome::Failed;
    }
    m_previousSquared = squared;
    const double det = r.j11 * r.j22 - r.j12 * r.j21;
    const double scale =
        (std::abs(r.j11) + std::abs(r.j22)) * (std::abs(r.j12) + std::abs(r.j21)) +
        r.j11 * r.j11 + r.j22 * r.j22;
    if (!(std::abs(det) > 1e-14 * scale)) {
        if (m_perturbed) {
            result.failed = true;
            return Outcome::Failed;
        }
        // Singular (a pole, a collapsed edge): move a little off the degenerate spot, into the
        // piece (a step towards its edge would be clamped straight back), once.
        m_perturbed = true;
        u += (u < m_box.middle[0] ? 0.1 : -0.1) * m_box.size[0];
        v += (v < m_box.middle[1] ? 0.1 : -0.1) * m_box.size[1];
        m_previousSquared = INFINITY;
        return Outcome::Continue;
    }
    const double inverse = 1.0 / det;
    u -= (r.j22 * r.f1 - r.j12 * r.f2) * inverse;
    v -= (r.j11 * r.f2 - r.j21 * r.f1) * inverse;
    if (!std::isfinite(u) || !std::isfinite(v)) {
        result.failed = true;
        return Outcome::Failed;
    }
    // A step past the edge is pulled back onto it: near an edge the linearisation often
    // overshoots although the root is inside. Pulled back twice in a row means the root lies
    // outside: the ray leaves the region, a failure.
    const double cu = std::clamp(u, m_box.lo[0], m_box.hi[0]);
    const double cv = std::clamp(v, m_box.lo[1], m_box.hi[1]);
    const bool outside = cu != u || cv != v;
    if (outside && m_wasOutside) {
        result.failed = true;
        return Outcome::Failed;
    }
    m_wasOutside = outside;
    u = cu;
    v = cv;
    return Outcome::Continue;
}

// A root counts for the piece only inside it (with the margin); then its distance and range.
void finishRoot(const PatchPiece& piece, const PlaneRay& ray, double tMin, double tMax,
                const NewtonSettings& settings, NewtonResult& result) {
    const double mu = settings.pieceMargin * (piece.u1 - piece.u0);
    const double mv = settings.pieceMargin * (piece.v1 - piece.v0);
    if (result.u < piece.u0 - mu || result.u > piece.u1 + mu || result.v < piece.v0 - mv ||
        result.v > piece.v1 + mv)
        return; // converged onto a neighbour's part: that piece reports it
    result.converged = true;
    result.t = glm::dot(result.point.position - ray.origin, ray.direction);
    result.hit = result.t > tMin && result.t < tMax;
}

void finishOnNet(const PatchPiece& piece, const PlaneRay& ray, double tMin, double tMax,
                 const NewtonSettings& settings, double s, double t, NewtonResult& result) {
    const double pu = piece.u1 - piece.u0, pv = piece.v1 - piece.v0;
    result.u = piece.u0 + s * pu;
    result.v = piece.v0 + t * pv;
    core::SurfacePoint sp = core::evaluateBezier(piece.net, s, t);
    sp.du /= pu;
    sp.dv /= pv;
    result.point = sp;
    finishRoot(piece, ray, tMin, tMax, settings, result);
}

// True when the ray's part in (tMin, tMax) misses the piece's box or its slab (both grown by
// the tolerance, so rounding cannot drop a root).
bool missesBoxOrSlab(const PatchPiece& piece, const PlaneRay& ray, double tMin, double tMax,
                     double tolerance) {
    double lo = tMin, hi = tMax;
    auto clip = [&](double origin, double direction, double inverse, double a, double b) {
        if (direction == 0)
            return origin >= a && origin <= b;
        double t0 = (a - origin) * inverse, t1 = (b - origin) * inverse;
        if (t0 > t1)
            std::swap(t0, t1);
        lo = std::max(lo, t0);
        hi = std::min(hi, t1);
        return lo <= hi;
    };
    for (int c = 0; c < 3; ++c)
        if (!clip(ray.origin[c], ray.direction[c], ray.inverseDirection[c],
                  piece.bounds.lo[c] - tolerance,
                  piece.bounds.hi[c] + tolerance))
            return true;
    for (const PatchPiece::Slab& slab : piece.slabs) {
        const double along = glm::dot(slab.axis, ray.direction);
        if (!clip(glm::dot(slab.axis, ray.origin), along, 1.0 / along, slab.lo - tolerance,
                  slab.hi + tolerance))
            return true;
    }
    return false;
}

// True when the convex hull of the control net, seen along the ray, leaves the ray out: then
// so does the surface piece.
bool missesHull(int count, const glm::dvec2* projected, double tolerance) {
    return hullMissesRay(count, [&](int k, double& x, double& y, double& near) {
        x = projected[k].x;
        y = projected[k].y;
        near = tolerance;
    });
}

// Where Newton starts on the piece, in its local [0, 1]^2: where the ray meets the slab's
// middle plane, mapped through the parallelogram of the net's corners (the corners are on the
// surface). The centre when the ray runs along the plane or the corners are degenerate.
glm::dvec2 startingPoint(const PatchPiece& piece, const PlaneRay& ray) {
    constexpr glm::dvec2 kCentre{0.5, 0.5};
    if (!piece.hasNet())
        return kCentre;
    const PatchPiece::Slab& slab = piece.slabs[0];
    const double along = glm::dot(slab.axis, ray.direction);
    if (!(std::abs(along) > 1e-3))
        return kCentre;
    const double t = (0.5 * (slab.lo + slab.hi) - glm::dot(slab.axis, ray.origin)) / along;
    const glm::dvec3 x = ray.origin + t * ray.direction;
    const StartFrame f = startFrame(piece);
    if (f.degenerate)
        return kCentre;
    const glm::dvec3 r = x - f.centre;
    const double p = glm::dot(f.e1, r), q = glm::dot(f.e2, r);
    const double s = 0.5 + (f.c * p - f.b * q) / f.det, w = 0.5 + (f.a * q - f.b * p) / f.det;
    return {std::clamp(s, 0.02, 0.98), std::clamp(w, 0.02, 0.98)};
}

StartFrame startFrame(const PatchPiece& piece) {
    const int nu = piece.net.du + 1, nv = piece.net.dv + 1;
    const glm::dvec3& c00 = piece.net.points[0];
    const glm::dvec3& c10 = piece.net.points[nu - 1];
    const glm::dvec3& c01 = piece.net.points[nu * (nv - 1)];
    const glm::dvec3& c11 = piece.net.points[nu * nv - 1];
    StartFrame f;
    f.e1 = 0.5 * ((c10 - c00) + (c11 - c01));
    f.e2 = 0.5 * ((c01 - c00) + (c11 - c10));
    f.centre = 0.25 * (c00 + c10 + c01 + c11);
    f.a = glm::dot(f.e1, f.e1);
    f.b = glm::dot(f.e1, f.e2);
    f.c = glm::dot(f.e2, f.e2);
    f.det = f.a * f.c - f.b * f.b;
    f.degenerate = !(f.det > 1e-12 * f.a * f.c);
    return f;
}

} // namespace detail

using namespace detail;

namespace {

// Newton's iteration on F from (u, v), iterates kept in [lo, hi]. On success result.u, v hold
// the root (result.point is left to the caller); returns false on failure (result.failed).
template <class Evaluate>
bool iterate(Evaluate&& evaluate, const NewtonBox& box, const NewtonSettings& settings, double u,
             double v, NewtonResult& result) {
    NewtonStepper stepper(box, u, v);
    for (;;) {
        if (result.iterations == settings.maxIterations) {
            result.failed = true;
            return false;
        }
        ++result.iterations;
        switch (stepper.step(evaluate(stepper.u, stepper.v), settings, result)) {
        case NewtonStepper::Outcome::Continue:
            break;
        case NewtonStepper::Outcome::Root:
            return true;
        case NewtonStepper::Outcome::Failed:
            return false;
        }
    }
}

// Newton on the projected net (the piece has a net and the fast evaluator is chosen), from
// the piece's local (s, t).
NewtonResult newtonOnNet(const PatchPiece& piece, const ProjectedNet& projected,
                         const PlaneRay& ray, double tMin, double tMax,
                         const NewtonSettings& settings, double s, double t) {
    NewtonResult result;
    const int du = piece.net.du, dv = piece.net.dv;
    auto evaluate = [&](double ss, double tt) {
        const auto p =
            core::bezier::evaluateAny(du, dv, projected.points, piece.net.weights, ss, tt);
        return Residual{p.position.x, p.position.y, p.ds.x, p.dt.x, p.ds.y, p.dt.y};
    };
    if (!iterate(evaluate, NewtonBox::local(), settings, s, t, result))
        return result;
    const double rootS = result.u, rootT = result.v; // iterate's root, in (s, t)
    finishOnNet(piece, ray, tMin, tMax, settings, rootS, rootT, result);
    return result;
}

} // namespace

NewtonResult newtonFrom(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                        const PatchPiece& piece, const PlaneRay& ray, double tMin, double tMax,
                        const NewtonSettings& settings, double u, double v) {
    if (usesNet(piece, evaluator)) {
        const glm::dvec2 local = localParameters(piece, u, v);
        return newtonOnNet(piece, ProjectedNet(piece, ray), ray, tMin, tMax, settings, local.x,
                           local.y);
    }
    NewtonResult result;
    core::SurfacePoint sp{};
    auto evaluate = [&](double uu, double vv) {
        sp = core::evaluate(evaluator, surface, uu, vv);
        return Residual{glm::dot(ray.n1, sp.position) + ray.d1,
                        glm::dot(ray.n2, sp.position) + ray.d2,
                        glm::dot(ray.n1, sp.du),
                        glm::dot(ray.n1, sp.dv),
                        glm::dot(ray.n2, sp.du),
                        glm::dot(ray.n2, sp.dv)};
    };
    // The whole surface may be followed over its domain.
    const auto [u0, u1] = surface.domain(core::ParamDir::U);
    const auto [v0, v1] = surface.domain(core::ParamDir::V);
    const NewtonBox box{{u0, v0},
                        {u1, v1},
                        {0.5 * (piece.u0 + piece.u1), 0.5 * (piece.v0 + piece.v1)},
                        {piece.u1 - piece.u0, piece.v1 - piece.v0}};
    if (!iterate(evaluate, box, settings, u, v, result))
        return result;
    result.point = sp; // the last evaluation was at the root
    finishRoot(piece, ray, tMin, tMax, settings, result);
    return result;
}

namespace {

// How close (relative to the piece's size) a failed run must have come to the ray to be worth
// restarting from the quarters.
constexpr double kNear = 0.25;

// Whether any control point lies nearer along the ray than tMax (and beyond tMin): if none
// does, the piece cannot hold a root in (tMin, tMax).
bool hullReachesBefore(const PatchPiece& piece, const PlaneRay& ray, double tMin, double tMax) {
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < piece.hullSize; ++k) {
        const double t = glm::dot(piece.hull[k] - ray.origin, ray.direction);
        lo = std::min(lo, t);
        hi = std::max(hi, t);
    }
    return lo < tMax && hi > tMin;
}

NewtonResult clipSearch(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                        const PatchPiece& piece, const PlaneRay& ray, double tMin, double tMax,
                        const NewtonSettings& settings) {
    NewtonResult result;
    std::vector<BezierNet> nets;
    if (piece.hasNet()) { // the piece's own net is already Bezier
        BezierNet net{piece.net.du, piece.net.dv, piece.u0, piece.u1, piece.v0, piece.v1, {},
                      &surface};
        net.points.reserve(size_t(piece.net.count()));
        for (int k = 0; k < piece.net.count(); ++k) {
            const double w = piece.net.weights ? piece.net.weights[k] : 1.0;
            net.points.push_back(glm::dvec4(piece.net.points[k] * w, w));
        }
        nets.push_back(std::move(net));
    } else {
        nets = bezierNets(surface, piece.u0, piece.u1, piece.v0, piece.v1);
    }
    std::vector<const BezierNet*> pointers;
    for (const BezierNet& net : nets)
        pointers.push_back(&net);
    size_t boxes = 0;
    const auto hit = nearestRoot(pointers, ray, tMin, tMax, settings.tolerance, &boxes);
    result.iterations = int(std::min<size_t>(boxes, 1u << 20));
    if (!hit)
        return result;
    result.u = hit->u;
    result.v = hit->v;
    result.point = core::evaluate(evaluator, surface, hit->u, hit->v);
    result.t = hit->t;
    result.converged = true;
    result.hit = result.t > tMin && result.t < tMax;
    result.closest = 0;
    return result;
}

} // namespace

NewtonResult intersectPiece(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                            const PatchPiece& piece, const PlaneRay& ray, double tMin, double tMax,
                            const NewtonSettings& settings) {
    if (piece.hullSize > 0 && missesBoxOrSlab(piece, ray, tMin, tMax, settings.tolerance))
        return kCulledResult;
    const ProjectedNet projected(piece, ray); // (f1, f2) of the hull's points
    // On a net Newton is cheap and most rays through the box meet the piece: the hull test
    // waits until the first run has neither settled the piece nor found a root.
    const bool hullFirst = !usesNet(piece, evaluator);
    if (hullFirst && piece.hullSize > 0 &&
        missesHull(piece.hullSize, projected.points, settings.tolerance))
        return kCulledResult;
    const glm::dvec2 start = startingPoint(piece, ray);
    const NewtonResult first =
        newtonOnPiece(surface, evaluator, piece, projected, ray, tMin, tMax, settings, start);
    if (!hullFirst && needsHullTest(piece, ray, settings, first) &&
        missesAfterFirstRun(piece, projected, ray, settings.tolerance))
        return culledAfter(first);
    return searchAfter(surface, evaluator, piece, projected, ray, tMin, tMax, settings, first);
}

namespace detail {

namespace {
// Below this cosine between ray and normal the bound's margin (4 tolerance / rise along the
// ray) would grow past a few dozen tolerances; grazing hits are left to the quarters.
constexpr double kMinRise = 0.05;
} // namespace

bool nearestByTangentPlane(const PatchPiece& piece, const PlaneRay& ray,
                           const NewtonSettings& settings, const NewtonResult& r) {
    const glm::dvec3 n = glm::cross(r.point.du, r.point.dv);
    const double length = glm::length(n);
    if (!(length > 0))
        return false;
    const glm::dvec3 facing = (glm::dot(n, ray.direction) < 0 ? n : -n) / length;
    const double rise = -glm::dot(facing, ray.direction);
    if (rise < kMinRise)
        return false;
    // From the ray's point at the root (the surface passes within the tolerance of it, so the
    // parts' heights there may reach sqrt(2) tolerance): no root before t - 4 tolerance / rise.
    const glm::dvec3 at = ray.origin + r.t * ray.direction;
    const glm::dvec2 split = localParameters(piece, r.u, r.v);
    return piece.liesBelow(at, -ray.direction, 4 * settings.tolerance / rise, facing, split.x,
                           split.y);
}

NewtonResult newtonOnPiece(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                           const PatchPiece& piece, const ProjectedNet& projected,
                           const PlaneRay& ray, double tMin, double tMax,
                           const NewtonSettings& settings, glm::dvec2 start) {
    if (usesNet(piece, evaluator))
        return newtonOnNet(piece, projected, ray, tMin, tMax, settings, start.x, start.y);
    const double u = piece.u0 + start.x * (piece.u1 - piece.u0);
    const double v = piece.v0 + start.y * (piece.v1 - piece.v0);
    return newtonFrom(surface, evaluator, piece, ray, tMin, tMax, settings, u, v);
}

NewtonResult searchAfter(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                         const PatchPiece& piece, const ProjectedNet& projected,
                         const PlaneRay& ray, double tMin, double tMax,
                         const NewtonSettings& settings, const NewtonResult& first) {
    NewtonResult result = first;
    if (settles(piece, ray, settings, result) ||
        provedBelow(piece, ray, tMin, settings.exit, settings.patchIndex, first))
        return result;
    auto runFrom = [&](double s, double t) {
        return newtonOnPiece(surface, evaluator, piece, projected, ray, tMin, tMax, settings,
                             {s, t});
    };
    if (result.hit)
        tMax = result.t;
    int iterations = result.iterations;
    auto keepNearest = [&](const NewtonResult& r) {
        iterations += r.iterations;
        if (r.hit && (!result.hit || r.t < result.t)) {
            result = r;
            tMax = r.t;
        }
    };
    if (const PatchPiece* quarters = piece.quarters()) {
        // Where the flatness test was not enough: the quarters, each culled by its own hull.
        for (int q = 0; q < 4; ++q) {
            keepNearest(intersectPiece(surface, evaluator, quarters[q], ray, tMin, tMax, settings));
            if (result.hit && settings.anyHit)
                break;
        }
    } else {
        static constexpr double kQuarter[4][2] = {
            {0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};
        // The finest level: restart from the centres of the quarters, where the first run came
        // close to the ray (most failing runs are rays that just miss: they stay far).
        if (result.closest < kNear * glm::length(piece.bounds.extent()))
            for (const auto& q : kQuarter)
                keepNearest(runFrom(q[0], q[1]));
        // Newton cannot prove there is no nearer root here, nor that a ray through the hull
        // misses the surface: subdivision can. It runs where the piece may hold a second root
        // nearer than the one found, or where no root was found although the hull is hit.
        const bool settled = result.hit && piece.singleRootFor(ray.direction);
        if (!settled && hullReachesBefore(piece, ray, tMin, tMax))
            keepNearest(clipSearch(surface, evaluator, piece, ray, tMin, tMax, settings));
    }
    result.iterations = iterations;
    result.failed = !result.hit && result.failed;
    return result;
}

} // namespace detail

} // namespace render
