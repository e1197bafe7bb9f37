#include "HomogeneousCurve.h"

#include "CurveAlgorithms.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace core::detail {

namespace {

// The blossom of the curve's polynomial piece on the non-empty span k (U[k] <= t < U[k+1]) at
// the p arguments x: de Boor's algorithm with argument x[r - 1] at level r.
glm::dvec4 blossom(const Curve& c, int k, const double* x) {
    const int p = c.degree;
    const auto& U = c.knots;
    glm::dvec4 d[kMaxDegree + 2];
    for (int j = 0; j <= p; ++j)
        d[j] = c.points[k - p + j];
    for (int r = 1; r <= p; ++r)
        for (int j = p; j >= r; --j) {
            const int i = k - p + j;
            const double a = (x[r - 1] - U[i]) / (U[i + p + 1 - r] - U[i]);
            d[j] = (1.0 - a) * d[j - 1] + a * d[j];
        }
    return d[p];
}

} // namespace

void insertOnce(Curve& c, double t) {
    insertKnotOnce(c.knots, c.points, c.degree, t);
}

Curve extract(Curve c, double a, double b) {
    const int p = c.degree;
    for (int m = multiplicity(c.knots, a); m < p; ++m)
        insertOnce(c, a);
    for (int m = multiplicity(c.knots, b); m < p; ++m)
        insertOnce(c, b);
    const auto& U = c.knots;
    // a: last occurrence at index `last`; with multiplicity >= p the piece starts at point
    // last - p. b: first occurrence `first`; the piece ends at point first - 1.
    const int lastA = static_cast<int>(std::upper_bound(U.begin(), U.end(), a) - U.begin()) - 1;
    const int firstB = static_cast<int>(std::lower_bound(U.begin(), U.end(), b) - U.begin());
    const int begin = lastA - p, end = firstB - 1;
    Curve out;
    out.degree = p;
    out.points.assign(c.points.begin() + begin, c.points.begin() + end + 1);
    out.knots.assign(p + 1, a);
    for (int i = lastA + 1; i < firstB; ++i)
        out.knots.push_back(U[i]);
    out.knots.insert(out.knots.end(), p + 1, b);
    return out;
}

// Degree elevation by one of a clamped curve through blossoms (Prautzsch 1984): every distinct
// knot gains one multiplicity, and each new control point, the elevated blossom at its p + 1
// knots, is the mean of the old blossom at its p-subsets. Only de Boor steps between nearby
// knots: stable at any degree, where The NURBS Book's A5.9 (Bezier split, elevate, knot
// removal) lost up to 1e-2 to rounding at degree 20.
Curve elevateClamped(const Curve& c) {
    const int p = c.degree, ph = p + 1, n = c.count();
    const auto& U = c.knots;
    Curve out;
    out.degree = ph;
    for (size_t i = 0; i < U.size(); ++i) {
        out.knots.push_back(U[i]);
        if (i + 1 == U.size() || U[i + 1] != U[i])
            out.knots.push_back(U[i]);
    }
    const auto& Uh = out.knots;
    const int nh = static_cast<int>(Uh.size()) - ph - 1;
    out.points.resize(static_cast<size_t>(nh));
    double others[kMaxDegree + 1];
    for (int i = 0; i < nh; ++i) {
        const double* args = &Uh[static_cast<size_t>(i) + 1]; // ph of them
        // The piece to take the blossom of: any span inside the arguments (they agree there);
        // at a clamped end, where they are all one value, the span next to it.
        double at = args[0];
        for (int j = 0; j + 1 < ph; ++j)
            if (args[j] < args[j + 1]) {
                at = args[j];
                break;
            }
        const int k = findSpan(U, p, n, at);
        glm::dvec4 sum(0.0);
        // The arguments farthest from the span go to the early levels, whose weights span the
        // widest knot intervals: the later levels then stay closest to convex combinations.
        const double lo = U[static_cast<size_t>(k)], hi = U[static_cast<size_t>(k) + 1];
        auto away = [&](double x) { return x < lo ? lo - x : (x > hi ? x - hi : 0.0); };
        for (int skip = 0; skip < ph; ++skip) {
            for (int j = 0, o = 0; j < ph; ++j)
                if (j != skip)
                    others[o++] = args[j];
            std::stable_sort(others, others + p,
                             [&](double a, double b) { return away(a) > away(b); });
            sum += blossom(c, k, others);
        }
        out.points[static_cast<size_t>(i)] = sum / double(ph);
    }
    return out;
}

// Each new control point is the blossom at its p knots of a piece in its support (they agree
// there); a knot outside the old domain only moves the first or last piece's arguments, and a
// blossom is a polynomial, so extrapolating it is exact.
Curve extendClamped(Curve c, double a, double b) {
    const int p = c.degree;
    const double lo = c.knots[static_cast<size_t>(p)];
    const double hi = c.knots[static_cast<size_t>(c.count())];
    c = extract(std::move(c), lo, hi);
    const int n = c.count();
    const auto& U = c.knots;
    Curve out;
    out.degree = p;
    out.knots.assign(static_cast<size_t>(p) + 1, std::min(a, lo));
    out.knots.insert(out.knots.end(), U.begin() + p + 1, U.begin() + n);
    out.knots.insert(out.knots.end(), static_cast<size_t>(p) + 1, std::max(b, hi));
    out.points.resize(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double* args = &out.knots[static_cast<size_t>(i) + 1];
        double at = args[0];
        for (int j = 0; j + 1 < p; ++j)
            if (args[j] < args[j + 1]) {
                at = args[j];
                break;
            }
        const int k = findSpan(U, p, n, std::clamp(at, lo, hi));
        out.points[static_cast<size_t>(i)] = p == 0 ? c.points[static_cast<size_t>(k)]
                                                    : blossom(c, k, args);
    }
    return out;
}


bool removeOnce(Curve& c, double u, double tolerance) {
    const int p = c.degree, n = c.count() - 1;
    auto& U = c.knots;
    auto& P = c.points;
    int r = -1; // the last index of u
    for (int k = 0; k < static_cast<int>(U.size()); ++k)
        if (U[static_cast<size_t>(k)] == u)
            r = k;
    if (r < 0)
        return false;
    const int s = multiplicity(U, u);
    const int first = r - p, last = r - s, off = first - 1;
    if (off < 0 || last + 1 > n || s > p) // not an interior knot of the domain
        return false;
    auto knot = [&](int k) { return U[static_cast<size_t>(k)]; };
    auto point = [&](int k) -> glm::dvec4& { return P[static_cast<size_t>(k)]; };
    std::vector<glm::dvec4> temp(static_cast<size_t>(last + 2 - off));
    temp.front() = point(off);
    temp.back() = point(last + 1);
    // Solve the insertion equations for the removed curve's points from both ends inwards.
    int i = first, j = last, ii = 1, jj = last - off;
    while (j - i > 0) {
        const double ai = (u - knot(i)) / (knot(i + p + 1) - knot(i));
        const double aj = (u - knot(j)) / (knot(j + p + 1) - knot(j));
        temp[static_cast<size_t>(ii)] = (point(i) - (1.0 - ai) * temp[static_cast<size_t>(ii - 1)]) / ai;
        temp[static_cast<size_t>(jj)] = (point(j) - aj * temp[static_cast<size_t>(jj + 1)]) / (1.0 - aj);
        ++i, ++ii, --j, --jj;
    }
    double gap;
    if (j - i < 0) { // the two sweeps met: they must agree
        gap = glm::distance(temp[static_cast<size_t>(ii - 1)], temp[static_cast<size_t>(jj + 1)]);
    } else { // one point left over: reinserting must give it back
        const double ai = (u - knot(i)) / (knot(i + p + 1) - knot(i));
        gap = glm::distance(point(i), ai * temp[static_cast<size_t>(ii + 1)] +
                                          (1.0 - ai) * temp[static_cast<size_t>(ii - 1)]);
    }
    if (!(gap <= tolerance))
        return false;
    for (i = first, j = last; j - i > 0; ++i, --j) {
        point(i) = temp[static_cast<size_t>(i - off)];
        point(j) = temp[static_cast<size_t>(j - off)];
    }
    U.erase(U.begin() + r);
    P.erase(P.begin() + (2 * r - s - p) / 2);
    return true;
}

} // namespace core::detail
