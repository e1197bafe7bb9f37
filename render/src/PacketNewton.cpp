#include "PacketNewton.h"

#include "patchwork/core/BezierEvaluation.h"

#include <new>
#include <optional>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "PacketNewton.cpp"
#include <hwy/foreach_target.h> // must come before highway.h
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace render::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;
using core::bezier::kMaxOrder;

// (f1, f2) of every control point for every lane, as glm::dot(n, p) + d computes them:
// ((n.x p.x + n.y p.y) + n.z p.z) + d.
void ProjectNet(const LanePlanes& planes, const glm::dvec3* points, int count, LaneNet& net) {
    const D d;
    for (size_t l = 0; l < size_t(kPacketLanes); l += hn::Lanes(d)) {
        const V n1x = hn::Load(d, planes.n1x + l), n1y = hn::Load(d, planes.n1y + l);
        const V n1z = hn::Load(d, planes.n1z + l), d1 = hn::Load(d, planes.d1 + l);
        const V n2x = hn::Load(d, planes.n2x + l), n2y = hn::Load(d, planes.n2y + l);
        const V n2z = hn::Load(d, planes.n2z + l), d2 = hn::Load(d, planes.d2 + l);
        for (int k = 0; k < count; ++k) {
            const V px = hn::Set(d, points[k].x), py = hn::Set(d, points[k].y),
                    pz = hn::Set(d, points[k].z);
            const V x = hn::Add(hn::Add(hn::Add(hn::Mul(n1x, px), hn::Mul(n1y, py)),
                                        hn::Mul(n1z, pz)),
                                d1);
            const V y = hn::Add(hn::Add(hn::Add(hn::Mul(n2x, px), hn::Mul(n2y, py)),
                                        hn::Mul(n2z, pz)),
                                d2);
            hn::Store(x, d, net.x + k * kPacketLanes + l);
            hn::Store(y, d, net.y + k * kPacketLanes + l);
        }
    }
}


// missesBoxOrSlab for every lane, operation for operation: a lane is culled when a clip
// interval empties (lo and hi only move towards each other, so the end decides) or a
// direction component that is zero leaves the origin outside the slab.
void BoxOrSlab(const PatchPiece& piece, const LaneRays& rays, double tolerance,
               LaneTests& out) {
    const D d;
    const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
    for (size_t l = 0; l < size_t(kPacketLanes); l += hn::Lanes(d)) {
        V lo = hn::Load(d, rays.tMin + l), hi = hn::Load(d, rays.tMax + l);
        auto outside = hn::Lt(zero, zero); // all false
        auto clip = [&](V origin, V direction, V inverse, double a, double b) {
            const V va = hn::Set(d, a), vb = hn::Set(d, b);
            const auto flat = hn::Eq(direction, zero);
            outside = hn::Or(outside, hn::AndNot(hn::And(hn::Ge(origin, va), hn::Le(origin, vb)),
                                                 flat));
            const V t0 = hn::Mul(hn::Sub(va, origin), inverse);
            const V t1 = hn::Mul(hn::Sub(vb, origin), inverse);
            const V near = hn::Min(t0, t1), far = hn::Max(t0, t1);
            lo = hn::IfThenElse(flat, lo, hn::IfThenElse(hn::Lt(lo, near), near, lo));
            hi = hn::IfThenElse(flat, hi, hn::IfThenElse(hn::Lt(far, hi), far, hi));
        };
        const V ox = hn::Load(d, rays.ox + l), oy = hn::Load(d, rays.oy + l),
                oz = hn::Load(d, rays.oz + l);
        const V dx = hn::Load(d, rays.dx + l), dy = hn::Load(d, rays.dy + l),
                dz = hn::Load(d, rays.dz + l);
        clip(ox, dx, hn::Load(d, rays.ix + l), piece.bounds.lo.x - tolerance,
             piece.bounds.hi.x + tolerance);
        clip(oy, dy, hn::Load(d, rays.iy + l), piece.bounds.lo.y - tolerance,
             piece.bounds.hi.y + tolerance);
        clip(oz, dz, hn::Load(d, rays.iz + l), piece.bounds.lo.z - tolerance,
             piece.bounds.hi.z + tolerance);
        const V ax = hn::Set(d, piece.slabAxis.x), ay = hn::Set(d, piece.slabAxis.y),
                az = hn::Set(d, piece.slabAxis.z);
        const V along = hn::Add(hn::Add(hn::Mul(ax, dx), hn::Mul(ay, dy)), hn::Mul(az, dz));
        const V at = hn::Add(hn::Add(hn::Mul(ax, ox), hn::Mul(ay, oy)), hn::Mul(az, oz));
        clip(at, along, hn::Div(one, along), piece.slabLo - tolerance, piece.slabHi + tolerance);
        const auto culled = hn::Or(outside, hn::Not(hn::Le(lo, hi)));
        hn::Store(hn::IfThenElseZero(culled, one), d, out.culled + l);
    }
}

// hullMissesRay on every lane's column of the projection, operation for operation; lanes
// already culled stay culled.
void Hull(const LaneNet& net, int count, double tolerance, LaneTests& out) {
    const D d;
    const V zero = hn::Zero(d), one = hn::Set(d, 1.0), near = hn::Set(d, tolerance);
    const V margin = hn::Set(d, 1e-9);
    for (size_t l = 0; l < size_t(kPacketLanes); l += hn::Lanes(d)) {
        auto alive = hn::Eq(hn::Load(d, out.culled + l), zero); // undecided, not yet culled
        const auto wasCulled = hn::Not(alive);
        V loX = zero, loY = zero, hiX = zero, hiY = zero;
        for (int k = 0; k < count; ++k) {
            const V x = hn::Load(d, net.x + k * kPacketLanes + l);
            const V y = hn::Load(d, net.y + k * kPacketLanes + l);
            const V length = hn::Add(hn::Abs(x), hn::Abs(y));
            alive = hn::And(alive, hn::Gt(length, near)); // near the ray: may hit
            if (k == 0) {
                loX = hiX = x;
                loY = hiY = y;
                continue;
            }
            const V fromLo = hn::Sub(hn::Mul(loX, y), hn::Mul(loY, x));
            const V toHi = hn::Sub(hn::Mul(x, hiY), hn::Mul(y, hiX));
            const V scale = hn::Mul(
                hn::Mul(margin, length),
                hn::Add(hn::Add(hn::Add(hn::Abs(loX), hn::Abs(loY)), hn::Abs(hiX)), hn::Abs(hiY)));
            const V minusScale = hn::Neg(scale);
            const V dot = hn::Add(hn::Add(hn::Add(hn::Mul(loX, x), hn::Mul(loY, y)),
                                          hn::Mul(x, hiX)),
                                  hn::Mul(y, hiY));
            const auto inside = hn::And(hn::And(hn::Ge(fromLo, minusScale), hn::Ge(toHi, minusScale)),
                                        hn::Gt(dot, minusScale));
            const auto extendHi =
                hn::AndNot(inside, hn::And(hn::Gt(fromLo, scale), hn::Lt(toHi, zero)));
            const auto extendLo = hn::AndNot(
                hn::Or(inside, extendHi), hn::And(hn::Gt(toHi, scale), hn::Lt(fromLo, zero)));
            alive = hn::And(alive, hn::Or(inside, hn::Or(extendHi, extendLo)));
            hiX = hn::IfThenElse(extendHi, x, hiX);
            hiY = hn::IfThenElse(extendHi, y, hiY);
            loX = hn::IfThenElse(extendLo, x, loX);
            loY = hn::IfThenElse(extendLo, y, loY);
        }
        // Still undecided after every point: the points fit in a wedge, the hull misses.
        const auto culled = count > 0 ? hn::Or(wasCulled, alive) : wasCulled;
        hn::Store(hn::IfThenElseZero(culled, one), d, out.culled + l);
    }
}

// startingPoint for every lane, operation for operation (std::clamp's order included).
void Starts(const PatchPiece& piece, const LaneRays& rays, LaneTests& out) {
    const D d;
    const int nu = piece.net.du + 1, nv = piece.net.dv + 1;
    const glm::dvec3& c00 = piece.net.points[0];
    const glm::dvec3& c10 = piece.net.points[nu - 1];
    const glm::dvec3& c01 = piece.net.points[nu * (nv - 1)];
    const glm::dvec3& c11 = piece.net.points[nu * nv - 1];
    const glm::dvec3 e1 = 0.5 * ((c10 - c00) + (c11 - c01));
    const glm::dvec3 e2 = 0.5 * ((c01 - c00) + (c11 - c10));
    const glm::dvec3 centre = 0.25 * (c00 + c10 + c01 + c11);
    const double a = glm::dot(e1, e1), b = glm::dot(e1, e2), c = glm::dot(e2, e2);
    const double det = a * c - b * b;
    const bool degenerate = !(det > 1e-12 * a * c);
    const V half = hn::Set(d, 0.5);
    const V ax = hn::Set(d, piece.slabAxis.x), ay = hn::Set(d, piece.slabAxis.y),
            az = hn::Set(d, piece.slabAxis.z);
    const V middle = hn::Set(d, 0.5 * (piece.slabLo + piece.slabHi));
    const V lowest = hn::Set(d, 0.02), highest = hn::Set(d, 0.98);
    auto clamp = [&](V v) {
        const V raised = hn::IfThenElse(hn::Lt(v, lowest), lowest, v);
        return hn::IfThenElse(hn::Lt(highest, raised), highest, raised);
    };
    for (size_t l = 0; l < size_t(kPacketLanes); l += hn::Lanes(d)) {
        const V ox = hn::Load(d, rays.ox + l), oy = hn::Load(d, rays.oy + l),
                oz = hn::Load(d, rays.oz + l);
        const V dx = hn::Load(d, rays.dx + l), dy = hn::Load(d, rays.dy + l),
                dz = hn::Load(d, rays.dz + l);
        const V along = hn::Add(hn::Add(hn::Mul(ax, dx), hn::Mul(ay, dy)), hn::Mul(az, dz));
        const auto usable = hn::Gt(hn::Abs(along), hn::Set(d, 1e-3));
        const V at = hn::Add(hn::Add(hn::Mul(ax, ox), hn::Mul(ay, oy)), hn::Mul(az, oz));
        const V t = hn::Div(hn::Sub(middle, at), along);
        const V rx = hn::Sub(hn::Add(ox, hn::Mul(t, dx)), hn::Set(d, centre.x));
        const V ry = hn::Sub(hn::Add(oy, hn::Mul(t, dy)), hn::Set(d, centre.y));
        const V rz = hn::Sub(hn::Add(oz, hn::Mul(t, dz)), hn::Set(d, centre.z));
        const V p = hn::Add(hn::Add(hn::Mul(hn::Set(d, e1.x), rx), hn::Mul(hn::Set(d, e1.y), ry)),
                            hn::Mul(hn::Set(d, e1.z), rz));
        const V q = hn::Add(hn::Add(hn::Mul(hn::Set(d, e2.x), rx), hn::Mul(hn::Set(d, e2.y), ry)),
                            hn::Mul(hn::Set(d, e2.z), rz));
        const V va = hn::Set(d, a), vb = hn::Set(d, b), vc = hn::Set(d, c), vdet = hn::Set(d, det);
        const V s = hn::Add(half, hn::Div(hn::Sub(hn::Mul(vc, p), hn::Mul(vb, q)), vdet));
        const V w = hn::Add(half, hn::Div(hn::Sub(hn::Mul(va, q), hn::Mul(vb, p)), vdet));
        const auto take = degenerate ? hn::Lt(half, half) : usable;
        hn::Store(hn::IfThenElse(take, clamp(s), half), d, out.s + l);
        hn::Store(hn::IfThenElse(take, clamp(w), half), d, out.t + l);
    }
}

// core::bezier::bernstein, operation for operation.
template <int N>
HWY_INLINE void Bernstein(D d, int n, V x, V* b, V* db) {
    if constexpr (N >= 0)
        n = N;
    const V one = hn::Set(d, 1.0), y = hn::Sub(one, x);
    V lower[kMaxOrder];
    lower[0] = one;
    for (int k = 1; k < n; ++k) {
        V saved = hn::Zero(d);
        for (int i = 0; i < k; ++i) {
            const V term = lower[i];
            lower[i] = hn::Add(saved, hn::Mul(y, term));
            saved = hn::Mul(x, term);
        }
        lower[k] = saved;
    }
    if (n == 0) {
        b[0] = one;
        db[0] = hn::Zero(d);
        return;
    }
    const V degree = hn::Set(d, double(n)), minusDegree = hn::Set(d, double(-n));
    b[0] = hn::Mul(y, lower[0]);
    db[0] = hn::Mul(minusDegree, lower[0]);
    for (int i = 1; i < n; ++i) {
        b[i] = hn::Add(hn::Mul(x, lower[i - 1]), hn::Mul(y, lower[i]));
        db[i] = hn::Mul(degree, hn::Sub(lower[i - 1], lower[i]));
    }
    b[n] = hn::Mul(x, lower[n - 1]);
    db[n] = hn::Mul(degree, lower[n - 1]);
}

// core::bezier::evaluate on the lanes' projected nets at their own (s, t), operation for
// operation; writes position and the s and t partials.
template <int DU, int DV>
void EvaluateT(int du, int dv, const LaneNet& net, const double* weights, LaneSamples& io) {
    if constexpr (DU >= 0)
        du = DU;
    if constexpr (DV >= 0)
        dv = DV;
    const D d;
    const int nu = du + 1;
    for (size_t l = 0; l < size_t(kPacketLanes); l += hn::Lanes(d)) {
        V bu[kMaxOrder], dbu[kMaxOrder], bv[kMaxOrder], dbv[kMaxOrder];
        Bernstein<DU>(d, du, hn::Load(d, io.s + l), bu, dbu);
        Bernstein<DV>(d, dv, hn::Load(d, io.t + l), bv, dbv);
        const V zero = hn::Zero(d);
        if (!weights) {
            V px = zero, py = zero, sx = zero, sy = zero, tx = zero, ty = zero;
            for (int j = 0; j <= dv; ++j) {
                V rx = zero, ry = zero, rux = zero, ruy = zero;
                for (int i = 0; i < nu; ++i) {
                    const int k = (i + j * nu) * kPacketLanes;
                    const V x = hn::Load(d, net.x + k + l), y = hn::Load(d, net.y + k + l);
                    rx = hn::Add(rx, hn::Mul(bu[i], x));
                    ry = hn::Add(ry, hn::Mul(bu[i], y));
                    rux = hn::Add(rux, hn::Mul(dbu[i], x));
                    ruy = hn::Add(ruy, hn::Mul(dbu[i], y));
                }
                px = hn::Add(px, hn::Mul(bv[j], rx));
                py = hn::Add(py, hn::Mul(bv[j], ry));
                sx = hn::Add(sx, hn::Mul(bv[j], rux));
                sy = hn::Add(sy, hn::Mul(bv[j], ruy));
                tx = hn::Add(tx, hn::Mul(dbv[j], rx));
                ty = hn::Add(ty, hn::Mul(dbv[j], ry));
            }
            hn::Store(px, d, io.f1 + l);
            hn::Store(py, d, io.f2 + l);
            hn::Store(sx, d, io.ds1 + l);
            hn::Store(sy, d, io.ds2 + l);
            hn::Store(tx, d, io.dt1 + l);
            hn::Store(ty, d, io.dt2 + l);
            continue;
        }
        // Rational: sums on (x w, y w, w), then the quotient rule, as the scalar code.
        V h[3] = {zero, zero, zero}, hu[3] = {zero, zero, zero}, hv[3] = {zero, zero, zero};
        for (int j = 0; j <= dv; ++j) {
            V row[3] = {zero, zero, zero}, rowU[3] = {zero, zero, zero};
            for (int i = 0; i < nu; ++i) {
                const int p = i + j * nu, k = p * kPacketLanes;
                const V w = hn::Set(d, weights[p]);
                const V q[3] = {hn::Mul(hn::Load(d, net.x + k + l), w),
                                hn::Mul(hn::Load(d, net.y + k + l), w), w};
                for (int c = 0; c < 3; ++c) {
                    row[c] = hn::Add(row[c], hn::Mul(bu[i], q[c]));
                    rowU[c] = hn::Add(rowU[c], hn::Mul(dbu[i], q[c]));
                }
            }
            for (int c = 0; c < 3; ++c) {
                h[c] = hn::Add(h[c], hn::Mul(bv[j], row[c]));
                hu[c] = hn::Add(hu[c], hn::Mul(bv[j], rowU[c]));
                hv[c] = hn::Add(hv[c], hn::Mul(dbv[j], row[c]));
            }
        }
        const V x = hn::Div(h[0], h[2]), y = hn::Div(h[1], h[2]);
        hn::Store(x, d, io.f1 + l);
        hn::Store(y, d, io.f2 + l);
        hn::Store(hn::Div(hn::Sub(hu[0], hn::Mul(hu[2], x)), h[2]), d, io.ds1 + l);
        hn::Store(hn::Div(hn::Sub(hu[1], hn::Mul(hu[2], y)), h[2]), d, io.ds2 + l);
        hn::Store(hn::Div(hn::Sub(hv[0], hn::Mul(hv[2], x)), h[2]), d, io.dt1 + l);
        hn::Store(hn::Div(hn::Sub(hv[1], hn::Mul(hv[2], y)), h[2]), d, io.dt2 + l);
    }
}

void Evaluate(int du, int dv, const LaneNet& net, const double* weights, LaneSamples& io) {
    if (du == 3 && dv == 3)
        return EvaluateT<3, 3>(du, dv, net, weights, io);
    if (du == 2 && dv == 2)
        return EvaluateT<2, 2>(du, dv, net, weights, io);
    if (du == 1 && dv == 1)
        return EvaluateT<1, 1>(du, dv, net, weights, io);
    return EvaluateT<-1, -1>(du, dv, net, weights, io);
}

} // namespace HWY_NAMESPACE
} // namespace render::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace render::detail {

HWY_EXPORT(ProjectNet);
HWY_EXPORT(Evaluate);
HWY_EXPORT(BoxOrSlab);
HWY_EXPORT(Hull);
HWY_EXPORT(Starts);

void firstStageOnPacket(const PatchPiece& piece, const PacketLanes& lanes,
                        const NewtonSettings& settings, LaneNet& net, LaneResults& results,
                        bool* culled) {
    NewtonResult* first = results.lane;
    LanePlanes planes;
    LaneRays rays;
    LaneTests tests;
    for (int l = 0; l < kPacketLanes; ++l) {
        const PlaneRay& r = *lanes.rays[l];
        planes.n1x[l] = r.n1.x;
        planes.n1y[l] = r.n1.y;
        planes.n1z[l] = r.n1.z;
        planes.d1[l] = r.d1;
        planes.n2x[l] = r.n2.x;
        planes.n2y[l] = r.n2.y;
        planes.n2z[l] = r.n2.z;
        planes.d2[l] = r.d2;
        rays.ox[l] = r.origin.x;
        rays.oy[l] = r.origin.y;
        rays.oz[l] = r.origin.z;
        rays.dx[l] = r.direction.x;
        rays.dy[l] = r.direction.y;
        rays.dz[l] = r.direction.z;
        rays.ix[l] = r.inverseDirection.x;
        rays.iy[l] = r.inverseDirection.y;
        rays.iz[l] = r.inverseDirection.z;
        rays.tMin[l] = lanes.tMin[l];
        rays.tMax[l] = lanes.tMax[l];
        tests.culled[l] = lanes.active[l] ? 0.0 : 1.0;
    }
    HWY_DYNAMIC_DISPATCH(ProjectNet)(planes, piece.hull, piece.hullSize, net);
    HWY_DYNAMIC_DISPATCH(Hull)(net, piece.hullSize, settings.tolerance, tests);
    HWY_DYNAMIC_DISPATCH(Starts)(piece, rays, tests);

    std::optional<NewtonStepper> steppers[kPacketLanes];
    bool running[kPacketLanes] = {};
    for (int l = 0; l < kPacketLanes; ++l) {
        culled[l] = false;
        if (!lanes.active[l])
            continue;
        new (&first[l]) NewtonResult();
        if (tests.culled[l] != 0) {
            culled[l] = true;
            continue;
        }
        const double lo[2] = {piece.u0, piece.v0}, hi[2] = {piece.u1, piece.v1};
        steppers[l].emplace(piece, lo, hi, piece.u0 + tests.s[l] * (piece.u1 - piece.u0),
                            piece.v0 + tests.t[l] * (piece.v1 - piece.v0));
        running[l] = true;
    }
    // Newton in lockstep: one SIMD evaluation per step for every running lane, then each
    // lane's step exactly as the single-ray iteration takes it.
    const double pu = piece.u1 - piece.u0, pv = piece.v1 - piece.v0;
    LaneSamples samples;
    for (;;) {
        bool any = false;
        for (int l = 0; l < kPacketLanes; ++l) {
            samples.s[l] = samples.t[l] = 0.5;
            if (!running[l])
                continue;
            if (first[l].iterations == settings.maxIterations) {
                first[l].failed = true;
                running[l] = false;
                continue;
            }
            ++first[l].iterations;
            samples.s[l] = (steppers[l]->u - piece.u0) / pu;
            samples.t[l] = (steppers[l]->v - piece.v0) / pv;
            any = true;
        }
        if (!any)
            return;
        HWY_DYNAMIC_DISPATCH(Evaluate)(piece.net.du, piece.net.dv, net, piece.net.weights,
                                       samples);
        for (int l = 0; l < kPacketLanes; ++l) {
            if (!running[l])
                continue;
            const Residual r{samples.f1[l],      samples.f2[l],      samples.ds1[l] / pu,
                             samples.dt1[l] / pv, samples.ds2[l] / pu, samples.dt2[l] / pv};
            switch (steppers[l]->step(r, settings, first[l])) {
            case NewtonStepper::Outcome::Continue:
                break;
            case NewtonStepper::Outcome::Root:
                finishOnNet(piece, *lanes.rays[l], lanes.tMin[l], lanes.tMax[l], settings,
                            first[l]);
                running[l] = false;
                break;
            case NewtonStepper::Outcome::Failed:
                running[l] = false;
                break;
            }
        }
    }
}

void intersectPieceOnPacket(const core::BSplineSurface& surface, core::EvaluatorKind evaluator,
                            const PatchPiece& piece, PacketLanes lanes,
                            const NewtonSettings& settings, LaneResults& results) {
    NewtonResult* out = results.lane;
    NewtonResult culledResult;
    culledResult.culled = true;
    // Inactive lanes borrow an active lane's ray, so every lane computes on real numbers.
    int donor = -1;
    for (int l = 0; l < kPacketLanes && donor < 0; ++l)
        if (lanes.active[l])
            donor = l;
    if (donor < 0)
        return;
    for (int l = 0; l < kPacketLanes; ++l)
        if (!lanes.active[l]) {
            lanes.rays[l] = lanes.rays[donor];
            lanes.tMin[l] = lanes.tMin[donor];
            lanes.tMax[l] = lanes.tMax[donor];
        }
    int active = 0;
    if (piece.hullSize > 0) {
        LaneRays rays;
        LaneTests tests;
        for (int l = 0; l < kPacketLanes; ++l) {
            const PlaneRay& r = *lanes.rays[l];
            rays.ox[l] = r.origin.x;
            rays.oy[l] = r.origin.y;
            rays.oz[l] = r.origin.z;
            rays.dx[l] = r.direction.x;
            rays.dy[l] = r.direction.y;
            rays.dz[l] = r.direction.z;
            rays.ix[l] = r.inverseDirection.x;
            rays.iy[l] = r.inverseDirection.y;
            rays.iz[l] = r.inverseDirection.z;
            rays.tMin[l] = lanes.tMin[l];
            rays.tMax[l] = lanes.tMax[l];
        }
        HWY_DYNAMIC_DISPATCH(BoxOrSlab)(piece, rays, settings.tolerance, tests);
        for (int l = 0; l < kPacketLanes; ++l)
            if (lanes.active[l] && tests.culled[l] != 0) {
                out[l] = culledResult;
                lanes.active[l] = false;
            }
    }
    for (int l = 0; l < kPacketLanes; ++l)
        active += lanes.active[l];
    const bool packet =
        active >= 2 && usesNet(piece, evaluator) && piece.hullSize <= LaneNet::kMaxPoints;
    LaneResults firstResults;
    NewtonResult* first = firstResults.lane;
    bool culled[kPacketLanes] = {};
    thread_local LaneNet net; // large: one per thread, not per call
    if (packet)
        firstStageOnPacket(piece, lanes, settings, net, firstResults, culled);
    for (int l = 0; l < kPacketLanes; ++l) {
        if (!lanes.active[l])
            continue;
        const PlaneRay& ray = *lanes.rays[l];
        if (packet && culled[l]) {
            out[l] = culledResult;
        } else if (packet) { // what intersectPiece does after its first run
            const ProjectedNet projected(piece.hullSize, net.x + l, net.y + l, kPacketLanes);
            out[l] = searchAfter(surface, evaluator, piece, projected, ray, lanes.tMin[l],
                                 lanes.tMax[l], settings, first[l]);
        } else {
            out[l] = intersectPiece(surface, evaluator, piece, ray, lanes.tMin[l], lanes.tMax[l],
                                    settings);
        }
    }
}

} // namespace render::detail
#endif
