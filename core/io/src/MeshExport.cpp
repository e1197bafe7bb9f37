#include "patchwork/io/MeshExport.h"

#include "patchwork/tessellation/PatchTessellation.h"

#include "patchwork/io/AtomicFile.h"

#include "patchwork/core/SharedEdges.h"
#include "patchwork/core/Tessellator.h"

#include <glm/geometric.hpp>

// OpenMesh's IO header must come before the mesh headers.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <filesystem>

namespace io {

namespace {

struct Traits : OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
    using TexCoord2D = OpenMesh::Vec2d;
    VertexAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::TexCoord2D);
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;

// Vertices this close (a fraction of the scene size) are one vertex of the exported mesh.
constexpr double kWeldFraction = 1e-9;

// Adds triangle meshes to one OpenMesh mesh, making positions within `tolerance` of each
// other one vertex (found through a grid of that cell size).
class Welder {
public:
    Welder(Mesh& mesh, double tolerance) : m_mesh(mesh), m_tolerance(tolerance) {}

    void append(const core::TriangleMesh& t) {
        std::vector<Mesh::VertexHandle> handles;
        handles.reserve(t.positions.size());
        for (size_t i = 0; i < t.positions.size(); ++i)
            handles.push_back(vertex(t, i));
        for (size_t k = 0; k + 2 < t.indices.size(); k += 3) {
            const auto a = handles[t.indices[k]], b = handles[t.indices[k + 1]],
                       c = handles[t.indices[k + 2]];
            // Degenerate triangles (at poles) carry no area: skipping them keeps the mesh
            // manifold.
            if (a == b || b == c || a == c)
                continue;
            m_mesh.add_face(a, b, c);
        }
    }

private:
    using Cell = std::array<int64_t, 3>;
    struct CellHash {
        size_t operator()(const Cell& c) const {
            return size_t(c[0] * 73856093) ^ size_t(c[1] * 19349663) ^ size_t(c[2] * 83492791);
        }
    };

    Cell cellOf(const glm::dvec3& p) const {
        return {int64_t(std::floor(p.x / m_tolerance)), int64_t(std::floor(p.y / m_tolerance)),
                int64_t(std::floor(p.z / m_tolerance))};
    }

    Mesh::VertexHandle vertex(const core::TriangleMesh& t, size_t i) {
        const glm::dvec3& p = t.positions[i];
        const Cell c = cellOf(p);
        for (int64_t dx = -1; dx <= 1; ++dx)
            for (int64_t dy = -1; dy <= 1; ++dy)
                for (int64_t dz = -1; dz <= 1; ++dz) {
                    const auto it = m_cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
                    if (it == m_cells.end())
                        continue;
                    for (const auto h : it->second) {
                        const auto q = m_mesh.point(h);
                        if (glm::length(glm::dvec3(q[0], q[1], q[2]) - p) <= m_tolerance)
                            return h;
                    }
                }
        const auto h = m_mesh.add_vertex(Mesh::Point(p.x, p.y, p.z));
        const auto& n = t.normals[i];
        m_mesh.set_normal(h, Mesh::Normal(n.x, n.y, n.z));
        const glm::dvec2 uv = i < t.uvs.size() ? t.uvs[i] : glm::dvec2(0.0);
        m_mesh.set_texcoord2D(h, Mesh::TexCoord2D(uv.x, uv.y));
        m_cells[c].push_back(h);
        return h;
    }

    Mesh& m_mesh;
    double m_tolerance;
    std::unordered_map<Cell, std::vector<Mesh::VertexHandle>, CellHash> m_cells;
};

core::TriangleMesh fromPolygons(const core::Mesh& m) {
    core::TriangleMesh t;
    t.positions = m.positions;
    t.normals = m.normals;
    t.indices = m.triangleIndices();
    if (t.normals.empty()) { // flat-ish normals: average of the faces around each vertex
        t.normals.assign(t.positions.size(), glm::dvec3(0.0));
        for (size_t k = 0; k + 2 < t.indices.size(); k += 3) {
            const auto& a = t.positions[t.indices[k]];
            const glm::dvec3 n =
                glm::cross(t.positions[t.indices[k + 1]] - a, t.positions[t.indices[k + 2]] - a);
            for (int e = 0; e < 3; ++e)
                t.normals[t.indices[k + e]] += n;
        }
        for (auto& n : t.normals)
            n = glm::length(n) > 0 ? glm::normalize(n) : glm::dvec3(0, 0, 1);
    }
    return t;
}

} // namespace

ExportReport exportMesh(const core::Scene& scene, const ExportOptions& options,
                        const std::string& path) {
    const std::string ext = lowercaseExtension(path);
    if (ext != ".obj" && ext != ".ply" && ext != ".stl" && ext != ".off")
        throw core::Error::badInput("unknown mesh format '" + ext + "' (use .obj, .ply, .stl, .off)",
                                    path);
    std::vector<int> selected = options.patches;
    const bool whole = selected.empty();
    if (whole)
        for (size_t i = 0; i < scene.patches.size(); ++i)
            selected.push_back(int(i));
    ExportReport report;
    std::vector<core::PatchGrid> grids;
    std::vector<const std::vector<core::TrimLoop>*> trims; // beside grids
    for (int index : selected) {
        if (index < 0 || index >= int(scene.patches.size()))
            throw core::Error::badInput("there is no patch " + std::to_string(index) +
                                            " (the scene has " +
                                            std::to_string(scene.patches.size()) + ")",
                                        {}, 0, "patch");
        const core::BSplineSurface& s = scene.patches[index].surface;
        trims.push_back(&scene.patches[index].trims);
        if (options.tolerance > 0) {
            core::AdaptiveResult r = core::tessellateAdaptive(s, options.tolerance, options.evaluator);
            grids.push_back({&s, std::move(r.us), std::move(r.vs)});
        } else {
            grids.push_back({&s, core::uniformParameters(s, core::ParamDir::U, options.level),
                             core::uniformParameters(s, core::ParamDir::V, options.level)});
        }
    }
    // Patches meeting along an edge get the same points along it (no T-junctions), and equal
    // positions become one vertex: the mesh is closed wherever the surfaces are.
    const double size = std::max(glm::length(scene.bounds().extent()), 1e-300);
    core::mergeSharedEdgeLines(grids, core::findSharedEdges(grids, kWeldFraction * size));
    Mesh mesh;
    Welder welder(mesh, kWeldFraction * size);
    for (size_t i = 0; i < grids.size(); ++i) {
        const core::PatchGrid& g = grids[i];
        double bound = core::deviationBound(*g.surface, g.us, g.vs);
        if (trims[i]->empty()) {
            welder.append(core::tessellateGrid(*g.surface, g.us, g.vs, options.evaluator));
        } else { // the trims' chords and the triangles the triangulation adds, as measured
            tessellation::TrimmedTessellation t = tessellation::tessellateTrimmed(
                *g.surface, *trims[i], g.us, g.vs, options.tolerance, options.evaluator);
            bound = std::max({bound, t.boundaryDeviation, t.interiorDeviation});
            welder.append(t.mesh);
        }
        report.maxDeviation = std::max(report.maxDeviation, bound);
    }
    if (whole)
        for (const auto& m : scene.meshes)
            if (m.mesh.kind != core::Mesh::Kind::Polyline)
                welder.append(fromPolygons(m.mesh));
    report.vertices = mesh.n_vertices();
    report.triangles = mesh.n_faces();

    OpenMesh::IO::Options writeOptions;
    if (options.normals && ext != ".stl")
        writeOptions += OpenMesh::IO::Options::VertexNormal;
    if (options.textureCoordinates && (ext == ".obj" || ext == ".ply"))
        writeOptions += OpenMesh::IO::Options::VertexTexCoord;
    if (ext == ".ply" || ext == ".stl")
        writeOptions += OpenMesh::IO::Options::Binary;
    omlog().disable(); // it logs every write otherwise
    writeThroughTemporary(path, [&](const std::string& temporary, std::string& problem) {
        problem = "cannot write the mesh (is the folder writable?)";
        return OpenMesh::IO::write_mesh(mesh, temporary, writeOptions, 17);
    });
    return report;
}

} // namespace io
