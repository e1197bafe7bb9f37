// The packet search's SIMD kernels (Google Highway, dispatched at run time) for the rays, the
// projected nets, the box, hull and starting-point tests: each repeats the single-ray code's
// arithmetic operation for operation, lane by lane. The first Newton run is NewtonKernel.cpp's,
// the winding count WindingKernel.cpp's.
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

} // namespace HWY_NAMESPACE
} // namespace render::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace render::detail {

HWY_EXPORT(MakeRays);
HWY_EXPORT(ProjectNet);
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

} // namespace render::detail
#endif
