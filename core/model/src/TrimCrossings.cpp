#include "patchwork/core/Trim.h"

#include <algorithm>

namespace core {
namespace {

constexpr int kChordsPerSpan = 32;

struct Chord {
    glm::dvec2 a, b;
    size_t loop, index; // index along the loop's closed chain
    double uLo, uHi;
};

double cross(glm::dvec2 o, glm::dvec2 p, glm::dvec2 q) {
    return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x);
}

// A proper crossing: each chord's ends strictly on both sides of the other. Loops that only touch
// (a hole tangent to the domain's edge) are valid; crossings that happen to pass through a
// sample point are caught by sampling off the knots' symmetric points (see sampleLoop).
bool properlyCross(const Chord& c, const Chord& d) {
    const double d1 = cross(c.a, c.b, d.a), d2 = cross(c.a, c.b, d.b);
    const double d3 = cross(d.a, d.b, c.a), d4 = cross(d.a, d.b, c.b);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Shifted by an irrational fraction of a step, so that symmetric crossings (a figure of eight's
// middle) fall inside chords, not on their ends.
std::vector<glm::dvec2> sampleLoop(const TrimLoop& loop) {
    return trimLoopPolygon(loop, kChordsPerSpan, 0.3819660112501051);
}

} // namespace

std::optional<TrimCrossing> findTrimCrossing(const std::vector<TrimLoop>& loops) {
    std::vector<Chord> chords;
    std::vector<size_t> loopSize;
    for (size_t l = 0; l < loops.size(); ++l) {
        const std::vector<glm::dvec2> p = sampleLoop(loops[l]);
        loopSize.push_back(p.size());
        for (size_t i = 0; i < p.size(); ++i) {
            const glm::dvec2 a = p[i], b = p[(i + 1) % p.size()];
            chords.push_back({a, b, l, i, std::min(a.x, b.x), std::max(a.x, b.x)});
        }
    }
    // Sweep along u: only chords whose u ranges overlap are compared.
    std::sort(chords.begin(), chords.end(), [](const Chord& x, const Chord& y) { return x.uLo < y.uLo; });
    for (size_t i = 0; i < chords.size(); ++i)
        for (size_t j = i + 1; j < chords.size() && chords[j].uLo <= chords[i].uHi; ++j) {
            const Chord &c = chords[i], &d = chords[j];
            if (c.loop == d.loop) {
                const size_t n = loopSize[c.loop], gap = c.index > d.index ? c.index - d.index
                                                                             : d.index - c.index;
                if (gap <= 1 || gap == n - 1)
                    continue; // neighbours along the chain share a point
            }
            if (std::max(c.a.y, c.b.y) < std::min(d.a.y, d.b.y) ||
                std::max(d.a.y, d.b.y) < std::min(c.a.y, c.b.y))
                continue;
            if (properlyCross(c, d))
                return TrimCrossing{std::min(c.loop, d.loop), std::max(c.loop, d.loop),
                                    0.5 * (c.a + c.b)};
        }
    return std::nullopt;
}

} // namespace core
