#pragma once
// Bezier-piece evaluation of many parameter pairs at once, SIMD across the pairs (Google
// Highway, the widest instruction set the CPU has, chosen at run time). The same sums as
// core::evaluateBezier, the scalar reference: the two agree to rounding.
#include "patchwork/core/BezierPatch.h"

#include <cstddef>

namespace render {

// Structure of arrays: point k is (x[k], y[k], z[k]), its partials d/ds and d/dt likewise.
struct PointBatch {
    double* x;
    double* y;
    double* z;
    double* sx;
    double* sy;
    double* sz;
    double* tx;
    double* ty;
    double* tz;
};

// Second partials, per component (0 x, 1 y, 2 z): ss[c][k] is d2/ds2 of point k, and so on.
struct SecondPartialsBatch {
    double* ss[3];
    double* st[3];
    double* tt[3];
};

// Point and partials with respect to the local parameters at (s[k], t[k]), k < count.
void evaluateBezierBatch(const core::BezierNetView& net, const double* s, const double* t,
                         size_t count, const PointBatch& out);
// The same and the second partials (rational nets by the full quotient rule), for analysis.
void evaluateBezierBatch(const core::BezierNetView& net, const double* s, const double* t,
                         size_t count, const PointBatch& out, const SecondPartialsBatch& second);

// The instruction set the batch runs on (for example "AVX3" or "AVX2"), and its lane count.
const char* bezierBatchTarget();
size_t bezierBatchLanes();

} // namespace render
