// The first Newton run of a packet's lanes in lockstep (Google Highway, dispatched at run time):
// each lane takes exactly the steps the single-ray search takes, operation for operation.
#include "patchwork/render/PacketKernels.h"

#include "patchwork/core/BezierEvaluation.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "NewtonKernel.cpp"
#include <hwy/foreach_target.h> // must come before highway.h
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace render::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;
using core::bezier::kMaxOrder;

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

HWY_EXPORT(Lockstep);

void newtonOnLanes(const PatchPiece& piece, const LaneNet& net, const NewtonSettings& settings,
                   LaneNewton& io) {
    HWY_DYNAMIC_DISPATCH(Lockstep)(piece, net, settings, io);
}

} // namespace render::detail
#endif
