// The s3d reader's free-form blocks: tensor-product patches (T) with their trim loops, and
// curves in space (N).
#include "S3dParser.h"

#include <cmath>

namespace core::detail {

void S3dParser::patch(const Line& open) {
    requireAtLeast(open, 2);
    int degree[2];
    for (int d = 0; d < 2; ++d) {
        degree[d] = wholeNumber(open, 1 + d);
        if (degree[d] < kMinDegree || degree[d] > kMaxDegree)
            fail(open.number, cat("degree ", d == 0 ? 'u' : 'v', " is ", degree[d], ", expected ",
                                  kMinDegree, "..", kMaxDegree));
    }
    std::optional<int> stated[2];
    std::optional<std::vector<double>> knots[2];
    int knotLine[2] = {0, 0};
    std::vector<glm::dvec3> points;
    std::vector<double> weights;
    std::vector<TrimLoop> trims;
    std::vector<int> trimLines;
    size_t coordinates = 0; // 3 or 4, fixed by the first 'v'
    bool first = true;
    Line end;
    for (;;) {
        Line l = blockLine(open);
        const std::string_view c = l.tokens[0];
        if (c == "E") {
            end = l;
            break;
        }
        if (c == "c") {
            if (!first)
                fail(l.number, "'c' must come right after the 'T' header");
            requireAtLeast(l, 2);
            for (int d = 0; d < 2; ++d) {
                const int n = wholeNumber(l, 1 + d);
                if (auto problem = degreeProblem(degree[d], n, d == 0 ? ParamDir::U : ParamDir::V))
                    fail(l.number, *problem);
                stated[d] = n;
            }
            if (static_cast<size_t>(*stated[0]) * static_cast<size_t>(*stated[1]) >
                kMaxControlPoints)
                fail(l.number, cat("patch of ", *stated[0], " x ", *stated[1],
                                   " control points is above the limit of ", kMaxControlPoints));
        } else if (c == "k") {
            requireAtLeast(l, 1);
            const int d = wholeNumber(l, 1);
            if (d != 0 && d != 1)
                fail(l.number, cat("'k' direction is ", d, ", expected 0 (u) or 1 (v)"));
            const auto dir = static_cast<ParamDir>(d);
            if (knots[d])
                fail(l.number,
                     cat("second knot vector ", name(dir), " (first at line ", knotLine[d], ")"));
            if (l.tokens.size() - 2 > kMaxControlPoints + kMaxDegree + 1)
                fail(l.number, cat("knot vector ", name(dir), " has more values than the limit"));
            std::vector<double> k;
            for (size_t f = 2; f < l.tokens.size(); ++f)
                k.push_back(number(l, f));
            const int count = stated[d] ? *stated[d] : static_cast<int>(k.size()) - degree[d] - 1;
            if (!stated[d] && count < degree[d] + 1)
                fail(l.number, cat("knot vector ", name(dir), " has ", k.size(), " values: degree ",
                                   degree[d], " needs at least ", 2 * degree[d] + 2));
            if (auto error = validateKnotVector(k, degree[d], count, dir))
                fail(l.number, error->message);
            knots[d] = std::move(k);
            knotLine[d] = l.number;
        } else if (c == "U") {
            trims.push_back(trimLoop(l, open));
            trimLines.push_back(l.number);
            // The loop's curves were read up to its last 'p'; the next line is the block's.
        } else if (c == "Q" || c == "p") {
            fail(l.number, cat("'", c, "' outside a trim loop ('U kind n 0' first)"));
        } else if (c == "v") {
            if (!trims.empty())
                fail(l.number, "control point after a trim loop: the loops follow the control points");
            if (coordinates == 0) {
                coordinates = l.tokens.size() - 1;
                if (coordinates != 3 && coordinates != 4)
                    fail(l.number,
                         cat("'v' has ", coordinates, " field(s), expected x y z or x y z w"));
            } else if (l.tokens.size() - 1 != coordinates) {
                fail(l.number, cat("'v' has ", l.tokens.size() - 1,
                                   " field(s), but the first "
                                   "control point of this patch has ",
                                   coordinates));
            }
            if (points.size() == kMaxControlPoints)
                fail(l.number, cat("more than ", kMaxControlPoints, " control points"));
            points.push_back(vec3(l, 1));
            if (coordinates == 4) {
                const double w = number(l, 4);
                if (!(w > 0))
                    fail(l.number, cat("weight is ", w, ", must be > 0"));
                weights.push_back(w);
            }
        } else {
            unexpected(l, open);
        }
        first = false;
    }
    SurfaceData data;
    for (int d = 0; d < 2; ++d) {
        const auto dir = static_cast<ParamDir>(d);
        data.degree[d] = degree[d];
        if (knots[d]) {
            data.knots[d] = *knots[d];
            data.count[d] = static_cast<int>(knots[d]->size()) - degree[d] - 1;
        } else if (stated[d]) {
            data.count[d] = *stated[d];
            data.knots[d] = clampedUniformKnots(degree[d], *stated[d]);
        } else {
            fail(open.number, cat("patch has no knot vector ", name(dir), " ('k ", d,
                                  " ...') and no 'c nu nv 0' line to derive it from"));
        }
    }
    const size_t expected = static_cast<size_t>(data.count[0]) * data.count[1];
    if (points.size() != expected)
        fail(end.number, cat("patch (T at line ", open.number, ") has ", points.size(),
                             " control points, expected nu * nv = ", data.count[0], " * ",
                             data.count[1], " = ", expected));
    data.points = std::move(points);
    data.weights = std::move(weights);
    try {
        BSplineSurface surface(std::move(data));
        const auto [u0, u1] = surface.domain(ParamDir::U);
        const auto [v0, v1] = surface.domain(ParamDir::V);
        for (size_t i = 0; i < trims.size(); ++i)
            if (const auto problem = trimLoopProblem(trims[i], u0, u1, v0, v1))
                fail(trimLines[i], problem->message);
        const ObjectId id = m_result.scene.addPatch(std::move(surface), m_material,
                                                    std::exchange(m_pendingName, {}));
        m_result.scene.findPatch(id)->edgeTolerance = std::exchange(m_pendingEdgeTolerance, 0.0);
        if (!trims.empty()) {
            m_result.scene.findPatch(id)->trims = std::move(trims);
            if (const auto crossing = findTrimCrossing(m_result.scene.findPatch(id)->trims)) {
                const std::string where = cat(" near (", crossing->at.x, ", ", crossing->at.y,
                                              "): which side is surface there is not defined");
                warn(trimLines[crossing->loopB],
                     crossing->loopA == crossing->loopB
                         ? "trim loop crosses itself" + where
                         : cat("trim loop crosses the loop at line ", trimLines[crossing->loopA],
                               where));
            }
        }
    } catch (const Error& e) {
        if (e.line() > 0)
            throw;
        fail(open.number, e.message()); // every rule was checked above; a safety net
    }
}

TrimLoop S3dParser::trimLoop(const Line& header, const Line& open) {
    requireAtLeast(header, 2);
    const int kind = wholeNumber(header, 1);
    if (kind != 0 && kind != 1)
        fail(header.number, cat("trim loop kind is ", kind, ", expected 0 (outer) or 1 (hole)"));
    const int n = wholeNumber(header, 2);
    if (n < 1 || n > 100000)
        fail(header.number, cat("trim loop has ", n, " curves, expected 1..100000"));
    TrimLoop loop;
    loop.kind = kind == 0 ? TrimLoop::Kind::Outer : TrimLoop::Kind::Hole;
    for (int i = 0; i < n; ++i) {
        Line q = blockLine(open);
        if (q.tokens[0] != "Q")
            fail(q.number, cat("trim loop (U at line ", header.number, ") has ", i,
                               " curve(s), the header says ", n, "; expected 'Q d m 0'"));
        loop.curves.push_back(trimCurve(q, open));
    }
    return loop;
}

TrimCurve S3dParser::trimCurve(const Line& header, const Line& open) {
    requireAtLeast(header, 2);
    TrimCurve c;
    c.degree = wholeNumber(header, 1);
    const int m = wholeNumber(header, 2);
    if (c.degree < 1 || c.degree > 25)
        fail(header.number, cat("trim curve degree is ", c.degree, ", expected 1..25"));
    if (m < c.degree + 1 || m > int(kMaxControlPoints))
        fail(header.number, cat("trim curve has ", m, " control point(s); degree ", c.degree,
                                " needs ", c.degree + 1, "..", kMaxControlPoints));
    int coordinates = 0;
    while (int(c.points.size()) < m) {
        Line l = blockLine(open);
        const std::string_view command = l.tokens[0];
        if (command == "k" && c.points.empty() && c.knots.empty()) {
            requireAtLeast(l, 1);
            if (wholeNumber(l, 1) != 2)
                fail(l.number, "a trim curve's knot vector is 'k 2 ...'");
            for (size_t f = 2; f < l.tokens.size(); ++f)
                c.knots.push_back(number(l, f));
            if (c.knots.size() != size_t(m + c.degree + 1))
                fail(l.number, cat("trim curve knot vector has ", c.knots.size(),
                                   " values, expected m + d + 1 = ", m + c.degree + 1));
            continue;
        }
        if (command != "p")
            fail(l.number, cat("trim curve (Q at line ", header.number, ") has ", c.points.size(),
                               " of its ", m, " control points; expected 'p u v [w]'"));
        const int fields = int(l.tokens.size()) - 1;
        if (fields != 2 && fields != 3)
            fail(l.number, cat("'p' has ", fields, " field(s), expected u v or u v w"));
        if (coordinates == 0)
            coordinates = fields;
        else if (fields != coordinates)
            fail(l.number, cat("'p' has ", fields, " field(s), but the first point of this curve has ",
                               coordinates));
        c.points.push_back({number(l, 1), number(l, 2)});
        if (fields == 3) {
            const double w = number(l, 3);
            if (!(w > 0))
                fail(l.number, cat("weight is ", w, ", must be > 0"));
            c.weights.push_back(w);
        }
    }
    if (c.knots.empty())
        c.knots = clampedUniformTrimKnots(c.degree, m);
    if (const auto problem = trimCurveProblem(c))
        fail(header.number, *problem);
    return c;
}

void S3dParser::curve(const Line& open) {
    requireAtLeast(open, 2);
    CurveData data;
    data.degree = wholeNumber(open, 1);
    const int count = wholeNumber(open, 2);
    if (data.degree < kMinDegree || data.degree > kMaxDegree)
        fail(open.number, cat("curve degree is ", data.degree, ", expected ", kMinDegree, "..", kMaxDegree));
    if (count < data.degree + 1 || size_t(count) > kMaxControlPoints)
        fail(open.number, cat("curve of degree ", data.degree, " has ", count,
                              " control points; it needs ", data.degree + 1, "..", kMaxControlPoints));
    int knotLine = 0;
    size_t coordinates = 0;
    for (;;) {
        Line l = blockLine(open);
        const std::string_view c = l.tokens[0];
        if (c == "E")
            break;
        if (c == "k") {
            requireAtLeast(l, 1);
            if (wholeNumber(l, 1) != 0)
                fail(l.number, "a curve's knot vector is 'k 0 ...'");
            if (knotLine)
                fail(l.number, cat("second knot vector (first at line ", knotLine, ")"));
            for (size_t f = 2; f < l.tokens.size() && data.knots.size() <= size_t(count + data.degree + 1); ++f)
                data.knots.push_back(number(l, f));
            if (auto error = validateKnotVector(data.knots, data.degree, count, ParamDir::U))
                fail(l.number, curveMessage(error->message));
            knotLine = l.number;
        } else if (c == "v") {
            if (coordinates == 0)
                coordinates = l.tokens.size() - 1;
            if (l.tokens.size() - 1 != coordinates || (coordinates != 3 && coordinates != 4))
                fail(l.number, cat("'v' has ", l.tokens.size() - 1,
                                   " field(s), expected x y z or x y z w like the curve's first"));
            if (data.points.size() == size_t(count))
                fail(l.number, cat("more than the ", count, " control points the 'N' header says"));
            data.points.push_back(vec3(l, 1));
            if (coordinates == 4) {
                const double w = number(l, 4);
                if (!(w > 0))
                    fail(l.number, cat("weight is ", w, ", must be > 0"));
                data.weights.push_back(w);
            }
        } else {
            unexpected(l, open);
        }
    }
    if (data.points.size() != size_t(count))
        fail(open.number, cat("curve has ", data.points.size(), " control points, the header says ", count));
    if (data.knots.empty())
        data.knots = clampedUniformKnots(data.degree, count);
    if (auto problem = curveProblem(data))
        fail(open.number, *problem);
    m_pendingEdgeTolerance = 0; // a patch's only
    m_result.scene.addCurve(NurbsCurve(std::move(data)), std::exchange(m_pendingName, {}));
}

} // namespace core::detail
