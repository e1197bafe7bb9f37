#include "patchwork/io/MeshExport.h"

#include "patchwork/io/AtomicFile.h"

#include "patchwork/core/Tessellator.h"

// OpenMesh's IO header must come before the mesh headers.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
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

void append(Mesh& mesh, const core::TriangleMesh& t) {
    std::vector<Mesh::VertexHandle> handles;
    handles.reserve(t.positions.size());
    for (size_t i = 0; i < t.positions.size(); ++i) {
        const auto& p = t.positions[i];
        const auto h = mesh.add_vertex(Mesh::Point(p.x, p.y, p.z));
        const auto& n = t.normals[i];
        mesh.set_normal(h, Mesh::Normal(n.x, n.y, n.z));
        const glm::dvec2 uv = i < t.uvs.size() ? t.uvs[i] : glm::dvec2(0.0);
        mesh.set_texcoord2D(h, Mesh::TexCoord2D(uv.x, uv.y));
        handles.push_back(h);
    }
    for (size_t k = 0; k + 2 < t.indices.size(); k += 3) {
        const auto a = handles[t.indices[k]], b = handles[t.indices[k + 1]],
                   c = handles[t.indices[k + 2]];
        // Degenerate triangles (at poles) carry no area: skipping them keeps the mesh manifold.
        if (a == b || b == c || a == c || (mesh.point(a) - mesh.point(b)).norm() == 0 ||
            (mesh.point(b) - mesh.point(c)).norm() == 0 ||
            (mesh.point(a) - mesh.point(c)).norm() == 0)
            continue;
        mesh.add_face(a, b, c);
    }
}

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
    Mesh mesh;
    for (int index : selected) {
        if (index < 0 || index >= int(scene.patches.size()))
            throw core::Error::badInput("there is no patch " + std::to_string(index) +
                                            " (the scene has " +
                                            std::to_string(scene.patches.size()) + ")",
                                        {}, 0, "patch");
        const core::BSplineSurface& s = scene.patches[index].surface;
        if (options.tolerance > 0) {
            const core::AdaptiveResult r =
                core::tessellateAdaptive(s, options.tolerance, options.evaluator);
            report.maxDeviation = std::max(report.maxDeviation, r.deviation);
            append(mesh, r.mesh);
        } else {
            const auto us = core::uniformParameters(s, core::ParamDir::U, options.level);
            const auto vs = core::uniformParameters(s, core::ParamDir::V, options.level);
            report.maxDeviation = std::max(report.maxDeviation, core::deviationBound(s, us, vs));
            append(mesh, core::tessellateGrid(s, us, vs, options.evaluator));
        }
    }
    if (whole)
        for (const auto& m : scene.meshes)
            if (m.mesh.kind != core::Mesh::Kind::Polyline)
                append(mesh, fromPolygons(m.mesh));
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
