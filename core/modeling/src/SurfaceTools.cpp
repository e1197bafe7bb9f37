#include "patchwork/modeling/SurfaceTools.h"

#include "patchwork/core/KnotVector.h"
#include "patchwork/core/Text.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace modeling {

std::vector<core::NurbsCurve> makeCompatible(const std::vector<core::NurbsCurve>& curves) {
    std::vector<core::NurbsCurve> out;
    int degree = 1;
    for (const core::NurbsCurve& c : curves) {
        out.push_back(core::clamped(core::reparametrized(c, 0.0, 1.0)));
        degree = std::max(degree, c.degree());
    }
    for (core::NurbsCurve& c : out)
        while (c.degree() < degree)
            c = core::elevateDegree(c);
    std::map<double, int> wanted; // interior knot -> the highest multiplicity among the curves
    for (const core::NurbsCurve& c : out)
        for (const core::KnotRun& run : core::knotRuns(c.knots()))
            if (run.value > 0 && run.value < 1)
                wanted[run.value] = std::max(wanted[run.value], run.multiplicity);
    for (core::NurbsCurve& c : out)
        for (const auto& [value, count] : wanted)
            if (const int have = core::multiplicity(c.knots(), value); have < count)
                c = core::insertKnot(c, value, count - have);
    return out;
}

core::BSplineSurface extrude(const core::NurbsCurve& curve, glm::dvec3 direction) {
    if (!(glm::length(direction) > 0))
        throw core::Error::refused("the extrusion has no direction");
    core::SurfaceData d;
    const size_t n = curve.points().size();
    d.degree[0] = curve.degree();
    d.degree[1] = 1;
    d.count[0] = int(n);
    d.count[1] = 2;
    d.knots[0] = curve.knots();
    d.knots[1] = {0, 0, 1, 1};
    for (const glm::dvec3 offset : {glm::dvec3(0), direction})
        for (size_t i = 0; i < n; ++i) {
            d.points.push_back(curve.points()[i] + offset);
            if (curve.isRational())
                d.weights.push_back(curve.weight(i));
        }
    return core::BSplineSurface(std::move(d));
}

core::BSplineSurface ruled(const core::NurbsCurve& a, const core::NurbsCurve& b) {
    return loft({a, b}, 1).surface;
}

namespace {

// Solves A X = B (A: k x k, row-major; B: k right-hand sides of 4 values) by Gaussian
// elimination with partial pivoting; the collocation matrix of distinct parameters is regular.
std::vector<glm::dvec4> solve(std::vector<double> a, std::vector<glm::dvec4> b) {
    const size_t k = b.size();
    for (size_t col = 0; col < k; ++col) {
        size_t pivot = col;
        for (size_t r = col + 1; r < k; ++r)
            if (std::abs(a[r * k + col]) > std::abs(a[pivot * k + col]))
                pivot = r;
        if (a[pivot * k + col] == 0)
            throw core::Error::refused("the sections cannot be interpolated (singular system)");
        for (size_t c = 0; c < k; ++c)
            std::swap(a[col * k + c], a[pivot * k + c]);
        std::swap(b[col], b[pivot]);
        for (size_t r = col + 1; r < k; ++r) {
            const double f = a[r * k + col] / a[col * k + col];
            for (size_t c = col; c < k; ++c)
                a[r * k + c] -= f * a[col * k + c];
            b[r] -= f * b[col];
        }
    }
    for (size_t r = k; r-- > 0;) {
        for (size_t c = r + 1; c < k; ++c)
            b[r] -= a[r * k + c] * b[c];
        b[r] /= a[r * k + r];
    }
    return b;
}

} // namespace

Loft loft(const std::vector<core::NurbsCurve>& sections, int degreeV) {
    if (sections.size() < 2)
        throw core::Error::refused("a loft needs at least two section curves");
    const std::vector<core::NurbsCurve> c = makeCompatible(sections);
    const size_t k = c.size(), n = c.front().points().size();
    const int q = std::clamp(degreeV, 1, int(k) - 1);
    // Parameters: the mean distance between corresponding control points, accumulated.
    std::vector<double> v(k, 0.0);
    for (size_t s = 1; s < k; ++s) {
        double step = 0;
        for (size_t i = 0; i < n; ++i)
            step += glm::length(c[s].points()[i] - c[s - 1].points()[i]) / double(n);
        if (!(step > 0))
            throw core::Error::refused(core::cat("sections ", s, " and ", s + 1, " coincide"));
        v[s] = v[s - 1] + step;
    }
    for (double& t : v)
        t /= v.back();
    v.back() = 1.0;
    // Knots by averaging (Piegl & Tiller 9.8): each interior knot the mean of q parameters.
    std::vector<double> knots(size_t(q) + 1, 0.0);
    for (size_t j = 1; j + size_t(q) < k; ++j) {
        double sum = 0;
        for (size_t i = j; i < j + size_t(q); ++i)
            sum += v[i];
        knots.push_back(sum / q);
    }
    knots.insert(knots.end(), size_t(q) + 1, 1.0);
    std::vector<double> collocation;
    for (double t : v) {
        const std::vector<double> row = core::basisValues(knots, q, int(k), t);
        collocation.insert(collocation.end(), row.begin(), row.end());
    }
    const bool rational = std::any_of(c.begin(), c.end(), [](const auto& s) { return s.isRational(); });
    core::SurfaceData d;
    d.degree[0] = c.front().degree();
    d.degree[1] = q;
    d.count[0] = int(n);
    d.count[1] = int(k);
    d.knots[0] = c.front().knots();
    d.knots[1] = knots;
    d.points.resize(n * k);
    if (rational)
        d.weights.resize(n * k);
    for (size_t i = 0; i < n; ++i) { // each column of the net interpolates its section points
        std::vector<glm::dvec4> h;
        for (size_t s = 0; s < k; ++s) {
            const double w = c[s].weight(i);
            h.push_back({c[s].points()[i] * w, w});
        }
        const std::vector<glm::dvec4> x = solve(collocation, h);
        for (size_t j = 0; j < k; ++j) {
            if (!(x[j].w > 0))
                throw core::Error::refused("interpolating these rational sections makes a weight "
                                           "non-positive; make their weights alike");
            d.points[i + j * n] = glm::dvec3(x[j]) / x[j].w;
            if (rational)
                d.weights[i + j * n] = x[j].w;
        }
    }
    return {core::BSplineSurface(std::move(d)), v};
}

} // namespace modeling
