// Where a secondary ray leaves a surface: the proofs that it cannot meet a piece again (of the
// patch it leaves, or of any patch), so the piece need not be searched.
#include "patchwork/render/PatchPieces.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace render {

namespace {

// H at (u, v) lies on the piece with this domain (not a hit within the margin beside it).
bool onDomain(double u0, double u1, double v0, double v1, double u, double v) {
    return u >= u0 && u <= u1 && v >= v0 && v <= v1;
}

// The cone keeps d and side on one side of every tangent plane.
bool keepsOnOneSide(const PatchPiece::NormalCone& cone, const glm::dvec3& d,
                    const glm::dvec3& side) {
    const double alongD = glm::dot(d, cone.axis), alongSide = glm::dot(side, cone.axis);
    return std::abs(alongD) > cone.sine && std::abs(alongSide) > cone.sine &&
           (alongD > 0) == (alongSide > 0);
}

// The highest coefficient of the four parts of a scalar Bezier net (u fastest) split by de
// Casteljau at (s, t), h / w for a rational net (heights h weighted, weights w). Rows are
// split along s first; the t split then runs on whole rows at once. The orders are template
// arguments where they are known (bicubic nets), so the loops unroll and vectorise.
template <int NU, int NV, bool kRational>
double highestAfterSplit(const double* h, const double* w, int nu, int nv, double s, double t) {
    if constexpr (NU > 0) {
        nu = NU;
        nv = NV;
    }
    constexpr int kOrder = NU > 0 ? NU : PatchPiece::kMaxBelowOrder;
    constexpr int kWidth = 2 * kOrder - 1;
    const int wu = 2 * nu - 1;
    constexpr int layers = kRational ? 2 : 1;
    double rows[2][kOrder][kWidth]; // [height, weight][row][split column]
    for (int layer = 0; layer < layers; ++layer)
        for (int j = 0; j < nv; ++j) {
            const double* in = (layer ? w : h) + j * nu;
            double work[kOrder];
            for (int i = 0; i < nu; ++i)
                work[i] = in[i];
            double* row = rows[layer][j];
            for (int level = 0; level < nu; ++level) {
                row[level] = work[0];
                row[wu - 1 - level] = work[nu - 1 - level];
                for (int k = 0; k + 1 < nu - level; ++k)
                    work[k] += s * (work[k + 1] - work[k]);
            }
        }
    double highest[kWidth];
    for (int i = 0; i < wu; ++i)
        highest[i] = -INFINITY;
    auto take = [&](int row) {
        for (int i = 0; i < wu; ++i)
            highest[i] = std::max(highest[i], kRational ? rows[0][row][i] / rows[layers - 1][row][i]
                                                        : rows[0][row][i]);
    };
    // Along t: level by level, the first row of what is left is a row of the lower parts and
    // the last a row of the upper parts.
    for (int level = 0; level < nv; ++level) {
        const int last = nv - 1 - level;
        take(0);
        take(last);
        for (int layer = 0; layer < layers; ++layer)
            for (int k = 0; k < last; ++k)
                for (int i = 0; i < wu; ++i)
                    rows[layer][k][i] += t * (rows[layer][k + 1][i] - rows[layer][k][i]);
    }
    double most = -INFINITY;
    for (int i = 0; i < wu; ++i)
        most = std::max(most, highest[i]);
    return most;
}

double highestAfterSplit(const double* h, const double* w, int nu, int nv, double s, double t) {
    if (nu == 4 && nv == 4)
        return w ? highestAfterSplit<4, 4, true>(h, w, nu, nv, s, t)
                 : highestAfterSplit<4, 4, false>(h, w, nu, nv, s, t);
    return w ? highestAfterSplit<0, 0, true>(h, w, nu, nv, s, t)
             : highestAfterSplit<0, 0, false>(h, w, nu, nv, s, t);
}

} // namespace

bool PatchPiece::leavesForGood(const glm::dvec3& d, const glm::dvec3& side, double u,
                               double v) const {
    if (!onDomain(u0, u1, v0, v1, u, v))
        return false;
    if (keepsOnOneSide(normalCone(), d, side))
        return true;
    const NormalFan* fan = normalFan(); // where the round cone is too wide
    return fan && fan->keepsOnOneSide(d, side);
}

bool PatchPiece::liesBelow(const glm::dvec3& origin, const glm::dvec3& d, double tMin,
                           const glm::dvec3& side, double splitS, double splitT) const {
    const int nu = net.du + 1, nv = net.dv + 1;
    const double rise = glm::dot(side, d);
    if (!hasNet() || rise <= 0 || nu > kMaxBelowOrder || nv > kMaxBelowOrder)
        return false;
    // Heights above the plane, side . (P - origin), weighted for a rational net (the weights
    // are positive, so the signs and the parts' ratios bound the rational height).
    const int n = nu * nv;
    const double base = glm::dot(side, origin), reach = rise * tMin;
    // The corners are points of the piece: one above the plane by the reach fails the test
    // before the split is paid for (most pieces of a surface curving towards the ray).
    for (const int k : {0, nu - 1, n - nu, n - 1})
        if (glm::dot(side, net.points[k]) - base >= reach)
            return false;
    // The coordinates' size (the box holds the net) for the rounding bound.
    const glm::dvec3 size =
        glm::max(glm::max(glm::abs(origin), glm::abs(bounds.lo)), glm::abs(bounds.hi));
    const double magnitude = std::max({size.x, size.y, size.z});
    double heights[kMaxBelowOrder * kMaxBelowOrder];
    for (int k = 0; k < n; ++k)
        heights[k] = (net.weights ? net.weights[k] : 1.0) * (glm::dot(side, net.points[k]) - base);
    const double* weights = net.weights; // null: polynomial
    // The net itself may do (a piece away from H); else its four parts split at H.
    auto highestOf = [&](const double* h, const double* w, int count) {
        double highest = -INFINITY;
        for (int k = 0; k < count; ++k)
            highest = std::max(highest, w ? h[k] / w[k] : h[k]);
        return highest;
    };
    const double rounding = 1e-12 * magnitude;
    if (highestOf(heights, weights, n) + rounding < reach)
        return true;
    const double highest = highestAfterSplit(heights, weights, nu, nv, std::clamp(splitS, 0.0, 1.0),
                                             std::clamp(splitT, 0.0, 1.0));
    // The ray is rise * t above the plane at t: a point of the piece on the ray has
    // rise * t <= highest (plus rounding, bounded generously by the coordinates' size).
    return highest + rounding < reach;
}

bool PatchPieces::cannotMeet(int from, int to, const glm::dvec3& d, const glm::dvec3& side,
                             double u, double v) const {
    if (from == to)
        return pieces[size_t(from)].leavesForGood(d, side, u, v);
    if (size_t(std::max(from, to)) >= ancestry.size())
        return false; // no regions recorded (a whole patch as one piece)
    const auto& a = ancestry[size_t(from)];
    const auto& b = ancestry[size_t(to)];
    int shared = 0;
    while (shared < kAncestry && a[shared] >= 0 && a[shared] == b[shared])
        ++shared;
    if (shared == 0)
        return false; // different spans
    const Region& r = regions[size_t(a[shared - 1])];
    return onDomain(r.u0, r.u1, r.v0, r.v1, u, v) && keepsOnOneSide(r.cone, d, side);
}

} // namespace render
