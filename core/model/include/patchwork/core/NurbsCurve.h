#pragma once
// A NURBS curve in space (s3d `N` blocks): the input of the surface tools (extrude, revolve,
// ruled, loft, Coons), edited like patches. Same rules as a patch's direction: degree 1..25,
// m >= degree + 1 points, m + degree + 1 non-decreasing knots, weights > 0 or none.
#include "patchwork/core/Error.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace core {

struct CurveData {
    int degree = 3;
    std::vector<double> knots;
    std::vector<glm::dvec3> points;
    std::vector<double> weights; // empty: polynomial curve
    bool operator==(const CurveData&) const = default;
};

// A knot-vector message of a surface direction ("knot vector u ...") worded for a curve.
std::string curveMessage(std::string surfaceMessage);

// What is wrong with the data (a sentence for the user), or nullopt.
std::optional<std::string> curveProblem(const CurveData& data);

class NurbsCurve {
public:
    explicit NurbsCurve(CurveData data); // throws core::Error (BadInput) naming the rule

    int degree() const { return m_data.degree; }
    const std::vector<double>& knots() const { return m_data.knots; }
    const std::vector<glm::dvec3>& points() const { return m_data.points; }
    const std::vector<double>& weights() const { return m_data.weights; }
    bool isRational() const { return !m_data.weights.empty(); }
    double weight(size_t i) const { return isRational() ? m_data.weights[i] : 1.0; }
    const CurveData& data() const { return m_data; }
    std::pair<double, double> domain() const;
    glm::dvec3 evaluate(double t) const;
    bool operator==(const NurbsCurve&) const = default;

private:
    CurveData m_data;
};

// Exact edits, as for patches (the curve keeps its shape and parametrisation); refused with
// the reason (core::Error of kind Refused) where impossible.
NurbsCurve insertKnot(const NurbsCurve& curve, double t, int times = 1);
NurbsCurve elevateDegree(const NurbsCurve& curve); // clamps first
NurbsCurve clamped(const NurbsCurve& curve);
// The part over [a, b] (inside the domain, a < b), clamped, same parametrisation.
NurbsCurve segment(const NurbsCurve& curve, double a, double b);
// The same shape over [a, b] (an affine change of parameter: knots mapped, points kept).
NurbsCurve reparametrized(const NurbsCurve& curve, double a, double b);
// The same shape run backwards over the same domain.
NurbsCurve reversed(const NurbsCurve& curve);

} // namespace core
