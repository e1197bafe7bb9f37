#include "patchwork/render/PatchPieces.h"

#include "NormalCones.h"
#include "RefinementArena.h"

#include "patchwork/core/SurfaceEdits.h"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <new>
#include <tuple>

namespace render {

namespace {
std::atomic<int64_t> g_refinementBytes{0};
} // namespace

// Four quarters and the nets they point into (right behind them in the same block, from the
// patch's arena); counted against kRefinementCacheBytes while alive.
struct PieceQuarters {
    PatchPiece piece[4];
    glm::dvec3* points = nullptr;
    double* weights = nullptr;
    int64_t bytes = 0;
    ~PieceQuarters() { g_refinementBytes.fetch_sub(bytes, std::memory_order_relaxed); }
};

namespace {

// A net of its own (points and weights), before it is moved into its owner.
struct OwnedNet {
    int du = 0, dv = 0;
    std::vector<glm::dvec3> points;
    std::vector<double> weights; // empty: polynomial
    core::BezierNetView view() const {
        return {du, dv, points.data(), weights.empty() ? nullptr : weights.data()};
    }
};

// The net's four quarters by de Casteljau at the middle, u fastest, written to points[q]
// (and weights[q] for a rational net), each net.count() long.
void quarterNetsInto(const core::BezierNetView& net, glm::dvec3* const points[4],
                     double* const weights[4]) {
    const size_t n = size_t(net.count());
    thread_local std::vector<glm::dvec4> scratch; // no allocation per call
    scratch.resize(7 * n);
    glm::dvec4* h = scratch.data();
    glm::dvec4 *lowU = h + n, *highU = h + 2 * n, *parts[4] = {h + 3 * n, h + 4 * n, h + 5 * n,
                                                              h + 6 * n};
    for (size_t k = 0; k < n; ++k) {
        const double w = net.weights ? net.weights[k] : 1.0;
        h[k] = glm::dvec4(net.points[k] * w, w);
    }
    core::splitBezier(h, net.du, net.dv, true, 0.5, lowU, highU);
    core::splitBezier(lowU, net.du, net.dv, false, 0.5, parts[0], parts[2]);
    core::splitBezier(highU, net.du, net.dv, false, 0.5, parts[1], parts[3]);
    for (int q = 0; q < 4; ++q)
        for (size_t k = 0; k < n; ++k) {
            points[q][k] = glm::dvec3(parts[q][k]) / parts[q][k].w;
            if (net.weights)
                weights[q][k] = parts[q][k].w;
        }
}

std::array<OwnedNet, 4> quarterNets(const core::BezierNetView& net) {
    std::array<OwnedNet, 4> out;
    glm::dvec3* points[4];
    double* weights[4] = {nullptr, nullptr, nullptr, nullptr};
    for (int q = 0; q < 4; ++q) {
        out[q].du = net.du;
        out[q].dv = net.dv;
        out[q].points.resize(size_t(net.count()));
        points[q] = out[q].points.data();
        if (net.weights) {
            out[q].weights.resize(size_t(net.count()));
            weights[q] = out[q].weights.data();
        }
    }
    quarterNetsInto(net, points, weights);
    return out;
}

// Box, slab and normal cone from a net of nu x nv points. With lazyCone the cone is left for
// the first ray that asks, and the slab's axis is the normal of the corners' diagonals.
void describe(PatchPiece& piece, int nu, int nv, const glm::dvec3* points, const double* weights,
              bool lazyCone = false) {
    for (int k = 0; k < nu * nv; ++k)
        piece.bounds.add(points[k]);
    glm::dvec3 axis(0.0);
    if (!lazyCone) {
        const PatchPiece::NormalCone cone = normalConeOf(nu, nv, points, weights);
        piece.setNormalCone(cone);
        axis = cone.axis;
    }
    if (!(glm::length(axis) > 0)) {
        const glm::dvec3 n = glm::cross(points[nu * nv - 1] - points[0],
                                        points[nu * (nv - 1)] - points[nu - 1]);
        axis = glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0, 0, 1);
    }
    auto slabAlong = [&](const glm::dvec3& a) {
        PatchPiece::Slab slab{a, INFINITY, -INFINITY};
        for (int k = 0; k < nu * nv; ++k) {
            const double d = glm::dot(a, points[k]);
            slab.lo = std::min(slab.lo, d);
            slab.hi = std::max(slab.hi, d);
        }
        return slab;
    };
    piece.slabs[0] = slabAlong(axis);
    const glm::dvec3 along =
        (points[nu - 1] - points[0]) + (points[nu * nv - 1] - points[nu * (nv - 1)]);
    glm::dvec3 side = along - glm::dot(along, axis) * axis;
    if (!(glm::length(side) > 0))
        return; // no s direction: the slabs along it stay empty (they cull nothing)
    side = glm::normalize(side);
    piece.slabs[1] = slabAlong(side);
    piece.slabs[2] = slabAlong(glm::cross(axis, side));
}

glm::dvec3 cornerNormal(const core::BezierNetView& net, double s, double t) {
    for (double inset : {0.0, 1e-3, 1e-2}) { // off a collapsed corner, into the piece
        const core::SurfacePoint p = core::evaluateBezier(net, s + (s < 0.5 ? inset : -inset),
                                                          t + (t < 0.5 ? inset : -inset));
        const glm::dvec3 n = glm::cross(p.du, p.dv);
        const double length = glm::length(n);
        if (length > 1e-12 * glm::length(p.du) * glm::length(p.dv) && length > 0)
            return n / length;
    }
    return glm::dvec3(0.0);
}

struct Rect {
    double u0, u1, v0, v1;
};

// Leaves of the flatness subdivision, their nets appended to out (pointers set at the end);
// `path` holds the regions above, which a split adds to.
void subdivide(const OwnedNet& net, const Rect& r, int depth, const SubdivisionSettings& settings,
               PatchPieces& out, std::vector<size_t>& offsets, std::vector<int32_t>& path) {
    if (depth < settings.maxDepth && (depth == 0 || !isFlat(net.view(), settings.flatness))) {
        path.push_back(int32_t(out.regions.size()));
        out.regions.push_back({r.u0, r.u1, r.v0, r.v1,
                               normalConeOf(net.du + 1, net.dv + 1, net.points.data(),
                                            net.weights.empty() ? nullptr : net.weights.data())});
        const double um = 0.5 * (r.u0 + r.u1), vm = 0.5 * (r.v0 + r.v1);
        const Rect parts[4] = {
            {r.u0, um, r.v0, vm}, {um, r.u1, r.v0, vm}, {r.u0, um, vm, r.v1}, {um, r.u1, vm, r.v1}};
        const std::array<OwnedNet, 4> quarters = quarterNets(net.view());
        for (int q = 0; q < 4; ++q)
            subdivide(quarters[q], parts[q], depth + 1, settings, out, offsets, path);
        path.pop_back();
        return;
    }
    std::array<int32_t, PatchPieces::kAncestry> ancestry;
    ancestry.fill(-1);
    for (size_t k = 0; k < path.size() && k < ancestry.size(); ++k)
        ancestry[k] = path[k];
    out.ancestry.push_back(ancestry);
    PatchPiece piece;
    piece.u0 = r.u0;
    piece.u1 = r.u1;
    piece.v0 = r.v0;
    piece.v1 = r.v1;
    piece.depth = depth;
    piece.refinementLevels = settings.refinementLevels;
    piece.net.du = net.du;
    piece.net.dv = net.dv;
    describe(piece, net.du + 1, net.dv + 1, net.points.data(),
             net.weights.empty() ? nullptr : net.weights.data());
    offsets.push_back(out.points.size());
    out.points.insert(out.points.end(), net.points.begin(), net.points.end());
    out.weights.insert(out.weights.end(), net.weights.begin(), net.weights.end());
    out.pieces.push_back(std::move(piece));
}

} // namespace

PatchPiece::PatchPiece(PatchPiece&& o) noexcept
    : u0(o.u0), u1(o.u1), v0(o.v0), v1(o.v1), bounds(o.bounds), depth(o.depth), net(o.net),
      hull(o.hull), hullSize(o.hullSize), refinementLevels(o.refinementLevels), arena(o.arena),
      slabs{o.slabs[0], o.slabs[1], o.slabs[2]},
      m_quarters(o.m_quarters.exchange(nullptr)), m_coneState(o.m_coneState.load()),
      m_cone(o.m_cone), m_fan(o.m_fan.exchange(nullptr)) {}

PatchPiece::~PatchPiece() {
    if (PieceQuarters* q = m_quarters.load())
        q->~PieceQuarters(); // its memory is the arena's
}

PatchPieces::PatchPieces() = default;
PatchPieces::PatchPieces(PatchPieces&&) noexcept = default;
PatchPieces& PatchPieces::operator=(PatchPieces&&) noexcept = default;
PatchPieces::~PatchPieces() = default;

void PatchPiece::setNormalCone(const NormalCone& cone) {
    m_cone = cone;
    m_coneState.store(2, std::memory_order_release);
}

PatchPiece::NormalCone PatchPiece::normalCone() const {
    if (m_coneState.load(std::memory_order_acquire) == 2)
        return m_cone;
    // A pure function of the net: threads racing here compute the same cone; one stores it.
    const NormalCone cone = hasNet() ? normalConeOf(net.du + 1, net.dv + 1, net.points,
                                                    net.weights)
                                     : NormalCone{};
    int expected = 0;
    if (m_coneState.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
        m_cone = cone;
        m_coneState.store(2, std::memory_order_release);
    }
    return cone;
}

const PatchPiece::NormalFan* PatchPiece::normalFan() const {
    if (const NormalFan* made = m_fan.load(std::memory_order_acquire))
        return made;
    // Without a round cone (a normal 90 degrees or more from the mean) there is no fan.
    if (!hasNet() || !arena || !(normalCone().sine < 1))
        return nullptr;
    // Made outside any lock; when two threads race, one is kept (the other's bytes stay
    // unused until the patch goes). Not counted against the refinement cache: a piece has at
    // most one, so fans are bounded by the boxes and by the quarters the cache allows.
    void* block = arena->allocate(sizeof(NormalFan));
    const NormalFan* made =
        new (block) NormalFan(normalFanOf(net.du + 1, net.dv + 1, net.points, net.weights));
    const NormalFan* expected = nullptr;
    if (m_fan.compare_exchange_strong(expected, made, std::memory_order_acq_rel))
        return made;
    return expected;
}

bool PatchPiece::singleRootFor(const glm::dvec3& d) const {
    const NormalCone cone = normalCone();
    if (std::abs(glm::dot(d, cone.axis)) > cone.sine)
        return true;
    const NormalFan* fan = normalFan(); // where the round cone is too wide
    return fan && fan->keepsOff(d);
}

const PatchPiece* PatchPiece::quarters() const {
    if (PieceQuarters* made = m_quarters.load(std::memory_order_acquire))
        return made->piece;
    if (refinementLevels <= 0 || !hasNet() || !arena)
        return nullptr;
    const int n = net.count();
    const int64_t bytes = int64_t(sizeof(PieceQuarters)) +
                          4 * int64_t(n) * int64_t(sizeof(glm::dvec3) + (net.weights ? 8 : 0));
    if (g_refinementBytes.fetch_add(bytes, std::memory_order_relaxed) + bytes >
        int64_t(kRefinementCacheBytes)) {
        g_refinementBytes.fetch_sub(bytes, std::memory_order_relaxed);
        return nullptr;
    }
    // Made outside any lock; when two threads race, one set is kept and the other dropped.
    const size_t pointBytes = 4 * size_t(n) * sizeof(glm::dvec3);
    const size_t blockBytes =
        sizeof(PieceQuarters) + pointBytes + (net.weights ? 4 * size_t(n) * sizeof(double) : 0);
    void* block = arena->allocate(blockBytes);
    PieceQuarters* made = new (block) PieceQuarters();
    made->bytes = bytes;
    char* const tail = static_cast<char*>(block) + sizeof(PieceQuarters);
    made->points = reinterpret_cast<glm::dvec3*>(tail);
    if (net.weights)
        made->weights = reinterpret_cast<double*>(tail + pointBytes);
    glm::dvec3* const points[4] = {made->points, made->points + n, made->points + 2 * n,
                                   made->points + 3 * n};
    double* const weights[4] = {made->weights, made->weights ? made->weights + n : nullptr,
                                made->weights ? made->weights + 2 * n : nullptr,
                                made->weights ? made->weights + 3 * n : nullptr};
    quarterNetsInto(net, points, weights);
    const double um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
    const Rect parts[4] = {{u0, um, v0, vm}, {um, u1, v0, vm}, {u0, um, vm, v1}, {um, u1, vm, v1}};
    for (int q = 0; q < 4; ++q) {
        PatchPiece& p = made->piece[q];
        p.u0 = parts[q].u0;
        p.u1 = parts[q].u1;
        p.v0 = parts[q].v0;
        p.v1 = parts[q].v1;
        p.depth = depth + 1;
        p.refinementLevels = refinementLevels - 1;
        p.arena = arena;
        p.net = {net.du, net.dv, made->points + q * n,
                 made->weights ? made->weights + q * n : nullptr};
        p.hull = p.net.points;
        p.hullSize = n;
        describe(p, net.du + 1, net.dv + 1, p.net.points, p.net.weights, /*lazyCone=*/true);
    }
    PieceQuarters* expected = nullptr;
    if (m_quarters.compare_exchange_strong(expected, made, std::memory_order_acq_rel))
        return made->piece;
    made->~PieceQuarters(); // (its arena bytes stay unused until the patch goes)
    return expected->piece;
}

size_t PatchPieces::memoryBytes() const {
    // Quarters live in the arena only: what it maps, the unused end of its last chunk included.
    return pieces.capacity() * sizeof(PatchPiece) + points.capacity() * sizeof(glm::dvec3) +
           weights.capacity() * sizeof(double) + regions.capacity() * sizeof(Region) +
           ancestry.capacity() * sizeof(ancestry[0]) + (arena ? arena->reservedBytes() : 0);
}

bool isFlat(const core::BezierNetView& net, double threshold) {
    const glm::dvec3 n00 = cornerNormal(net, 0, 0), n11 = cornerNormal(net, 1, 1);
    const glm::dvec3 n10 = cornerNormal(net, 1, 0), n01 = cornerNormal(net, 0, 1);
    return glm::dot(n00, n11) > threshold && glm::dot(n10, n01) > threshold;
}

PatchPieces subdividePatch(const core::BSplineSurface& surface,
                           const SubdivisionSettings& settings) {
    PatchPieces out;
    std::vector<size_t> offsets;
    const std::vector<core::BezierPatch> spans = core::bezierPatches(surface);
    // The pieces of a one-span patch start at depth 0 and are split at least once; the spans
    // of a larger patch are already a first split.
    const int startDepth = spans.size() == 1 ? 0 : 1;
    std::vector<int32_t> path;
    for (const core::BezierPatch& span : spans) {
        const OwnedNet net{span.du, span.dv, span.points, span.weights};
        subdivide(net, {span.u0, span.u1, span.v0, span.v1}, startDepth, settings, out, offsets,
                  path);
    }
    const bool rational = !out.weights.empty();
    out.arena = std::make_unique<RefinementArena>(); // maps nothing until quarters are made
    for (size_t k = 0; k < out.pieces.size(); ++k) {
        out.pieces[k].arena = out.arena.get();
        out.pieces[k].net.points = out.points.data() + offsets[k];
        out.pieces[k].net.weights = rational ? out.weights.data() + offsets[k] : nullptr;
        out.pieces[k].hull = out.pieces[k].net.points;
        out.pieces[k].hullSize = out.pieces[k].net.count();
    }
    return out;
}

PatchPieces wholePatchPiece(const core::BSplineSurface& surface) {
    const core::BSplineSurface net = core::clamped(surface);
    PatchPieces out;
    PatchPiece piece;
    std::tie(piece.u0, piece.u1) = net.domain(core::ParamDir::U);
    std::tie(piece.v0, piece.v1) = net.domain(core::ParamDir::V);
    const int nu = net.count(core::ParamDir::U), nv = net.count(core::ParamDir::V);
    out.points = net.points();
    out.weights = net.weights();
    describe(piece, nu, nv, out.points.data(), out.weights.empty() ? nullptr : out.weights.data());
    piece.hull = out.points.data();
    piece.hullSize = nu * nv;
    const int du = net.degree(core::ParamDir::U), dv = net.degree(core::ParamDir::V);
    if (nu == du + 1 && nv == dv + 1) // one Bezier patch: Newton may use its net
        piece.net = {du, dv, out.points.data(), out.weights.empty() ? nullptr : out.weights.data()};
    out.pieces.push_back(std::move(piece));
    return out;
}

size_t refinementCacheBytes() {
    return size_t(std::max<int64_t>(0, g_refinementBytes.load(std::memory_order_relaxed)));
}

size_t refinementCount(const PatchPieces& pieces) {
    struct Walk {
        static size_t below(const PatchPiece& p) {
            if (!p.quartersMade())
                return 0;
            size_t n = 4;
            for (int k = 0; k < 4; ++k)
                n += below(p.quarters()[k]);
            return n;
        }
    };
    size_t n = 0;
    for (const PatchPiece& p : pieces.pieces)
        n += Walk::below(p);
    return n;
}

} // namespace render
