// rootCountByWinding for the eight lanes of a packet at once (Google Highway, dispatched at run
// time), for polynomial nets: every lane reads the same control points of its own projection,
// so the boundary's chords, hull tests and splits run lane-parallel, operation for operation
// as RootCount.cpp's scalar count.
#include "patchwork/render/PacketKernels.h"

#include "patchwork/core/BezierEvaluation.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "WindingKernel.cpp"
#include <hwy/foreach_target.h> // must come before highway.h
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace render::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;

// One boundary curve for every lane of a vector: its control points' (x, y).
struct EdgeLanes {
    int count;
    V x[core::bezier::kMaxOrder], y[core::bezier::kMaxOrder];
};

// RootCount.cpp's clearOfOrigin, lane by lane.
M clearOfOrigin(const D d, const EdgeLanes& c, V margin) {
    const V zero = hn::Zero(d);
    const int n = c.count - 1;
    auto clearAlong = [&](V nx, V ny) {
        const V length = hn::Sqrt(hn::Add(hn::Mul(nx, nx), hn::Mul(ny, ny)));
        M clear = hn::Gt(length, zero);
        const V bound = hn::Mul(margin, length);
        for (int k = 0; k <= n; ++k)
            clear =
                hn::And(clear, hn::Gt(hn::Add(hn::Mul(nx, c.x[k]), hn::Mul(ny, c.y[k])), bound));
        return clear;
    };
    const V x0 = c.x[0], y0 = c.y[0], xn = c.x[n], yn = c.y[n];
    V nx = hn::Sub(y0, yn), ny = hn::Sub(xn, x0);
    const M flip = hn::Lt(hn::Add(hn::Mul(nx, x0), hn::Mul(ny, y0)), zero);
    nx = hn::IfThenElse(flip, hn::Neg(nx), nx);
    ny = hn::IfThenElse(flip, hn::Neg(ny), ny);
    return hn::Or(clearAlong(nx, ny), clearAlong(hn::Add(x0, xn), hn::Add(y0, yn)));
}

// RootCount.cpp's addEdge for the lanes in `pending`: their chords' crossings go into
// `winding` where the curve is clear of the ray, its halves are tried where not; lanes still
// unclear after the last split go into `unclear`.
void addEdge(const D d, const EdgeLanes& c, M pending, int splits, V margin, V& winding,
             M& unclear) {
    const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
    const int n = c.count - 1;
    const M clear = hn::And(pending, clearOfOrigin(d, c, margin));
    const V x0 = c.x[0], y0 = c.y[0], xn = c.x[n], yn = c.y[n];
    const V left = hn::Sub(hn::Mul(x0, yn), hn::Mul(y0, xn));
    const M up = hn::Le(y0, zero);
    const M plus = hn::And(up, hn::And(hn::Gt(yn, zero), hn::Gt(left, zero)));
    const M minus = hn::AndNot(up, hn::And(hn::Le(yn, zero), hn::Lt(left, zero)));
    winding = hn::Sub(hn::Add(winding, hn::IfThenElseZero(hn::And(clear, plus), one)),
                      hn::IfThenElseZero(hn::And(clear, minus), one));
    const M rest = hn::AndNot(clear, pending);
    if (hn::AllFalse(d, rest))
        return;
    if (splits == kMaxEdgeSplits) {
        unclear = hn::Or(unclear, rest);
        return;
    }
    // de Casteljau at the middle, as RootCount.cpp's split.
    EdgeLanes t, lo, hi;
    t.count = lo.count = hi.count = c.count;
    for (int k = 0; k <= n; ++k) {
        t.x[k] = c.x[k];
        t.y[k] = c.y[k];
    }
    const V half = hn::Set(d, 0.5);
    for (int r = 0; r <= n; ++r) {
        lo.x[r] = t.x[0];
        lo.y[r] = t.y[0];
        hi.x[n - r] = t.x[n - r];
        hi.y[n - r] = t.y[n - r];
        for (int k = 0; k < n - r; ++k) {
            t.x[k] = hn::Mul(half, hn::Add(t.x[k], t.x[k + 1]));
            t.y[k] = hn::Mul(half, hn::Add(t.y[k], t.y[k + 1]));
        }
    }
    addEdge(d, lo, rest, splits + 1, margin, winding, unclear);
    addEdge(d, hi, rest, splits + 1, margin, winding, unclear);
}

void Winding(const LaneNet& net, int nu, int nv, const double* single, double tolerance,
             LaneRoots& out) {
    const D d;
    const V zero = hn::Zero(d), margin = hn::Set(d, tolerance);
    for (size_t l = 0; l < size_t(kPacketLanes); l += hn::Lanes(d)) {
        const M once = hn::Ne(hn::LoadU(d, single + l), zero);
        V winding = zero;
        M unclear = hn::Lt(zero, zero); // all false
        if (!hn::AllFalse(d, once))
            for (const BoundaryEdge& e : boundaryEdges(nu, nv)) {
                EdgeLanes c;
                c.count = e.count;
                for (int k = 0; k < e.count; ++k) {
                    c.x[k] = hn::Load(d, net.x + (e.first + k * e.step) * kPacketLanes + l);
                    c.y[k] = hn::Load(d, net.y + (e.first + k * e.step) * kPacketLanes + l);
                }
                addEdge(d, c, once, 0, margin, winding, unclear);
            }
        const V roots = hn::IfThenElse(unclear, hn::Set(d, -1.0), hn::Abs(winding));
        hn::Store(hn::IfThenElse(once, roots, hn::Set(d, -1.0)), d, out.roots + l);
    }
}

} // namespace HWY_NAMESPACE
} // namespace render::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace render::detail {

HWY_EXPORT(Winding);

void windingOnLanes(const LaneNet& net, int nu, int nv, const double* single, double tolerance,
                    LaneRoots& out) {
    HWY_DYNAMIC_DISPATCH(Winding)(net, nu, nv, single, tolerance, out);
}

} // namespace render::detail
#endif
