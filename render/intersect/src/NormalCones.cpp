// Bounds on a Bezier piece's normals, from its net (declared in NormalCones.h).
//
// The fan is the cone's test made sharp. Seen in the plane tangent to the unit sphere at the
// cone's axis (each generator normal n at (n . e1, n . e2) / (n . axis), all in front of it),
// the generator normals are points, and every normal is a non-negative combination of them: in
// their convex hull. A direction d is off every tangent plane when d . r has one strict sign
// for every extreme ray r of that hull. The round cone holds the hull in a disc as wide as its
// farthest point, so a piece whose normals spread one way (the neck of a vase, a cylinder's
// strip) is told apart from rays the disc takes in.
#include "NormalCones.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace render {

namespace {

// Weights w(i, j) = a(i) b(j), as surfaces of revolution and extrusions have: then each row
// of the net is one rational curve with the same weights in every row.
bool separableWeights(int nu, int nv, const double* weights) {
    const double w00 = weights[0];
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const double product = weights[i] * weights[j * nu];
            if (std::abs(weights[i + j * nu] * w00 - product) > 1e-12 * product)
                return false;
        }
    return true;
}

// The generators of the piece's tangent directions: S_u is a non-negative combination of the
// u-differences of the net (consecutive ones for polynomial nets; for rational ones every
// P(k, l) - P(i, j) with k > i, or with separable weights every P(k, j) - P(i, j): a rational
// curve's derivative is a non-negative combination of its control points' forward
// differences, Floater 1992), likewise S_v.
void tangentGenerators(int nu, int nv, const glm::dvec3* points, const double* weights,
                       std::vector<glm::dvec3>& alongU, std::vector<glm::dvec3>& alongV) {
    auto point = [&](int i, int j) { return points[i + j * nu]; };
    alongU.clear();
    alongV.clear();
    auto add = [](std::vector<glm::dvec3>& out, const glm::dvec3& d) {
        const double length = glm::length(d);
        if (length > 0) // coincident points (collapsed edges) add nothing
            out.push_back(d / length);
    };
    if (!weights) {
        for (int j = 0; j < nv; ++j)
            for (int i = 0; i < nu; ++i) {
                if (i + 1 < nu)
                    add(alongU, point(i + 1, j) - point(i, j));
                if (j + 1 < nv)
                    add(alongV, point(i, j + 1) - point(i, j));
            }
    } else if (separableWeights(nu, nv, weights)) {
        for (int j = 0; j < nv; ++j)
            for (int i = 0; i < nu; ++i) {
                for (int k = i + 1; k < nu; ++k)
                    add(alongU, point(k, j) - point(i, j));
                for (int l = j + 1; l < nv; ++l)
                    add(alongV, point(i, l) - point(i, j));
            }
    } else {
        for (int j = 0; j < nv; ++j)
            for (int i = 0; i < nu; ++i)
                for (int l = 0; l < nv; ++l)
                    for (int k = 0; k < nu; ++k) {
                        if (k > i)
                            add(alongU, point(k, l) - point(i, j));
                        if (l > j)
                            add(alongV, point(k, l) - point(i, j));
                    }
    }
}

PatchPiece::NormalCone coneAbout(const std::vector<glm::dvec3>& normals) {
    PatchPiece::NormalCone cone;
    glm::dvec3 sum(0.0);
    for (const glm::dvec3& n : normals)
        sum += n;
    if (normals.empty() || !(glm::length(sum) > 0))
        return cone;
    const glm::dvec3 axis = glm::normalize(sum);
    double minCos = 1.0;
    for (const glm::dvec3& n : normals)
        minCos = std::min(minCos, glm::dot(n, axis));
    if (!(minCos > 0))
        return cone; // a cone of 90 degrees or more certifies nothing
    cone.axis = axis;
    // |d . axis| > sin(half-angle) keeps d . n away from 0 for every n in the cone; a small
    // margin covers rounding in the generators.
    cone.sine = std::sqrt(std::max(0.0, 1.0 - minCos * minCos)) + 1e-9;
    return cone;
}

struct Point2 {
    double x, y;
};
double turn(const Point2& o, const Point2& a, const Point2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain: the convex hull's vertices, counter-clockwise, no collinear ones.
std::vector<Point2> convexHull(std::vector<Point2> points) {
    std::sort(points.begin(), points.end(), [](const Point2& a, const Point2& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    if (points.size() < 3)
        return points;
    std::vector<Point2> hull(2 * points.size());
    size_t k = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        while (k >= 2 && turn(hull[k - 2], hull[k - 1], points[i]) <= 0)
            --k;
        hull[k++] = points[i];
    }
    for (size_t i = points.size() - 1, lower = k + 1; i > 0; --i) {
        while (k >= lower && turn(hull[k - 2], hull[k - 1], points[i - 1]) <= 0)
            --k;
        hull[k++] = points[i - 1];
    }
    hull.resize(k - 1); // the last point is the first again
    return hull;
}

// The octagon of support lines at every 45 degrees round the points: it holds them, and its
// corners (consecutive lines' crossings) are its only vertices, since every line touches the
// points' hull.
std::vector<Point2> supportOctagon(const std::vector<Point2>& points) {
    constexpr int kSides = 8;
    double cosines[kSides], sines[kSides], reach[kSides];
    for (int k = 0; k < kSides; ++k) {
        const double angle = k * (2 * M_PI / kSides);
        cosines[k] = std::cos(angle);
        sines[k] = std::sin(angle);
        reach[k] = -INFINITY;
        for (const Point2& p : points)
            reach[k] = std::max(reach[k], cosines[k] * p.x + sines[k] * p.y);
    }
    std::vector<Point2> corners;
    for (int k = 0; k < kSides; ++k) {
        const int n = (k + 1) % kSides;
        // cos_k x + sin_k y = reach_k and cos_n x + sin_n y = reach_n (Cramer).
        const double det = cosines[k] * sines[n] - sines[k] * cosines[n];
        corners.push_back({(reach[k] * sines[n] - sines[k] * reach[n]) / det,
                           (cosines[k] * reach[n] - reach[k] * cosines[n]) / det});
    }
    return corners;
}

// The cone's margin: rounding in the generators cannot turn a sign.
constexpr double kFanMargin = 1e-9;

} // namespace

void PatchPiece::NormalFan::add(const glm::dvec3& ray) {
    for (int k = count; k < kRays; ++k) { // its own slot and, until the next, those after
        x[k] = ray.x;
        y[k] = ray.y;
        z[k] = ray.z;
    }
    ++count;
}

// Every ray's product at once, then the extremes (no early exit: the loops vectorise).
bool PatchPiece::NormalFan::keepsOff(const glm::dvec3& d) const {
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < kRays; ++k) {
        const double along = d.x * x[k] + d.y * y[k] + d.z * z[k];
        lo = std::min(lo, along);
        hi = std::max(hi, along);
    }
    return count > 0 && (lo > kFanMargin || hi < -kFanMargin);
}

bool PatchPiece::NormalFan::keepsOnOneSide(const glm::dvec3& d, const glm::dvec3& side) const {
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < kRays; ++k) {
        const double along = d.x * x[k] + d.y * y[k] + d.z * z[k];
        const double across = side.x * x[k] + side.y * y[k] + side.z * z[k];
        lo = std::min(lo, std::min(along, across));
        hi = std::max(hi, std::max(along, across));
    }
    return count > 0 && (lo > kFanMargin || hi < -kFanMargin);
}

bool generatorNormals(int nu, int nv, const glm::dvec3* points, const double* weights,
                      std::vector<glm::dvec3>& normals) {
    thread_local std::vector<glm::dvec3> alongU, alongV; // no allocation per call
    tangentGenerators(nu, nv, points, weights, alongU, alongV);
    normals.clear();
    for (const auto& a : alongU)
        for (const auto& b : alongV) {
            const glm::dvec3 c = glm::cross(a, b);
            const double length = glm::length(c);
            if (!(length > 0))
                return false; // parallel generators: no bound
            normals.push_back(c / length);
        }
    return !alongU.empty() && !alongV.empty();
}

PatchPiece::NormalCone normalConeOf(int nu, int nv, const glm::dvec3* points,
                                    const double* weights) {
    thread_local std::vector<glm::dvec3> normals; // no allocation per call
    if (!generatorNormals(nu, nv, points, weights, normals))
        return {};
    return coneAbout(normals);
}

PatchPiece::NormalFan normalFanOf(int nu, int nv, const glm::dvec3* points, const double* weights) {
    PatchPiece::NormalFan fan;
    thread_local std::vector<glm::dvec3> normals; // no allocation per call
    if (!generatorNormals(nu, nv, points, weights, normals))
        return fan;
    const PatchPiece::NormalCone cone = coneAbout(normals);
    if (!(cone.sine < 1))
        return fan; // some normal at 90 degrees or more from the axis: no plane sees them all
    const glm::dvec3 axis = cone.axis;
    const glm::dvec3 helper = std::abs(axis.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 e1 = glm::normalize(glm::cross(axis, helper)), e2 = glm::cross(axis, e1);
    std::vector<Point2> seen;
    seen.reserve(normals.size());
    for (const glm::dvec3& n : normals) {
        const double along = glm::dot(n, axis); // > 0: the cone is narrower than 90 degrees
        seen.push_back({glm::dot(n, e1) / along, glm::dot(n, e2) / along});
    }
    std::vector<Point2> corners = convexHull(seen);
    if (corners.size() > size_t(PatchPiece::NormalFan::kRays))
        corners = supportOctagon(seen);
    for (const Point2& c : corners)
        fan.add(glm::normalize(axis + c.x * e1 + c.y * e2));
    return fan;
}

} // namespace render
