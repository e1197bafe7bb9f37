#include "patchwork/render/BezierBatch.h"

#include <algorithm>
#include <cassert>

// Highway compiles this file once per instruction set and dispatches at run time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "BezierBatch.cpp"
#include <hwy/foreach_target.h> // must come before highway.h
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace render {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

constexpr int kMaxOrder = 32; // degree + 1

using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;

// Bernstein values and derivatives of degree n at the lanes of x (as in core::evaluateBezier).
HWY_INLINE void Bernstein(D d, int n, V x, V* b, V* db) {
    const V one = hn::Set(d, 1.0), y = hn::Sub(one, x);
    V lower[kMaxOrder];
    lower[0] = one;
    for (int k = 1; k < n; ++k) {
        V saved = hn::Zero(d);
        for (int i = 0; i < k; ++i) {
            const V term = lower[i];
            lower[i] = hn::MulAdd(y, term, saved);
            saved = hn::Mul(x, term);
        }
        lower[k] = saved;
    }
    if (n == 0) {
        b[0] = one;
        db[0] = hn::Zero(d);
        return;
    }
    const V degree = hn::Set(d, double(n));
    for (int i = 0; i <= n; ++i) {
        const V left = i > 0 ? lower[i - 1] : hn::Zero(d);
        const V right = i < n ? lower[i] : hn::Zero(d);
        b[i] = hn::MulAdd(x, left, hn::Mul(y, right));
        db[i] = hn::Mul(degree, hn::Sub(left, right));
    }
}

// One group of Lanes(d) pairs.
HWY_INLINE void Group(D d, const core::BezierNetView& net, const double* s, const double* t,
                      const PointBatch& out, size_t at) {
    V bu[kMaxOrder], du[kMaxOrder], bv[kMaxOrder], dv[kMaxOrder];
    Bernstein(d, net.du, hn::LoadU(d, s + at), bu, du);
    Bernstein(d, net.dv, hn::LoadU(d, t + at), bv, dv);
    const int nu = net.du + 1;
    const V zero = hn::Zero(d);
    // Homogeneous sums: (x w, y w, z w, w) and their s and t partials.
    V p[4] = {zero, zero, zero, zero}, ps[4] = {zero, zero, zero, zero},
      pt[4] = {zero, zero, zero, zero};
    const int components = net.weights ? 4 : 3;
    for (int j = 0; j <= net.dv; ++j) {
        V row[4] = {zero, zero, zero, zero}, rowS[4] = {zero, zero, zero, zero};
        for (int i = 0; i < nu; ++i) {
            const int k = i + j * nu;
            const double w = net.weights ? net.weights[k] : 1.0;
            const double q[4] = {net.points[k].x * w, net.points[k].y * w, net.points[k].z * w, w};
            for (int c = 0; c < components; ++c) {
                const V qc = hn::Set(d, q[c]);
                row[c] = hn::MulAdd(bu[i], qc, row[c]);
                rowS[c] = hn::MulAdd(du[i], qc, rowS[c]);
            }
        }
        for (int c = 0; c < components; ++c) {
            p[c] = hn::MulAdd(bv[j], row[c], p[c]);
            ps[c] = hn::MulAdd(bv[j], rowS[c], ps[c]);
            pt[c] = hn::MulAdd(dv[j], row[c], pt[c]);
        }
    }
    double* const position[3] = {out.x, out.y, out.z};
    double* const alongS[3] = {out.sx, out.sy, out.sz};
    double* const alongT[3] = {out.tx, out.ty, out.tz};
    if (!net.weights) {
        for (int c = 0; c < 3; ++c) {
            hn::StoreU(p[c], d, position[c] + at);
            hn::StoreU(ps[c], d, alongS[c] + at);
            hn::StoreU(pt[c], d, alongT[c] + at);
        }
        return;
    }
    // The quotient rule: S = P / w, S_s = (P_s - w_s S) / w.
    const V inverse = hn::Div(hn::Set(d, 1.0), p[3]);
    for (int c = 0; c < 3; ++c) {
        const V x = hn::Mul(p[c], inverse);
        hn::StoreU(x, d, position[c] + at);
        hn::StoreU(hn::Mul(hn::NegMulAdd(ps[3], x, ps[c]), inverse), d, alongS[c] + at);
        hn::StoreU(hn::Mul(hn::NegMulAdd(pt[3], x, pt[c]), inverse), d, alongT[c] + at);
    }
}

void EvaluateBatch(const core::BezierNetView& net, const double* s, const double* t, size_t count,
                   const PointBatch& out) {
    const D d;
    const size_t lanes = hn::Lanes(d);
    size_t at = 0;
    for (; at + lanes <= count; at += lanes)
        Group(d, net, s, t, out, at);
    if (at == count)
        return;
    // The tail through padded copies.
    constexpr size_t kMaxLanes = 64;
    assert(lanes <= kMaxLanes);
    double ps[kMaxLanes], pt[kMaxLanes], buffer[9][kMaxLanes];
    const size_t rest = count - at;
    std::fill(ps, ps + lanes, 0.5);
    std::fill(pt, pt + lanes, 0.5);
    std::copy(s + at, s + count, ps);
    std::copy(t + at, t + count, pt);
    const PointBatch padded{buffer[0], buffer[1], buffer[2], buffer[3], buffer[4],
                            buffer[5], buffer[6], buffer[7], buffer[8]};
    Group(d, net, ps, pt, padded, 0);
    double* const targets[9] = {out.x, out.y, out.z, out.sx, out.sy, out.sz, out.tx, out.ty, out.tz};
    for (int c = 0; c < 9; ++c)
        std::copy(buffer[c], buffer[c] + rest, targets[c] + at);
}

size_t Lanes() { return hn::Lanes(D()); }

} // namespace HWY_NAMESPACE
} // namespace render
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace render {

HWY_EXPORT(EvaluateBatch);
HWY_EXPORT(Lanes);

void evaluateBezierBatch(const core::BezierNetView& net, const double* s, const double* t,
                         size_t count, const PointBatch& out) {
    HWY_DYNAMIC_DISPATCH(EvaluateBatch)(net, s, t, count, out);
}

const char* bezierBatchTarget() {
    // The target the dispatch picks: the best one compiled in that the CPU supports.
    return hwy::TargetName(hwy::SupportedAndGeneratedTargets()[0]);
}

size_t bezierBatchLanes() { return HWY_DYNAMIC_DISPATCH(Lanes)(); }

} // namespace render
#endif
