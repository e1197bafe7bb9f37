// CGAL lives in this file only: it is heavy to compile.
#include "Internal.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>

namespace tessellation {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<uint32_t, Kernel>;
using FaceInfoBase = CGAL::Triangulation_face_base_with_info_2<int, Kernel>; // crossings from outside
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceInfoBase>;
using Structure = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Exact_predicates_tag: constraints may cross (loops of bad input, a hole over the domain's
// edge); the crossing becomes a vertex.
using Triangulation =
    CGAL::Constrained_Delaunay_triangulation_2<Kernel, Structure, CGAL::Exact_predicates_tag>;

// Floods the faces reachable from `start` without crossing a constraint with `depth`, queueing
// the faces across constraints with depth + 1 (CGAL's manual, "Triangulating a domain").
void markDepths(Triangulation& t) {
    for (auto f = t.all_faces_begin(); f != t.all_faces_end(); ++f)
        f->info() = -1;
    std::deque<std::pair<Triangulation::Face_handle, int>> across{{t.infinite_face(), 0}};
    while (!across.empty()) {
        const auto [seed, depth] = across.front();
        across.pop_front();
        if (seed->info() != -1)
            continue;
        std::deque<Triangulation::Face_handle> same{seed};
        seed->info() = depth;
        while (!same.empty()) {
            const Triangulation::Face_handle f = same.front();
            same.pop_front();
            for (int i = 0; i < 3; ++i) {
                const Triangulation::Face_handle n = f->neighbor(i);
                if (n->info() != -1)
                    continue;
                if (t.is_constrained({f, i}))
                    across.push_back({n, depth + 1});
                else {
                    n->info() = depth;
                    same.push_back(n);
                }
            }
        }
    }
}

} // namespace

PlaneTriangulation triangulateRegion(const std::vector<glm::dvec2>& points,
                                     const std::vector<std::vector<glm::dvec2>>& loops) {
    Triangulation t;
    std::vector<Kernel::Point_2> free;
    free.reserve(points.size());
    for (const glm::dvec2& p : points)
        free.emplace_back(p.x, p.y);
    t.insert(free.begin(), free.end()); // spatially sorted by CGAL: fast for grids
    for (const auto& loop : loops) {
        if (loop.size() < 2)
            continue;
        std::vector<Kernel::Point_2> chain;
        chain.reserve(loop.size());
        for (const glm::dvec2& p : loop)
            chain.emplace_back(p.x, p.y);
        t.insert_constraint(chain.begin(), chain.end(), true);
    }
    markDepths(t);

    PlaneTriangulation result;
    uint32_t next = 0;
    for (auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v)
        v->info() = UINT32_MAX;
    for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f) {
        if (f->info() % 2 != 1)
            continue; // even-odd over the loops
        for (int i = 0; i < 3; ++i) {
            const auto v = f->vertex(i);
            if (v->info() == UINT32_MAX) {
                v->info() = next++;
                result.vertices.push_back({v->point().x(), v->point().y()});
            }
            result.indices.push_back(v->info());
        }
    }
    return result;
}

} // namespace tessellation
