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

// Bernstein values and derivatives of degree n at the lanes of x (as in core::evaluateBezier);
// with d2b, the second derivatives too, n (n - 1) times the second difference of degree n - 2.
// N >= 0: the degree is known when compiling (the loops unroll); N < 0: it is n.
template <int N>
HWY_INLINE void Bernstein(D d, int n, V x, V* b, V* db, V* d2b = nullptr) {
    if constexpr (N >= 0)
        n = N;
    const V one = hn::Set(d, 1.0), y = hn::Sub(one, x);
    V lower[kMaxOrder], below[kMaxOrder]; // degree n - 1, and n - 2 when asked
    lower[0] = one;
    if (d2b && n == 2)
        below[0] = one;
    for (int k = 1; k < n; ++k) {
        V saved = hn::Zero(d);
        for (int i = 0; i < k; ++i) {
            const V term = lower[i];
            lower[i] = hn::MulAdd(y, term, saved);
            saved = hn::Mul(x, term);
        }
        lower[k] = saved;
        if (d2b && k == n - 2)
            for (int i = 0; i <= k; ++i)
                below[i] = lower[i];
    }
    if (d2b) {
        const V zero = hn::Zero(d);
        if (n < 2) {
            for (int i = 0; i <= n; ++i)
                d2b[i] = zero;
        } else {
            const V scale = hn::Set(d, double(n) * double(n - 1));
            for (int i = 0; i <= n; ++i) {
                const V a = i >= 2 ? below[i - 2] : zero;
                const V m = i >= 1 && i - 1 <= n - 2 ? below[i - 1] : zero;
                const V c = i <= n - 2 ? below[i] : zero;
                d2b[i] = hn::Mul(scale, hn::Add(hn::Sub(a, hn::Add(m, m)), c));
            }
        }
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

// One group of Lanes(d) pairs; DU, DV >= 0 are the degrees when known at compile time;
// SECOND: the second partials too (into `second`).
template <int DU, int DV, int C, bool SECOND>
HWY_INLINE void Group(D d, int du, int dv, const double* q, const double* s, const double* t,
                      const PointBatch& out, const SecondPartialsBatch* second, size_t at) {
    if constexpr (DU >= 0)
        du = DU;
    if constexpr (DV >= 0)
        dv = DV;
    V bu[kMaxOrder], dbu[kMaxOrder], bv[kMaxOrder], dbv[kMaxOrder];
    V d2bu[SECOND ? kMaxOrder : 1], d2bv[SECOND ? kMaxOrder : 1];
    Bernstein<DU>(d, du, hn::LoadU(d, s + at), bu, dbu, SECOND ? d2bu : nullptr);
    Bernstein<DV>(d, dv, hn::LoadU(d, t + at), bv, dbv, SECOND ? d2bv : nullptr);
    const int nu = du + 1;
    const V zero = hn::Zero(d);
    V p[C], ps[C], pt[C], pss[C], pst[C], ptt[C];
    for (int c = 0; c < C; ++c)
        p[c] = ps[c] = pt[c] = pss[c] = pst[c] = ptt[c] = zero;
    for (int j = 0; j <= dv; ++j) {
        V row[C], rowS[C], rowSS[C];
        for (int c = 0; c < C; ++c)
            row[c] = rowS[c] = rowSS[c] = zero;
        for (int i = 0; i < nu; ++i) {
            const double* point = q + C * (i + j * nu);
            for (int c = 0; c < C; ++c) {
                const V qc = hn::Set(d, point[c]);
                row[c] = hn::MulAdd(bu[i], qc, row[c]);
                rowS[c] = hn::MulAdd(dbu[i], qc, rowS[c]);
                if constexpr (SECOND)
                    rowSS[c] = hn::MulAdd(d2bu[i], qc, rowSS[c]);
            }
        }
        for (int c = 0; c < C; ++c) {
            p[c] = hn::MulAdd(bv[j], row[c], p[c]);
            ps[c] = hn::MulAdd(bv[j], rowS[c], ps[c]);
            pt[c] = hn::MulAdd(dbv[j], row[c], pt[c]);
            if constexpr (SECOND) {
                pss[c] = hn::MulAdd(bv[j], rowSS[c], pss[c]);
                pst[c] = hn::MulAdd(dbv[j], rowS[c], pst[c]);
                ptt[c] = hn::MulAdd(d2bv[j], row[c], ptt[c]);
            }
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
            if constexpr (SECOND) {
                hn::StoreU(pss[c], d, second->ss[c] + at);
                hn::StoreU(pst[c], d, second->st[c] + at);
                hn::StoreU(ptt[c], d, second->tt[c] + at);
            }
        }
    } else {
        // The quotient rule: S = P / w, S_s = (P_s - w_s S) / w, and to second order
        // S_ss = (P_ss - 2 w_s S_s - w_ss S) / w, S_st = (P_st - w_s S_t - w_t S_s - w_st S) / w.
        const V inverse = hn::Div(hn::Set(d, 1.0), p[3]);
        for (int c = 0; c < 3; ++c) {
            const V x = hn::Mul(p[c], inverse);
            const V xs = hn::Mul(hn::NegMulAdd(ps[3], x, ps[c]), inverse);
            const V xt = hn::Mul(hn::NegMulAdd(pt[3], x, pt[c]), inverse);
            hn::StoreU(x, d, position[c] + at);
            hn::StoreU(xs, d, alongS[c] + at);
            hn::StoreU(xt, d, alongT[c] + at);
            if constexpr (SECOND) {
                const V two = hn::Set(d, 2.0);
                V ss = hn::NegMulAdd(hn::Mul(two, ps[3]), xs, pss[c]);
                ss = hn::NegMulAdd(pss[3], x, ss);
                V st = hn::NegMulAdd(ps[3], xt, pst[c]);
                st = hn::NegMulAdd(pt[3], xs, st);
                st = hn::NegMulAdd(pst[3], x, st);
                V tt = hn::NegMulAdd(hn::Mul(two, pt[3]), xt, ptt[c]);
                tt = hn::NegMulAdd(ptt[3], x, tt);
                hn::StoreU(hn::Mul(ss, inverse), d, second->ss[c] + at);
                hn::StoreU(hn::Mul(st, inverse), d, second->st[c] + at);
                hn::StoreU(hn::Mul(tt, inverse), d, second->tt[c] + at);
            }
        }
    }
}

using GroupFunction = void (*)(D, int, int, const double*, const double*, const double*,
                               const PointBatch&, const SecondPartialsBatch*, size_t);

// Bicubic (the common case) and bilinear/biquadratic nets unrolled for Newton's point and
// partials; the second partials (analysis, not the hot path) at run-time degrees only, which
// keeps this file's compile time (every Highway target) in bounds.
template <int C, bool SECOND>
GroupFunction groupFor(int du, int dv) {
    if constexpr (!SECOND) {
        if (du == 3 && dv == 3)
            return &Group<3, 3, C, false>;
        if (du == 2 && dv == 2)
            return &Group<2, 2, C, false>;
        if (du == 1 && dv == 1)
            return &Group<1, 1, C, false>;
    }
    return &Group<-1, -1, C, SECOND>;
}

void EvaluateBatch(const core::BezierNetView& net, const double* s, const double* t, size_t count,
                   const PointBatch& out, const SecondPartialsBatch* second) {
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
    const GroupFunction group =
        second ? (net.weights ? groupFor<4, true>(net.du, net.dv) : groupFor<3, true>(net.du, net.dv))
               : (net.weights ? groupFor<4, false>(net.du, net.dv) : groupFor<3, false>(net.du, net.dv));
    size_t at = 0;
    for (; at + lanes <= count; at += lanes)
        group(d, net.du, net.dv, q, s, t, out, second, at);
    if (at == count)
        return;
    // The tail through padded copies.
    constexpr size_t kMaxLanes = 64;
    assert(lanes <= kMaxLanes);
    double ps[kMaxLanes], pt[kMaxLanes], buffer[18][kMaxLanes];
    const size_t rest = count - at;
    std::fill(ps, ps + lanes, 0.5);
    std::fill(pt, pt + lanes, 0.5);
    std::copy(s + at, s + count, ps);
    std::copy(t + at, t + count, pt);
    const PointBatch padded{buffer[0], buffer[1], buffer[2], buffer[3], buffer[4],
                            buffer[5], buffer[6], buffer[7], buffer[8]};
    const SecondPartialsBatch paddedSecond{{buffer[9], buffer[10], buffer[11]},
                                           {buffer[12], buffer[13], buffer[14]},
                                           {buffer[15], buffer[16], buffer[17]}};
    group(d, net.du, net.dv, q, ps, pt, padded, second ? &paddedSecond : nullptr, 0);
    double* const targets[9] = {out.x, out.y, out.z, out.sx, out.sy, out.sz, out.tx, out.ty, out.tz};
    for (int c = 0; c < 9; ++c)
        std::copy(buffer[c], buffer[c] + rest, targets[c] + at);
    if (second)
        for (int c = 0; c < 3; ++c) {
            std::copy(buffer[9 + c], buffer[9 + c] + rest, second->ss[c] + at);
            std::copy(buffer[12 + c], buffer[12 + c] + rest, second->st[c] + at);
            std::copy(buffer[15 + c], buffer[15 + c] + rest, second->tt[c] + at);
        }
}

size_t Lanes() { return hn::Lanes(D()); }
const char* Target() { return hwy::TargetName(HWY_TARGET); }

} // namespace HWY_NAMESPACE
} // namespace render
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace render {

HWY_EXPORT(EvaluateBatch);
HWY_EXPORT(Lanes);
HWY_EXPORT(Target);

void evaluateBezierBatch(const core::BezierNetView& net, const double* s, const double* t,
                         size_t count, const PointBatch& out) {
    HWY_DYNAMIC_DISPATCH(EvaluateBatch)(net, s, t, count, out, nullptr);
}

void evaluateBezierBatch(const core::BezierNetView& net, const double* s, const double* t,
                         size_t count, const PointBatch& out, const SecondPartialsBatch& second) {
    HWY_DYNAMIC_DISPATCH(EvaluateBatch)(net, s, t, count, out, &second);
}

const char* bezierBatchTarget() {
    // The target the dispatch picks (the best one compiled in that the CPU supports), asked of
    // the dispatch itself.
    return HWY_DYNAMIC_DISPATCH(Target)();
}

size_t bezierBatchLanes() { return HWY_DYNAMIC_DISPATCH(Lanes)(); }

} // namespace render
#endif
