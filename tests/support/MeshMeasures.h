#pragma once
// A triangle mesh's area and its boundary (edges one triangle uses), measured in space: what
// tessellation tests compare against surfaces' areas and perimeter x tolerance bounds.
#include "patchwork/core/Tessellator.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

namespace test_support {

inline double meshArea(const core::TriangleMesh& m) {
    double a = 0;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const glm::dvec3 p = m.positions[m.indices[t]], q = m.positions[m.indices[t + 1]],
                         r = m.positions[m.indices[t + 2]];
        a += 0.5 * glm::length(glm::cross(q - p, r - p));
    }
    return a;
}

// Edges used by one triangle only, as (from, to) in the triangles' winding.
inline std::vector<std::pair<uint32_t, uint32_t>> boundaryEdges(const core::TriangleMesh& m) {
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = m.indices[t + k], b = m.indices[t + (k + 1) % 3];
            uses[{std::min(a, b), std::max(a, b)}]++;
        }
    std::vector<std::pair<uint32_t, uint32_t>> once;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = m.indices[t + k], b = m.indices[t + (k + 1) % 3];
            if (uses[{std::min(a, b), std::max(a, b)}] == 1)
                once.push_back({a, b});
        }
    return once;
}

inline double boundaryLength(const core::TriangleMesh& m) {
    double length = 0;
    for (const auto& [a, b] : boundaryEdges(m))
        length += glm::length(m.positions[a] - m.positions[b]);
    return length;
}

} // namespace test_support
