#include "patchwork/core/BSplineSurface.h"

#include "patchwork/core/Text.h"
#include <cmath>

namespace core {

std::optional<SurfaceError> validateKnotVector(const std::vector<double>& k, int p, int n,
                                               ParamDir dir) {
    const char axis = name(dir);
    const size_t expected = static_cast<size_t>(n + p + 1);
    if (k.size() != expected)
        return SurfaceError{SurfaceErrorCode::KnotCount,
                            cat("knot vector ", axis, " has ", k.size(), " values, expected n",
                                axis, " + d", axis, " + 1 = ", n, " + ", p, " + 1 = ", expected)};
    for (size_t j = 0; j < k.size(); ++j)
        if (!std::isfinite(k[j]))
            return SurfaceError{SurfaceErrorCode::NonFinite,
                                cat("knot ", j, " of vector ", axis, " is not finite")};
    for (size_t j = 1; j < k.size(); ++j)
        if (k[j] < k[j - 1])
            return SurfaceError{SurfaceErrorCode::DecreasingKnots,
                                cat("knot vector ", axis, " decreases at index ", j, " (", k[j],
                                    " after ", k[j - 1], ")")};
    const auto runs = knotRuns(k);
    for (size_t r = 0; r < runs.size(); ++r) {
        const bool atEnd = r == 0 || r + 1 == runs.size();
        const int allowed = atEnd ? p + 1 : p;
        if (runs[r].multiplicity > allowed)
            return SurfaceError{SurfaceErrorCode::KnotMultiplicity,
                                cat("knot ", runs[r].value, " of vector ", axis,
                                    " has multiplicity ", runs[r].multiplicity, ", at most ",
                                    allowed, " allowed for ", atEnd ? "an end" : "an interior",
                                    " knot of degree ", p)};
    }
    if (!(k[p] < k[n]))
        return SurfaceError{SurfaceErrorCode::EmptyDomain,
                            cat("the ", axis, " domain [", k[p], ", ", k[n], "] is empty")};
    return std::nullopt;
}

std::optional<std::string> degreeProblem(int degree, int count, ParamDir dir) {
    if (count >= degree + 1)
        return std::nullopt;
    return cat(count, " control points along ", name(dir), " cannot carry degree ", degree,
               " (needs at least ", degree + 1, ")");
}

std::optional<SurfaceError> validate(const SurfaceData& d) {
    for (ParamDir dir : {ParamDir::U, ParamDir::V}) {
        const int i = index(dir);
        if (d.degree[i] < kMinDegree || d.degree[i] > kMaxDegree)
            return SurfaceError{SurfaceErrorCode::DegreeOutOfRange,
                                cat("degree ", name(dir), " = ", d.degree[i], " is out of range ",
                                    kMinDegree, "..", kMaxDegree)};
        if (auto problem = degreeProblem(d.degree[i], d.count[i], dir))
            return SurfaceError{SurfaceErrorCode::TooFewControlPoints, std::move(*problem)};
    }
    const size_t expected = static_cast<size_t>(d.count[0]) * static_cast<size_t>(d.count[1]);
    if (d.points.size() != expected)
        return SurfaceError{SurfaceErrorCode::ControlPointCount,
                            cat(d.points.size(), " control points, expected nu * nv = ", d.count[0],
                                " * ", d.count[1], " = ", expected)};
    for (ParamDir dir : {ParamDir::U, ParamDir::V})
        if (auto error = validateKnotVector(d.knots[index(dir)], d.degree[index(dir)],
                                            d.count[index(dir)], dir))
            return error;
    for (size_t j = 0; j < d.points.size(); ++j) {
        const auto& p = d.points[j];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return SurfaceError{SurfaceErrorCode::NonFinite,
                                cat("control point ", j, " is not finite")};
    }
    if (!d.weights.empty()) {
        if (d.weights.size() != d.points.size())
            return SurfaceError{
                SurfaceErrorCode::WeightCount,
                cat(d.weights.size(), " weights for ", d.points.size(), " control points")};
        for (size_t j = 0; j < d.weights.size(); ++j) {
            if (!std::isfinite(d.weights[j]))
                return SurfaceError{SurfaceErrorCode::NonFinite,
                                    cat("weight of control point ", j, " is not finite")};
            if (!(d.weights[j] > 0))
                return SurfaceError{
                    SurfaceErrorCode::NonPositiveWeight,
                    cat("weight of control point ", j, " is ", d.weights[j], ", must be > 0")};
        }
    }
    return std::nullopt;
}

namespace {
SurfaceData defaultPatch() {
    SurfaceData d;
    d.knots[0] = clampedUniformKnots(3, 4);
    d.knots[1] = clampedUniformKnots(3, 4);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            d.points.push_back({i / 3.0, j / 3.0, 0.0});
    return d;
}
} // namespace

BSplineSurface::BSplineSurface() : m_data(defaultPatch()) {
    computeKnotReciprocals();
}

BSplineSurface::BSplineSurface(SurfaceData data) : m_data(std::move(data)) {
    if (auto error = validate(m_data))
        throw error->error();
    computeKnotReciprocals();
}

void BSplineSurface::computeKnotReciprocals() {
    for (int d = 0; d < 2; ++d) {
        const auto& k = m_data.knots[d];
        const size_t m = k.size();
        auto& r = m_knotReciprocals[d];
        r.assign(static_cast<size_t>(m_data.degree[d]) * m, 0.0);
        for (int L = 1; L <= m_data.degree[d]; ++L)
            for (size_t i = 0; i + L < m; ++i) {
                const double diff = k[i + L] - k[i];
                r[(L - 1) * m + i] = diff > 0 ? 1.0 / diff : 0.0;
            }
    }
}

std::pair<double, double> BSplineSurface::domain(ParamDir dir) const {
    const auto& k = knots(dir);
    return {k[degree(dir)], k[count(dir)]};
}

void BSplineSurface::setPoint(int i, int j, const glm::dvec3& p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw Error::badInput(cat("control point (", i, ", ", j, ") must be finite"));
    m_data.points[pointIndex(i, j)] = p;
}

void BSplineSurface::setWeight(int i, int j, double w) {
    if (!std::isfinite(w) || !(w > 0))
        throw Error::badInput(
            cat("weight of control point (", i, ", ", j, ") is ", w, ", must be > 0"));
    if (!isRational()) {
        if (w == 1.0)
            return;
        m_data.weights.assign(m_data.points.size(), 1.0);
    }
    m_data.weights[pointIndex(i, j)] = w;
}

bool BSplineSurface::operator==(const BSplineSurface& o) const {
    for (int i = 0; i < 2; ++i)
        if (m_data.degree[i] != o.m_data.degree[i] || m_data.count[i] != o.m_data.count[i] ||
            m_data.knots[i] != o.m_data.knots[i])
            return false;
    return m_data.points == o.m_data.points &&
           m_data.weights == o.m_data.weights; // reciprocals follow
}

} // namespace core
