#include "patchwork/render/BezierBatch.h"

#include <algorithm>
#include <cassert>
#include <vector>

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
// N >= 0: the degree is known when compiling (the loops unroll); N < 0: it is n.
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
    b[0] = hn::Mul(y, lower[0]);
    db[0] = hn::Neg(hn::Mul(degree, lower[0]));
    for (int i = 1; i < n; ++i) {
        b[i] = hn::MulAdd(x, lower[i - 1], hn::Mul(y, lower[i]));
        db[i] = hn::Mul(degree, hn::Sub(lower[i - 1], lower[i]));
    }
    b[n] = hn::Mul(x, lower[n - 1]);
    db[n] = hn::Mul(degree, lower[n - 1]);
}

// One group of Lanes(d) pairs; DU, DV >= 0 are the degrees when known at compile time.
template <int DU, int DV, int C>
HWY_INLINE void Group(D d, int du, int dv, const double* q, const double* s, const double* t,
                      const PointBatch& out, size_t at) {
    if constexpr (DU >= 0)
        du = DU;
    if constexpr (DV >= 0)
        dv = DV;
    V bu[kMaxOrder], dbu[kMaxOrder], bv[kMaxOrder], dbv[kMaxOrder];
    Bernstein<DU>(d, du, hn::LoadU(d, s + at), bu, dbu);
    Bernstein<DV>(d, dv, hn::LoadU(d, t + at), bv, dbv);
    const int nu = du + 1;
    const V zero = hn::Zero(d);
    V p[C], ps[C], pt[C];
    for (int c = 0; c < C; ++c)
        p[c] = ps[c] = pt[c] = zero;
    for (int j = 0; j <= dv; ++j) {
        V row[C], rowS[C];
        for (int c = 0; c < C; ++c)
            row[c] = rowS[c] = zero;
        for (int i = 0; i < nu; ++i) {
            const double* point = q + C * (i + j * nu);
            for (int c = 0; c < C; ++c) {
                const V qc = hn::Set(d, point[c]);
                row[c] = hn::MulAdd(bu[i], qc, row[c]);
                rowS[c] = hn::MulAdd(dbu[i], qc, rowS[c]);
            }
        }
        for (int c = 0; c < C; ++c) {
            p[c] = hn::MulAdd(bv[j], row[c], p[c]);
            ps[c] = hn::MulAdd(bv[j], rowS[c], ps[c]);
            pt[c] = hn::MulAdd(dbv[j], row[c], pt[c]);
        }
    }
    double* const position[3] = {out.x, out.y, out.z};
    double* const alongS[3] = {out.sx, out.sy, out.sz};
    double* const alongT[3] = {out.tx, out.ty, out.tz};
    if constexpr (C == 3) {
        for (int c = 0; c < 3; ++c) {
            hn::StoreU(p[c], d, position[c] + at);
            hn::StoreU(ps[c], d, alongS[c] + at);
            hn::StoreU(pt[c], d, alongT[c] + at);
        }
    } else {
        // The quotient rule: S = P / w, S_s = (P_s - w_s S) / w.
        const V inverse = hn::Div(hn::Set(d, 1.0), p[3]);
        for (int c = 0; c < 3; ++c) {
            const V x = hn::Mul(p[c], inverse);
            hn::StoreU(x, d, position[c] + at);
            hn::StoreU(hn::Mul(hn::NegMulAdd(ps[3], x, ps[c]), inverse), d, alongS[c] + at);
            hn::StoreU(hn::Mul(hn::NegMulAdd(pt[3], x, pt[c]), inverse), d, alongT[c] + at);
        }
    }
}

using GroupFunction = void (*)(D, int, int, const double*, const double*, const double*,
                               const PointBatch&, size_t);

// Bicubic (the common case) and bilinear/biquadratic nets unrolled; others at run time.
template <int C>
GroupFunction groupFor(int du, int dv) {
    if (du == 3 && dv == 3)
        return &Group<3, 3, C>;
    if (du == 2 && dv == 2)
        return &Group<2, 2, C>;
    if (du == 1 && dv == 1)
        return &Group<1, 1, C>;
    return &Group<-1, -1, C>;
}

void EvaluateBatch(const core::BezierNetView& net, const double* s, const double* t, size_t count,
                   const PointBatch& out) {
    const D d;
    const size_t lanes = hn::Lanes(d);
    // The weights applied once for all groups.
    const int components = net.weights ? 4 : 3;
    constexpr int kSmall = 64;
    double small[4 * kSmall];
    std::vector<double> large;
    double* q = small;
    if (net.count() > kSmall) {
        large.resize(size_t(4) * net.count());
        q = large.data();
    }
    for (int k = 0; k < net.count(); ++k) {
        const double w = net.weights ? net.weights[k] : 1.0;
        q[components * k] = net.points[k].x * w;
        q[components * k + 1] = net.points[k].y * w;
        q[components * k + 2] = net.points[k].z * w;
        if (net.weights)
            q[components * k + 3] = w;
    }
    const GroupFunction group = net.weights ? groupFor<4>(net.du, net.dv)
                                            : groupFor<3>(net.du, net.dv);
    size_t at = 0;
    for (; at + lanes <= count; at += lanes)
        group(d, net.du, net.dv, q, s, t, out, at);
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
    group(d, net.du, net.dv, q, ps, pt, padded, 0);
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
