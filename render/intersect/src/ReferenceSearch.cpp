#include "ReferenceSearch.h"

#include "patchwork/core/BezierPatch.h"
#include "patchwork/core/Evaluator.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <queue>

namespace render::reference {

namespace {

constexpr int kMaxDepth = 200; // halvings per lineage: past double's resolution of [0, 1]

// An orthonormal frame of the ray: across it (a, b) and along it (c), from its origin.
struct RayFrame {
    glm::dvec3 origin, a, b, c;
    double speed; // |direction|: frame depth = ray t * speed
    explicit RayFrame(const core::Ray& ray) : origin(ray.origin) {
        speed = glm::length(ray.direction);
        c = ray.direction / speed;
        // The world axis least along the ray, to build the cross axes from.
        const glm::dvec3 m = glm::abs(c);
        const glm::dvec3 axis = m.x <= m.y && m.x <= m.z ? glm::dvec3(1, 0, 0)
                                : m.y <= m.z             ? glm::dvec3(0, 1, 0)
                                                         : glm::dvec3(0, 0, 1);
        a = glm::normalize(glm::cross(c, axis));
        b = glm::cross(c, a);
    }
    glm::dvec4 toFrame(const glm::dvec4& h) const { // homogeneous in, homogeneous out
        const glm::dvec3 p = glm::dvec3(h) / h.w - origin;
        return glm::dvec4(glm::dot(a, p), glm::dot(b, p), glm::dot(c, p), 1.0) * h.w;
    }
};

// The box of a net's points in the frame: x and y across the ray, z along it.
struct Span {
    glm::dvec3 lo{INFINITY}, hi{-INFINITY};
};
Span spanOf(const glm::dvec4* net, int count) {
    Span s;
    for (int k = 0; k < count; ++k) {
        const glm::dvec3 p = glm::dvec3(net[k]) / net[k].w;
        s.lo = glm::min(s.lo, p);
        s.hi = glm::max(s.hi, p);
    }
    return s;
}

struct Cell {
    size_t piece, offset; // the net at arena[offset]
    int depth;
    double s0, s1, r0, r1; // its part of the piece, in [0, 1]^2
    double nearest, farthest; // the depths its net allows
    bool small;               // smaller than the tolerance in all three: a root to stop on
    bool operator<(const Cell& o) const { return nearest > o.nearest; } // a min-heap
};

// Which way to halve: across the net's longer side (in the frame).
bool halveAlongU(const glm::dvec4* net, int du, int dv) {
    double u = 0, v = 0;
    const int nu = du + 1;
    for (int j = 0; j <= dv; ++j)
        for (int i = 0; i <= du; ++i) {
            const glm::dvec3 p = glm::dvec3(net[i + j * nu]) / net[i + j * nu].w;
            if (i < du)
                u = std::max(u, glm::length(glm::dvec3(net[i + 1 + j * nu]) / net[i + 1 + j * nu].w - p));
            if (j < dv)
                v = std::max(v, glm::length(glm::dvec3(net[i + (j + 1) * nu]) / net[i + (j + 1) * nu].w - p));
        }
    return u >= v;
}

// Newton for the point of the surface on the ray's axis, from (u, v); kept only while it stays
// within the cell's parameter box grown by its own size. The cell is within the tolerance of
// the root; this pins the depth, which spreads along the ray at grazing angles.
std::optional<glm::dvec3> pinned(const core::BSplineSurface& surface, const RayFrame& f, double u,
                                 double v, double uLo, double uHi, double vLo, double vHi,
                                 double tolerance) {
    const double gu = uHi - uLo, gv = vHi - vLo;
    for (int k = 0; k < 16; ++k) {
        const core::SurfacePoint p = core::evaluateDeBoor(surface, u, v);
        const glm::dvec3 q = p.position - f.origin;
        const double x = glm::dot(f.a, q), y = glm::dot(f.b, q);
        if (std::sqrt(x * x + y * y) < 1e-3 * tolerance)
            return glm::dvec3(u, v, glm::dot(f.c, q));
        const double xu = glm::dot(f.a, p.du), xv = glm::dot(f.a, p.dv);
        const double yu = glm::dot(f.b, p.du), yv = glm::dot(f.b, p.dv);
        const double det = xu * yv - xv * yu;
        if (!(std::abs(det) > 0))
            return std::nullopt;
        u -= (yv * x - xv * y) / det;
        v -= (xu * y - yu * x) / det;
        if (u < uLo - gu || u > uHi + gu || v < vLo - gv || v > vHi + gv)
            return std::nullopt;
    }
    return std::nullopt;
}

} // namespace

std::vector<Piece> piecesOf(const core::BSplineSurface& surface, int patch) {
    std::vector<Piece> out;
    for (const core::BezierPatch& b : core::bezierPatches(surface)) {
        Piece p{patch, b.du, b.dv, b.u0, b.u1, b.v0, b.v1, {}, {}, &surface};
        for (size_t k = 0; k < b.points.size(); ++k) {
            const double w = b.weights.empty() ? 1.0 : b.weights[k];
            p.net.push_back(glm::dvec4(b.points[k] * w, w));
            p.bounds.add(b.points[k]);
        }
        out.push_back(std::move(p));
    }
    return out;
}

std::optional<Root> nearestRoot(const std::vector<const Piece*>& pieces, const core::Ray& ray,
                                double tMin, double tMax, double tolerance, size_t* boxes) {
    const RayFrame frame(ray);
    const double near = tMin * frame.speed, far = tMax * frame.speed; // frame depths
    thread_local std::vector<glm::dvec4> arena;
    arena.clear();
    std::priority_queue<Cell> cells;
    // A cell stays when its net's box meets the ray's axis within (near, far); the box is
    // measured once, here.
    auto consider = [&](Cell cell, int count) {
        const Span s = spanOf(arena.data() + cell.offset, count);
        if (s.lo.x > 0 || s.hi.x < 0 || s.lo.y > 0 || s.hi.y < 0 || s.hi.z <= near || s.lo.z >= far)
            return;
        const glm::dvec3 size = s.hi - s.lo;
        cell.nearest = s.lo.z;
        cell.farthest = s.hi.z;
        cell.small = size.x < tolerance && size.y < tolerance && size.z < tolerance;
        cells.push(cell);
    };
    for (size_t n = 0; n < pieces.size(); ++n) {
        const size_t offset = arena.size();
        for (const glm::dvec4& h : pieces[n]->net)
            arena.push_back(frame.toFrame(h));
        consider(Cell{n, offset, 0, 0, 1, 0, 1, 0, 0, false}, int(pieces[n]->net.size()));
    }
    std::vector<glm::dvec4> parent;
    while (!cells.empty()) {
        const Cell cell = cells.top();
        cells.pop();
        if (boxes)
            ++*boxes;
        const Piece& piece = *pieces[cell.piece];
        const int count = (piece.du + 1) * (piece.dv + 1);
        if (cell.small || cell.depth >= kMaxDepth) {
            // Every cell left starts deeper: this one holds the nearest root.
            const auto u = [&](double x) { return piece.u0 + x * (piece.u1 - piece.u0); };
            const auto v = [&](double x) { return piece.v0 + x * (piece.v1 - piece.v0); };
            Root root{cell.piece, 0.5 * (cell.nearest + cell.farthest) / frame.speed,
                      u(0.5 * (cell.s0 + cell.s1)), v(0.5 * (cell.r0 + cell.r1)), cell.small};
            if (const auto exact = pinned(*piece.surface, frame, root.u, root.v, u(cell.s0), u(cell.s1),
                                          v(cell.r0), v(cell.r1), tolerance);
                exact && exact->z > near && exact->z < far) {
                root.u = exact->x;
                root.v = exact->y;
                root.t = exact->z / frame.speed;
            }
            return root;
        }
        const bool alongU = halveAlongU(arena.data() + cell.offset, piece.du, piece.dv);
        parent.assign(arena.begin() + std::ptrdiff_t(cell.offset),
                      arena.begin() + std::ptrdiff_t(cell.offset) + count);
        const size_t lower = arena.size(), upper = lower + size_t(count);
        arena.resize(arena.size() + 2 * size_t(count));
        core::splitBezier(parent.data(), piece.du, piece.dv, alongU, 0.5, arena.data() + lower,
                          arena.data() + upper);
        Cell a = cell, b = cell;
        a.depth = b.depth = cell.depth + 1;
        a.offset = lower;
        b.offset = upper;
        if (alongU)
            a.s1 = b.s0 = 0.5 * (cell.s0 + cell.s1);
        else
            a.r1 = b.r0 = 0.5 * (cell.r0 + cell.r1);
        consider(a, count);
        consider(b, count);
    }
    return std::nullopt;
}

} // namespace render::reference
