#pragma once
// Trim loops: which part of a patch's (u, v) domain is surface. A loop is a closed chain of
// NURBS curves in the parameter plane; a point is surface when an odd number of loops enclose
// it (even-odd over all loops), the domain's rectangle counting as a loop when none is an outer
// one (docs/s3d.md, "Trim loops").
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace core {

// A NURBS curve in a patch's parameter plane.
struct TrimCurve {
    int degree = 1;
    std::vector<double> knots;      // points.size() + degree + 1 non-decreasing values
    std::vector<glm::dvec2> points; // (u, v)
    std::vector<double> weights;    // empty: polynomial; else one per point, > 0
    bool operator==(const TrimCurve&) const = default;

    std::pair<double, double> domain() const;
    glm::dvec2 evaluate(double t) const;
    // The domain's ends and the distinct knots between them: the curve's polynomial pieces.
    std::vector<double> spanBreaks() const;
    // The same curve with end knots of multiplicity degree + 1 (Boehm insertion): writers whose
    // formats want clamped curves (STEP, IGES) take this.
    TrimCurve clamped() const;
    // The part over [t0, t1] (inside the domain, t0 < t1), clamped, same parametrisation.
    TrimCurve segment(double t0, double t1) const;
    glm::dvec2 start() const { return evaluate(domain().first); }
    glm::dvec2 end() const { return evaluate(domain().second); }
};

struct TrimLoop {
    enum class Kind { Outer = 0, Hole = 1 }; // the author's intent; the region rule ignores it
    Kind kind = Kind::Hole;
    std::vector<TrimCurve> curves;
    bool operator==(const TrimLoop&) const = default;
};

// The clamped uniform knot vector for `count` points of `degree` (the default of a 'Q' block
// without 'k').
std::vector<double> clampedUniformTrimKnots(int degree, int count);

// What is wrong with one curve on its own (degree, knot count and order, weights), or nullopt.
std::optional<std::string> trimCurveProblem(const TrimCurve& curve);

// What is wrong with a loop over the domain [u0, u1] x [v0, v1]: a gap between consecutive
// curves (or between the last and the first) above 1e-9 of the domain's diagonal, or a curve
// leaving the domain by more than that. `curve` names the curve at fault.
struct TrimLoopProblem {
    size_t curve;
    std::string message;
};
std::optional<TrimLoopProblem> trimLoopProblem(const TrimLoop& loop, double u0, double u1,
                                               double v0, double v1);

// The first problem of a patch's loops, curve by curve then loop by loop: `loop` and `curve`
// (when one curve is at fault) are 0-based; the message names neither.
struct TrimLoopsProblem {
    size_t loop;
    std::optional<size_t> curve;
    std::string message;
};
std::optional<TrimLoopsProblem> trimLoopsProblem(const std::vector<TrimLoop>& loops, double u0,
                                                 double u1, double v0, double v1);

// Loops the editor makes: the exact rational circle (four quadratic arcs) and an axis-aligned
// rectangle (a closed polyline), clockwise for holes, counter-clockwise for outer loops.
TrimCurve trimCircle(glm::dvec2 centre, double radius, bool clockwise);
TrimCurve trimRectangle(glm::dvec2 lo, glm::dvec2 hi, bool clockwise);
// The loop as a closed polygon (the last point joins the first): per knot span its start, then
// `chordsPerSpan` - 1 points at (s + shift) / chordsPerSpan of the span, s = 0, 1, ...
std::vector<glm::dvec2> trimLoopPolygon(const TrimLoop& loop, int chordsPerSpan,
                                        double shift = 1.0);
// The loop's signed area in (u, v) (positive: counter-clockwise), from 32 chords per span.
double trimLoopSignedArea(const TrimLoop& loop);

// Where trim loops cross themselves or each other: found on the curves sampled by 32 chords per
// knot span (consecutive chords of a loop share their joint and do not count), so a crossing is
// reported unless it is a tangency finer than the sampling. Loops that cross make the region
// rule's answer depend on the crossing's details: the reader warns, naming the loop's line.
struct TrimCrossing {
    size_t loopA, loopB; // equal: the loop crosses itself
    glm::dvec2 at;       // where: on both curves, to rounding (Newton from the chords' crossing)
};
std::optional<TrimCrossing> findTrimCrossing(const std::vector<TrimLoop>& loops);

// Point-in-region for one patch, built once: the loops cut into pieces monotone in v, indexed
// by v; a query counts the crossings of the ray from (u, v) towards +u. Exact for points away
// from the curves (the crossing is found on the curve itself, by bisection in its parameter),
// consistent on them (half-open v intervals: a chain's joint is counted once).
class TrimRegion {
public:
    TrimRegion() = default; // no loops: the whole domain
    TrimRegion(const std::vector<TrimLoop>& loops, double u0, double u1, double v0, double v1);
    bool trimmed() const { return m_trimmed; }
    bool contains(double u, double v) const;
    // Inside, or within `distance` (world units) of the region on the surface whose partials
    // at (u, v) are su and sv: probed in eight directions, so a point nearer than cos 22.5 deg
    // = 0.92 of it counts. What a hit on an edge two faces share needs: on the curve itself the
    // half-open rule may give it to neither face, and a CAD file's trims are only as close to
    // the true edge as its stated tolerance.
    bool containsWithin(double u, double v, const glm::dvec3& su, const glm::dvec3& sv,
                        double distance) const;
    // Whether no curve can cross the rectangle (its region membership is then that of any of
    // its points), from the curve pieces' bounding boxes.
    bool crossedBy(double u0, double u1, double v0, double v1) const;

private:
    struct Piece { // a rational Bezier arc, monotone in v
        std::vector<glm::dvec3> points; // (u w, v w, w)
        double uLo, uHi, vLo, vHi;
        bool rising; // v grows with the parameter
    };
    double crossingU(const Piece& piece, double v) const;
    bool m_trimmed = false;
    bool m_domainCounts = false; // no outer loop: the domain's rectangle is one
    std::vector<Piece> m_pieces;
    double m_u0 = 0, m_u1 = 1, m_v0 = 0, m_v1 = 1;
    std::vector<std::vector<int>> m_buckets; // pieces overlapping each band of v
    std::vector<glm::dvec4> m_boxes;         // (uLo, uHi, vLo, vHi) of every arc, level ones too
};

} // namespace core
