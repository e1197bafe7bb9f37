// Each surface edit is a curve edit applied to every row (along u) or column (along v) of the
// control net in homogeneous coordinates; all rows share the knot vector, so they stay aligned.
#include "patchwork/core/SurfaceEdits.h"

#include "patchwork/core/Text.h"

#include <glm/vec4.hpp>

#include <algorithm>
#include <tuple>

namespace core {

namespace {

struct Curve {
    int degree;
    std::vector<double> knots;
    std::vector<glm::dvec4> points; // homogeneous (w x, w y, w z, w)
    int count() const { return static_cast<int>(points.size()); }
};

// One Boehm insertion; the caller has checked that t is in the domain and the multiplicity
// stays at or below the degree.
void insertOnce(Curve& c, double t) {
    const int p = c.degree;
    const auto& U = c.knots;
    // k: last index with U[k] <= t (so U[k] <= t < U[k+1]).
    const int k = static_cast<int>(std::upper_bound(U.begin(), U.end(), t) - U.begin()) - 1;
    const int s = multiplicity(U, t);
    std::vector<glm::dvec4> Q(c.points.size() + 1);
    for (int i = 0; i <= k - p; ++i)
        Q[i] = c.points[i];
    for (int i = k - p + 1; i <= k - s; ++i) {
        const double a = (t - U[i]) / (U[i + p] - U[i]);
        Q[i] = a * c.points[i] + (1.0 - a) * c.points[i - 1];
    }
    for (int i = k - s + 1; i < static_cast<int>(Q.size()); ++i)
        Q[i] = c.points[i - 1];
    c.points = std::move(Q);
    c.knots.insert(c.knots.begin() + k + 1, t);
}

// The curve restricted to [a, b] within its domain, with clamped knots.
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

double binomial(int n, int k) {
    double r = 1.0;
    for (int i = 1; i <= k; ++i)
        r = r * (n - k + i) / i;
    return r;
}

// Degree elevation by one of a clamped curve: Piegl & Tiller, The NURBS Book, A5.9 (t = 1).
Curve elevateClamped(const Curve& c) {
    constexpr int t = 1;
    const int p = c.degree;
    const int n = c.count() - 1;
    const int m = n + p + 1;
    const int ph = p + t, ph2 = ph / 2;
    const auto& U = c.knots;
    const auto& Pw = c.points;

    std::vector<std::vector<double>> bezalfs(ph + 1, std::vector<double>(p + 1, 0.0));
    bezalfs[0][0] = bezalfs[ph][p] = 1.0;
    for (int i = 1; i <= ph2; ++i) {
        const double inv = 1.0 / binomial(ph, i);
        for (int j = std::max(0, i - t); j <= std::min(p, i); ++j)
            bezalfs[i][j] = inv * binomial(p, j) * binomial(t, i - j);
    }
    for (int i = ph2 + 1; i <= ph - 1; ++i)
        for (int j = std::max(0, i - t); j <= std::min(p, i); ++j)
            bezalfs[i][j] = bezalfs[ph - i][p - j];

    // Upper bounds on the output sizes: every distinct knot gains one multiplicity.
    const size_t runs = knotRuns(U).size();
    std::vector<glm::dvec4> Qw(Pw.size() + runs + 2);
    std::vector<double> Uh(U.size() + 2 * runs + 2);
    std::vector<glm::dvec4> bpts(p + 1), ebpts(ph + 1), nextbpts(std::max(p - 1, 1));
    std::vector<double> alfs(std::max(p - 1, 1));

    int mh = ph, kind = ph + 1, r = -1, a = p, b = p + 1, cind = 1;
    double ua = U[0];
    Qw[0] = Pw[0];
    for (int i = 0; i <= ph; ++i)
        Uh[i] = ua;
    for (int i = 0; i <= p; ++i)
        bpts[i] = Pw[i];
    while (b < m) {
        const int i0 = b;
        while (b < m && U[b] == U[b + 1])
            ++b;
        const int mul = b - i0 + 1;
        mh += mul + t;
        const double ub = U[b];
        const int oldr = r;
        r = p - mul;
        const int lbz = oldr > 0 ? (oldr + 2) / 2 : 1;
        const int rbz = r > 0 ? ph - (r + 1) / 2 : ph;
        if (r > 0) { // insert ub r times to split off a Bezier segment
            const double numer = ub - ua;
            for (int k = p; k > mul; --k)
                alfs[k - mul - 1] = numer / (U[a + k] - ua);
            for (int j = 1; j <= r; ++j) {
                const int save = r - j, s = mul + j;
                for (int k = p; k >= s; --k)
                    bpts[k] = alfs[k - s] * bpts[k] + (1.0 - alfs[k - s]) * bpts[k - 1];
                nextbpts[save] = bpts[p];
            }
        }
        for (int i = lbz; i <= ph; ++i) { // elevate the Bezier segment
            ebpts[i] = glm::dvec4(0.0);
            for (int j = std::max(0, i - t); j <= std::min(p, i); ++j)
                ebpts[i] += bezalfs[i][j] * bpts[j];
        }
        if (oldr > 1) { // remove knot ua oldr - 1 times
            int first = kind - 2, last = kind;
            const double den = ub - ua;
            const double bet = (ub - Uh[kind - 1]) / den;
            for (int tr = 1; tr < oldr; ++tr) {
                int i = first, j = last, kj = j - kind + 1;
                while (j - i > tr) {
                    if (i < cind) {
                        const double alf = (ub - Uh[i]) / (ua - Uh[i]);
                        Qw[i] = alf * Qw[i] + (1.0 - alf) * Qw[i - 1];
                    }
                    if (j >= lbz) {
                        if (j - tr <= kind - ph + oldr) {
                            const double gam = (ub - Uh[j - tr]) / den;
                            ebpts[kj] = gam * ebpts[kj] + (1.0 - gam) * ebpts[kj + 1];
                        } else {
                            ebpts[kj] = bet * ebpts[kj] + (1.0 - bet) * ebpts[kj + 1];
                        }
                    }
                    ++i;
                    --j;
                    --kj;
                }
                --first;
                ++last;
            }
        }
        if (a != p)
            for (int i = 0; i < ph - oldr; ++i)
                Uh[kind++] = ua;
        for (int j = lbz; j <= rbz; ++j)
            Qw[cind++] = ebpts[j];
        if (b < m) {
            for (int j = 0; j < r; ++j)
                bpts[j] = nextbpts[j];
            for (int j = r; j <= p; ++j)
                bpts[j] = Pw[b - p + j];
            a = b;
            ++b;
            ua = ub;
        } else {
            for (int i = 0; i <= ph; ++i)
                Uh[kind + i] = ub;
        }
    }
    const int nh = mh - ph - 1;
    Curve out;
    out.degree = ph;
    out.points.assign(Qw.begin(), Qw.begin() + nh + 1);
    out.knots.assign(Uh.begin(), Uh.begin() + nh + ph + 2);
    return out;
}

// Applies `op` to every line of the net along `dir` and assembles the new surface.
template <class Op> BSplineSurface mapLines(const BSplineSurface& s, ParamDir dir, Op op) {
    const int nu = s.count(ParamDir::U), nv = s.count(ParamDir::V);
    const bool alongU = dir == ParamDir::U;
    const int lines = alongU ? nv : nu, length = alongU ? nu : nv;
    std::vector<Curve> results;
    results.reserve(lines);
    for (int l = 0; l < lines; ++l) {
        Curve c;
        c.degree = s.degree(dir);
        c.knots = s.knots(dir);
        for (int k = 0; k < length; ++k) {
            const int i = alongU ? k : l, j = alongU ? l : k;
            const double w = s.weight(i, j);
            c.points.emplace_back(s.point(i, j) * w, w);
        }
        results.push_back(op(std::move(c)));
    }
    SurfaceData d = s.data();
    const int di = index(dir);
    d.degree[di] = results.front().degree;
    d.knots[di] = results.front().knots;
    d.count[di] = results.front().count();
    const int newNu = d.count[0], newNv = d.count[1];
    d.points.assign(static_cast<size_t>(newNu) * newNv, glm::dvec3(0.0));
    if (s.isRational())
        d.weights.assign(d.points.size(), 1.0);
    for (int l = 0; l < lines; ++l)
        for (int k = 0; k < results[l].count(); ++k) {
            const int i = alongU ? k : l, j = alongU ? l : k;
            const glm::dvec4& h = results[l].points[k];
            const size_t idx = static_cast<size_t>(i) + static_cast<size_t>(j) * newNu;
            if (s.isRational()) {
                d.points[idx] = glm::dvec3(h) / h.w;
                d.weights[idx] = h.w;
            } else {
                d.points[idx] = glm::dvec3(h); // w stayed 1: no division, no rounding
            }
        }
    return BSplineSurface(std::move(d));
}

void requireInDomain(const BSplineSurface& s, ParamDir dir, double t) {
    const auto [lo, hi] = s.domain(dir);
    if (!(t >= lo && t <= hi))
        throw Error::refused(
            cat("knot ", t, " is outside the ", name(dir), " domain [", lo, ", ", hi, "]"));
}

} // namespace

BSplineSurface insertKnot(const BSplineSurface& s, ParamDir dir, double t, int times) {
    requireInDomain(s, dir, t);
    const int p = s.degree(dir);
    const int existing = multiplicity(s.knots(dir), t);
    if (times < 1)
        throw Error::refused("a knot must be inserted at least once");
    if (existing + times > p)
        throw Error::refused(cat("inserting ", t, " ", times, " time(s) along ", name(dir),
                              " would give multiplicity ", existing + times, ", above the degree ",
                              p));
    return mapLines(s, dir, [&](Curve c) {
        for (int i = 0; i < times; ++i)
            insertOnce(c, t);
        return c;
    });
}

BSplineSurface elevateDegree(const BSplineSurface& s, ParamDir dir) {
    if (s.degree(dir) >= kMaxDegree)
        throw Error::refused(cat("degree ", name(dir), " is already the maximum, ", kMaxDegree));
    const std::pair<double, double> domain = s.domain(dir);
    return mapLines(s, dir, [&](Curve c) {
        return elevateClamped(extract(std::move(c), domain.first, domain.second));
    });
}

BSplineSurface extractRegion(const BSplineSurface& s, double u0, double u1, double v0, double v1) {
    for (auto [dir, a, b] : {std::tuple{ParamDir::U, u0, u1}, std::tuple{ParamDir::V, v0, v1}}) {
        requireInDomain(s, dir, a);
        requireInDomain(s, dir, b);
        if (!(a < b))
            throw Error::refused(cat("the ", name(dir), " range [", a, ", ", b, "] is empty"));
    }
    const BSplineSurface alongU =
        mapLines(s, ParamDir::U, [&](Curve c) { return extract(std::move(c), u0, u1); });
    return mapLines(alongU, ParamDir::V, [&](Curve c) { return extract(std::move(c), v0, v1); });
}

BSplineSurface clamped(const BSplineSurface& s) {
    const auto [u0, u1] = s.domain(ParamDir::U);
    const auto [v0, v1] = s.domain(ParamDir::V);
    return extractRegion(s, u0, u1, v0, v1);
}

} // namespace core
