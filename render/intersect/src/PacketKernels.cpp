// The packet search's SIMD kernels (Google Highway, dispatched at run time): each repeats the
// single-ray code's arithmetic operation for operation, lane by lane.
#include "patchwork/render/PacketKernels.h"

#include "patchwork/core/BezierEvaluation.h"

#include <new>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "PacketKernels.cpp"
#include <hwy/foreach_target.h> // must come before highway.h
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace render::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;
using core::bezier::kMaxOrder;

// PlaneRay's constructor for every lane, operation for operation, into both layouts.
void MakeRays(const core::Ray* in, PlaneRay* planes, PacketRays& out) {
    const D d;
    const size_t n = hn::Lanes(d);
    const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
    // Gathered straight from the rays (scalar copies into arrays stalled the vector loads).
    static_assert(sizeof(core::Ray) == 6 * sizeof(double));
    const hn::RebindToSigned<D> di;
    alignas(64) static constexpr int64_t kRayStride[kPacketLanes] = {0, 6, 12, 18, 24, 30, 36, 42};
    const auto index = hn::Load(di, kRayStride);
    for (size_t l = 0; l < size_t(kPacketLanes); l += n) {
        const double* base = &in[l].origin.x;
        const V ox = hn::GatherIndex(d, base, index), oy = hn::GatherIndex(d, base + 1, index);
        const V oz = hn::GatherIndex(d, base + 2, index), dx = hn::GatherIndex(d, base + 3, index);
        const V dy = hn::GatherIndex(d, base + 4, index), dz = hn::GatherIndex(d, base + 5, index);
        // Drop the smaller of |d.x|, |d.y|: n1 = (d.z, 0, -d.x) or (0, d.z, -d.y), unit.
        const auto alongX = hn::Gt(hn::Abs(dx), hn::Abs(dy));
        const V length = hn::Sqrt(hn::Add(hn::Mul(dz, dz), hn::IfThenElse(alongX, hn::Mul(dx, dx),
                                                                          hn::Mul(dy, dy))));
        const V inverseLength = hn::Div(one, length);
        const V n1x = hn::Mul(hn::IfThenElse(alongX, dz, zero), inverseLength);
        const V n1y = hn::Mul(hn::IfThenElse(alongX, zero, dz), inverseLength);
        const V n1z = hn::Mul(hn::IfThenElse(alongX, hn::Neg(dx), hn::Neg(dy)), inverseLength);
        // glm::cross(d, n1), glm::dot's order.
        const V n2x = hn::Sub(hn::Mul(dy, n1z), hn::Mul(n1y, dz));
        const V n2y = hn::Sub(hn::Mul(dz, n1x), hn::Mul(n1z, dx));
        const V n2z = hn::Sub(hn::Mul(dx, n1y), hn::Mul(n1x, dy));
        const V d1 = hn::Neg(hn::Add(hn::Add(hn::Mul(n1x, ox), hn::Mul(n1y, oy)), hn::Mul(n1z, oz)));
        const V d2 = hn::Neg(hn::Add(hn::Add(hn::Mul(n2x, ox), hn::Mul(n2y, oy)), hn::Mul(n2z, oz)));
        const V ix = hn::Div(one, dx), iy = hn::Div(one, dy), iz = hn::Div(one, dz);
        hn::Store(ox, d, out.rays.ox + l);
        hn::Store(oy, d, out.rays.oy + l);
        hn::Store(oz, d, out.rays.oz + l);
        hn::Store(dx, d, out.rays.dx + l);
        hn::Store(dy, d, out.rays.dy + l);
        hn::Store(dz, d, out.rays.dz + l);
        hn::Store(ix, d, out.rays.ix + l);
        hn::Store(iy, d, out.rays.iy + l);
        hn::Store(iz, d, out.rays.iz + l);
        hn::Store(n1x, d, out.planes.n1x + l);
        hn::Store(n1y, d, out.planes.n1y + l);
        hn::Store(n1z, d, out.planes.n1z + l);
        hn::Store(d1, d, out.planes.d1 + l);
        hn::Store(n2x, d, out.planes.n2x + l);
        hn::Store(n2y, d, out.planes.n2y + l);
        hn::Store(n2z, d, out.planes.n2z + l);
        hn::Store(d2, d, out.planes.d2 + l);
    }
    for (int l = 0; l < kPacketLanes; ++l) {
        PlaneRay& r = planes[l];
        r.origin = {out.rays.ox[l], out.rays.oy[l], out.rays.oz[l]};
        r.direction = {out.rays.dx[l], out.rays.dy[l], out.rays.dz[l]};
        r.inverseDirection = {out.rays.ix[l], out.rays.iy[l], out.rays.iz[l]};
        r.n1 = {out.planes.n1x[l], out.planes.n1y[l], out.planes.n1z[l]};
        r.n2 = {out.planes.n2x[l], out.planes.n2y[l], out.planes.n2z[l]};
        r.d1 = out.planes.d1[l];
        r.d2 = out.planes.d2[l];
    }
}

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
void BoxOrSlab(const PatchPiece& piece, const LaneRays& rays, const double* tMin,
               const double* tMax, double tolerance, LaneTests& out) {
    const D d;
    const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
    for (size_t l = 0; l < size_t(kPacketLanes); l += hn::Lanes(d)) {
        V lo = hn::LoadU(d, tMin + l), hi = hn::LoadU(d, tMax + l);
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
        for (const PatchPiece::Slab& slab : piece.slabs) {
            const V ax = hn::Set(d, slab.axis.x), ay = hn::Set(d, slab.axis.y),
                    az = hn::Set(d, slab.axis.z);
            const V along = hn::Add(hn::Add(hn::Mul(ax, dx), hn::Mul(ay, dy)), hn::Mul(az, dz));
            const V at = hn::Add(hn::Add(hn::Mul(ax, ox), hn::Mul(ay, oy)), hn::Mul(az, oz));
            clip(at, along, hn::Div(one, along), slab.lo - tolerance, slab.hi + tolerance);
        }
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
    const auto [e1, e2, centre, a, b, c, det, degenerate] = startFrame(piece);
    const V half = hn::Set(d, 0.5);
    const PatchPiece::Slab& slab = piece.slabs[0];
    const V ax = hn::Set(d, slab.axis.x), ay = hn::Set(d, slab.axis.y), az = hn::Set(d, slab.axis.z);
    const V middle = hn::Set(d, 0.5 * (slab.lo + slab.hi));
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

// The Bezier sums of core::bezier::evaluate, operation for operation, for one vector of lanes
// at its own (s, t): on the lanes' projected nets (two coordinates per control point, one
// column per lane: Load) or, with Broadcast, on the piece's 3D net (the same points for every
// lane: Set). C coordinates out: position, s and t partials.
template <int DU, int DV, int C, bool Broadcast>
HWY_INLINE void SumChunk(D d, int du, int dv, const double* const* coords, size_t stride,
                         size_t l, const double* weights, V s, V t, V* position, V* ds, V* dt) {
    if constexpr (DU >= 0)
        du = DU;
    if constexpr (DV >= 0)
        dv = DV;
    const int nu = du + 1;
    V bu[kMaxOrder], dbu[kMaxOrder], bv[kMaxOrder], dbv[kMaxOrder];
    Bernstein<DU>(d, du, s, bu, dbu);
    Bernstein<DV>(d, dv, t, bv, dbv);
    auto coordinate = [&](int c, int p) {
        if constexpr (Broadcast)
            return hn::Set(d, coords[c][size_t(p) * stride]);
        else
            return hn::Load(d, coords[c] + size_t(p) * stride + l);
    };
    const V zero = hn::Zero(d);
    if (!weights) {
        for (int c = 0; c < C; ++c)
            position[c] = ds[c] = dt[c] = zero;
        for (int j = 0; j <= dv; ++j) {
            V row[C], rowU[C];
            for (int c = 0; c < C; ++c)
                row[c] = rowU[c] = zero;
            for (int i = 0; i < nu; ++i)
                for (int c = 0; c < C; ++c) {
                    const V x = coordinate(c, i + j * nu);
                    row[c] = hn::Add(row[c], hn::Mul(bu[i], x));
                    rowU[c] = hn::Add(rowU[c], hn::Mul(dbu[i], x));
                }
            for (int c = 0; c < C; ++c) {
                position[c] = hn::Add(position[c], hn::Mul(bv[j], row[c]));
                ds[c] = hn::Add(ds[c], hn::Mul(bv[j], rowU[c]));
                dt[c] = hn::Add(dt[c], hn::Mul(dbv[j], row[c]));
            }
        }
        return;
    }
    // Rational: sums on (x w, ..., w), then the quotient rule, as the scalar code.
    V h[C + 1], hu[C + 1], hv[C + 1];
    for (int c = 0; c <= C; ++c)
        h[c] = hu[c] = hv[c] = zero;
    for (int j = 0; j <= dv; ++j) {
        V row[C + 1], rowU[C + 1];
        for (int c = 0; c <= C; ++c)
            row[c] = rowU[c] = zero;
        for (int i = 0; i < nu; ++i) {
            const int p = i + j * nu;
            const V w = hn::Set(d, weights[p]);
            V q[C + 1];
            for (int c = 0; c < C; ++c)
                q[c] = hn::Mul(coordinate(c, p), w);
            q[C] = w;
            for (int c = 0; c <= C; ++c) {
                row[c] = hn::Add(row[c], hn::Mul(bu[i], q[c]));
                rowU[c] = hn::Add(rowU[c], hn::Mul(dbu[i], q[c]));
            }
        }
        for (int c = 0; c <= C; ++c) {
            h[c] = hn::Add(h[c], hn::Mul(bv[j], row[c]));
            hu[c] = hn::Add(hu[c], hn::Mul(bv[j], rowU[c]));
            hv[c] = hn::Add(hv[c], hn::Mul(dbv[j], row[c]));
        }
    }
    for (int c = 0; c < C; ++c) {
        position[c] = hn::Div(h[c], h[C]);
        ds[c] = hn::Div(hn::Sub(hu[c], hn::Mul(hu[C], position[c])), h[C]);
        dt[c] = hn::Div(hn::Sub(hv[c], hn::Mul(hv[C], position[c])), h[C]);
    }
}

// The first Newton run of every running lane, in lockstep on the lanes' projected nets, in
// the piece's local (s, t): each lane takes exactly the steps NewtonStepper::step and iterate
// take for a single ray (the same operations in the same order; masks stand for the
// branches). Then the lanes that found a root evaluate the piece's 3D net there, as
// finishOnNet does.
template <int DU, int DV>
void LockstepT(const PatchPiece& piece, const LaneNet& net, const NewtonSettings& settings,
               LaneNewton& io) {
    const D d;
    const int du = piece.net.du, dv = piece.net.dv;
    const double* weights = piece.net.weights;
    const double* projected[2] = {net.x, net.y};
    const double* points[3] = {&piece.net.points[0].x, &piece.net.points[0].y,
                               &piece.net.points[0].z};
    const V zero = hn::Zero(d), one = hn::Set(d, 1.0), half = hn::Set(d, 0.5);
    const V pu = hn::Set(d, piece.u1 - piece.u0), pv = hn::Set(d, piece.v1 - piece.v0);
    const V tolerance = hn::Set(d, settings.tolerance * settings.tolerance);
    const V tiny = hn::Set(d, 1e-14), inf = hn::Set(d, INFINITY);
    const V up = hn::Set(d, 0.1), down = hn::Set(d, -0.1);
    const V maxIterations = hn::Set(d, double(settings.maxIterations));
    const V rootCode = hn::Set(d, double(LaneNewton::kRoot));
    const V failedCode = hn::Set(d, double(LaneNewton::kFailed));
    auto clamp = [&](V x) { // std::clamp(x, 0, 1): (x < 0) ? 0 : (1 < x) ? 1 : x
        return hn::IfThenElse(hn::Lt(x, zero), zero, hn::IfThenElse(hn::Lt(one, x), one, x));
    };
    for (size_t l = 0; l < size_t(kPacketLanes); l += hn::Lanes(d)) {
        V s = hn::Load(d, io.s + l), t = hn::Load(d, io.t + l);
        V status = hn::Load(d, io.status + l);
        auto running = hn::Eq(status, zero);
        V iterations = zero, closest = inf, previous = inf; // squared errors
        auto perturbed = hn::Lt(inf, inf), wasOutside = perturbed; // all false
        for (;;) {
            const auto capped = hn::And(running, hn::Eq(iterations, maxIterations));
            status = hn::IfThenElse(capped, failedCode, status);
            running = hn::AndNot(capped, running);
            if (hn::AllFalse(d, running))
                break;
            iterations = hn::IfThenElse(running, hn::Add(iterations, one), iterations);
            V f[2], fs[2], ft[2];
            SumChunk<DU, DV, 2, false>(d, du, dv, projected, kPacketLanes, l, weights,
                                       hn::IfThenElse(running, s, half),
                                       hn::IfThenElse(running, t, half), f, fs, ft);
            const V j11 = fs[0], j12 = ft[0], j21 = fs[1], j22 = ft[1];
            const V squared = hn::Add(hn::Mul(f[0], f[0]), hn::Mul(f[1], f[1]));
            closest = hn::IfThenElse(hn::And(running, hn::Lt(squared, closest)), squared, closest);
            const auto root = hn::And(running, hn::Lt(squared, tolerance));
            status = hn::IfThenElse(root, rootCode, status);
            running = hn::AndNot(root, running);
            const auto diverging = hn::And(running, hn::Gt(squared, previous));
            status = hn::IfThenElse(diverging, failedCode, status);
            running = hn::AndNot(diverging, running);
            previous = hn::IfThenElse(running, squared, previous);
            const V det = hn::Sub(hn::Mul(j11, j22), hn::Mul(j12, j21));
            const V scale = hn::Add(
                hn::Add(hn::Mul(hn::Add(hn::Abs(j11), hn::Abs(j22)),
                                hn::Add(hn::Abs(j12), hn::Abs(j21))),
                        hn::Mul(j11, j11)),
                hn::Mul(j22, j22));
            const auto singular =
                hn::And(running, hn::Not(hn::Gt(hn::Abs(det), hn::Mul(tiny, scale))));
            // Singular twice: failed. Singular first: a little off the spot, once.
            const auto stuck = hn::And(singular, perturbed);
            status = hn::IfThenElse(stuck, failedCode, status);
            running = hn::AndNot(stuck, running);
            const auto nudge = hn::AndNot(perturbed, singular);
            const V nudgedS = hn::Add(s, hn::Mul(hn::IfThenElse(hn::Lt(s, half), up, down), one));
            const V nudgedT = hn::Add(t, hn::Mul(hn::IfThenElse(hn::Lt(t, half), up, down), one));
            perturbed = hn::Or(perturbed, nudge);
            previous = hn::IfThenElse(nudge, inf, previous);
            // The Newton step, pulled back onto the piece; pulled back twice in a row: failed.
            auto stepping = hn::AndNot(singular, running);
            const V inverse = hn::Div(one, det);
            const V ns = hn::Sub(s, hn::Mul(hn::Sub(hn::Mul(j22, f[0]), hn::Mul(j12, f[1])), inverse));
            const V nt = hn::Sub(t, hn::Mul(hn::Sub(hn::Mul(j11, f[1]), hn::Mul(j21, f[0])), inverse));
            const auto infinite =
                hn::AndNot(hn::And(hn::IsFinite(ns), hn::IsFinite(nt)), stepping);
            const V cs = clamp(ns), ct = clamp(nt);
            const auto outside = hn::Or(hn::Ne(cs, ns), hn::Ne(ct, nt));
            const auto leaving = hn::AndNot(infinite, hn::And(stepping, hn::And(outside, wasOutside)));
            const auto ends = hn::Or(infinite, leaving);
            status = hn::IfThenElse(ends, failedCode, status);
            running = hn::AndNot(ends, running);
            stepping = hn::AndNot(ends, stepping);
            wasOutside = hn::Or(hn::And(stepping, outside), hn::AndNot(stepping, wasOutside));
            s = hn::IfThenElse(stepping, cs, hn::IfThenElse(nudge, nudgedS, s));
            t = hn::IfThenElse(stepping, ct, hn::IfThenElse(nudge, nudgedT, t));
        }
        hn::Store(s, d, io.s + l);
        hn::Store(t, d, io.t + l);
        hn::Store(status, d, io.status + l);
        hn::Store(iterations, d, io.iterations + l);
        hn::Store(hn::Sqrt(closest), d, io.closest + l); // sqrt is monotone: the smallest |F|
        // finishOnNet's evaluation on the 3D net at the roots (other lanes at the centre).
        const auto root = hn::Eq(status, rootCode);
        if (hn::AllFalse(d, root))
            continue;
        V position[3], ds[3], dt[3];
        SumChunk<DU, DV, 3, true>(d, du, dv, points, 3, l, weights, hn::IfThenElse(root, s, half),
                                  hn::IfThenElse(root, t, half), position, ds, dt);
        for (int c = 0; c < 3; ++c) {
            hn::Store(position[c], d, io.position[c] + l);
            hn::Store(hn::Div(ds[c], pu), d, io.du[c] + l);
            hn::Store(hn::Div(dt[c], pv), d, io.dv[c] + l);
        }
    }
}

void Lockstep(const PatchPiece& piece, const LaneNet& net, const NewtonSettings& settings,
              LaneNewton& io) {
    const int du = piece.net.du, dv = piece.net.dv;
    if (du == 3 && dv == 3)
        return LockstepT<3, 3>(piece, net, settings, io);
    if (du == 2 && dv == 2)
        return LockstepT<2, 2>(piece, net, settings, io);
    if (du == 1 && dv == 1)
        return LockstepT<1, 1>(piece, net, settings, io);
    return LockstepT<-1, -1>(piece, net, settings, io);
}

} // namespace HWY_NAMESPACE
} // namespace render::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace render::detail {

HWY_EXPORT(MakeRays);
HWY_EXPORT(ProjectNet);
HWY_EXPORT(Lockstep);
HWY_EXPORT(BoxOrSlab);
HWY_EXPORT(Hull);
HWY_EXPORT(Starts);

void makePacketRays(const core::Ray* rays, PlaneRay* planes, PacketRays& soa) {
    HWY_DYNAMIC_DISPATCH(MakeRays)(rays, planes, soa);
}
void projectNetOnLanes(const LanePlanes& planes, const glm::dvec3* points, int count,
                       LaneNet& net) {
    HWY_DYNAMIC_DISPATCH(ProjectNet)(planes, points, count, net);
}
void boxOrSlabOnLanes(const PatchPiece& piece, const LaneRays& rays, const double* tMin,
                      const double* tMax, double tolerance, LaneTests& out) {
    HWY_DYNAMIC_DISPATCH(BoxOrSlab)(piece, rays, tMin, tMax, tolerance, out);
}
void hullOnLanes(const LaneNet& net, int count, double tolerance, LaneTests& out) {
    HWY_DYNAMIC_DISPATCH(Hull)(net, count, tolerance, out);
}
void startsOnLanes(const PatchPiece& piece, const LaneRays& rays, LaneTests& out) {
    HWY_DYNAMIC_DISPATCH(Starts)(piece, rays, out);
}
void newtonOnLanes(const PatchPiece& piece, const LaneNet& net, const NewtonSettings& settings,
                   LaneNewton& io) {
    HWY_DYNAMIC_DISPATCH(Lockstep)(piece, net, settings, io);
}

} // namespace render::detail
#endif
