#pragma once
// A tensor-product B-spline (optionally rational) surface patch. Always valid: the constructor
// checks every invariant and throws core::Error, so evaluators and edits never re-check.
#include "patchwork/core/Error.h"
#include "patchwork/core/KnotVector.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace core {

// Each way a surface's data can be wrong, so callers (reader, editor) can react specifically.
enum class SurfaceErrorCode {
    DegreeOutOfRange,
    TooFewControlPoints, // fewer than degree + 1 along a direction
    ControlPointCount,   // points.size() != nu * nv
    KnotCount,           // knots.size() != n + degree + 1
    DecreasingKnots,
    KnotMultiplicity, // interior above degree, end above degree + 1
    EmptyDomain,      // knots[degree] == knots[n]
    WeightCount,      // weights given but not one per point
    NonPositiveWeight,
    NonFinite,
};

// What validate() found: which rule, in words for the user, and as the one Error type.
struct SurfaceError {
    SurfaceErrorCode code;
    std::string message; // complete sentence for a user, e.g. "knot vector u decreases at ..."
    Error error() const { return Error::badInput(message); }
};

// Why `count` control points cannot carry `degree` along `dir`, or nullopt when they can.
std::optional<std::string> degreeProblem(int degree, int count, ParamDir dir);

// Everything a surface is made of, in plain form; points are u-fastest (index i + j * nu).
struct SurfaceData {
    int degree[2] = {3, 3};
    int count[2] = {4, 4};
    std::vector<double> knots[2];
    std::vector<glm::dvec3> points;
    std::vector<double> weights; // empty: polynomial surface
};

// Checks a SurfaceData against every rule of s3d.md; nullopt when it is valid.
std::optional<SurfaceError> validate(const SurfaceData& data);

// The knot-vector rules alone (count, finite, non-decreasing, multiplicities, non-empty domain).
std::optional<SurfaceError> validateKnotVector(const std::vector<double>& knots, int degree,
                                               int count, ParamDir dir);

class BSplineSurface {
public:
    BSplineSurface(); // a flat bicubic Bezier patch on [0,1]^2, so default objects are usable
    explicit BSplineSurface(SurfaceData data); // throws core::Error

    int degree(ParamDir dir) const { return m_data.degree[index(dir)]; }
    int count(ParamDir dir) const { return m_data.count[index(dir)]; }
    const std::vector<double>& knots(ParamDir dir) const { return m_data.knots[index(dir)]; }
    std::pair<double, double> domain(ParamDir dir) const;

    bool isRational() const { return !m_data.weights.empty(); }
    int pointIndex(int i, int j) const { return i + j * count(ParamDir::U); }
    const glm::dvec3& point(int i, int j) const { return m_data.points[pointIndex(i, j)]; }
    double weight(int i, int j) const {
        return isRational() ? m_data.weights[pointIndex(i, j)] : 1.0;
    }
    const std::vector<glm::dvec3>& points() const { return m_data.points; }
    const std::vector<double>& weights() const { return m_data.weights; }
    const SurfaceData& data() const { return m_data; }

    // 1 / (knots[i + L] - knots[i]) at [(L - 1) * knots.size() + i] for L = 1..degree (0 where
    // the difference is 0): the de Boor weights' denominators, computed once per knot vector.
    const std::vector<double>& knotReciprocals(ParamDir dir) const {
        return m_knotReciprocals[index(dir)];
    }

    // Moving a control point cannot break validity except by a non-finite coordinate.
    void setPoint(int i, int j, const glm::dvec3& p); // throws core::Error if not finite
    void setWeight(int i, int j, double w);           // throws core::Error if w <= 0

    bool operator==(const BSplineSurface& other) const;

private:
    void computeKnotReciprocals();

    SurfaceData m_data;
    std::vector<double> m_knotReciprocals[2]; // derived from the knots, which never change
};

} // namespace core
