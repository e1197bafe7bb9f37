// Exported meshes open in other tools: read back with OpenMesh, same vertex and face counts.
#include "TempDir.h"

#include "patchwork/core/S3dReader.h"

#include "patchwork/io/MeshExport.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <gtest/gtest.h>

#include <filesystem>

using namespace io;
using test_support::TempDir;

namespace {
using ReadMesh = OpenMesh::TriMesh_ArrayKernelT<>;

core::Scene loadScene(const std::string& name) {
    return core::readS3dFile(std::string(PATCHWORK_SCENES_DIR) + "/" + name).scene;
}
} // namespace

TEST(MeshExport, EveryFormatReadsBackWithTheSameCounts) {
    const auto scene = loadScene("two-patches.s3d");
    const TempDir dir;
    for (const char* name : {"out.obj", "out.ply", "out.stl", "out.off"}) {
        const std::string path = dir.file(name);
        ExportOptions options;
        options.level = 4;
        const ExportReport report = exportMesh(scene, options, path);
        EXPECT_GT(report.triangles, 100u);
        ReadMesh mesh;
        OpenMesh::IO::Options read;
        read += OpenMesh::IO::Options::VertexNormal;
        ASSERT_TRUE(OpenMesh::IO::read_mesh(mesh, path, read)) << path;
        EXPECT_EQ(mesh.n_faces(), report.triangles) << name;
        if (std::string(name) != "out.stl") { // STL stores triangles; readers weld corners
            EXPECT_EQ(mesh.n_vertices(), report.vertices) << name;
        } else {
            EXPECT_LE(mesh.n_vertices(), report.vertices);
        }
        if (std::string(name) == "out.obj" || std::string(name) == "out.ply") {
            EXPECT_TRUE(read.check(OpenMesh::IO::Options::VertexNormal)) << name;
        }
    }
}

TEST(MeshExport, AdaptiveMeetsTheToleranceAndReportsIt) {
    const auto scene = loadScene("rational-sphere.s3d");
    const TempDir dir;
    const auto path = dir.file("sphere.obj");
    ExportOptions options;
    options.tolerance = 1e-3;
    const ExportReport fine = exportMesh(scene, options, path);
    EXPECT_LE(fine.maxDeviation, 1e-3);
    EXPECT_GT(fine.maxDeviation, 0);
    options.tolerance = 1e-2;
    const ExportReport coarse = exportMesh(scene, options, path);
    EXPECT_LT(coarse.triangles, fine.triangles);
    // Every exported vertex lies on the unit sphere (vertices are exact surface points).
    ReadMesh mesh;
    ASSERT_TRUE(OpenMesh::IO::read_mesh(mesh, path));
    for (auto v : mesh.vertices())
        ASSERT_NEAR(mesh.point(v).norm(), 1.0, 1e-6); // float storage in the reader's mesh
}

TEST(MeshExport, BadPathsAndPatchesAreReportedAndLeaveNothing) {
    const auto scene = loadScene("two-patches.s3d");
    const TempDir dir;
    // A directory that exists but cannot hold the file: a directory of the same name is there.
    std::filesystem::create_directory(dir.file("taken.obj"));
    EXPECT_THROW(exportMesh(scene, {}, dir.file("taken.obj")), core::Error);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"taken.obj"}) << "a temporary file was left";
    EXPECT_TRUE(std::filesystem::is_directory(dir.file("taken.obj")));
    EXPECT_THROW(exportMesh(scene, {}, dir.file("missing/out.obj")), core::Error);
    EXPECT_THROW(exportMesh(scene, {}, dir.file("out.xyz")), core::Error);
    ExportOptions options;
    options.patches = {7};
    EXPECT_THROW(exportMesh(scene, options, dir.file("out.obj")), core::Error);
    // Nothing but the directory we made: refused exports write nothing.
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"taken.obj"});
}

TEST(MeshExport, PatchesThatMeetExportWatertight) {
    // 32-patches.s3d is one surface cut into patches, refined differently by the adaptive
    // tessellation. Where two meet, the exported mesh must be closed: no edge open on one side
    // while a neighbour's edge runs along it (a crack or a T-junction). Open edges remain only
    // on the surface's outer border.
    const auto scene = loadScene("32-patches.s3d");
    const TempDir dir;
    ExportOptions options;
    options.tolerance = 1e-3;
    exportMesh(scene, options, dir.file("w.obj"));
    ReadMesh mesh;
    ASSERT_TRUE(OpenMesh::IO::read_mesh(mesh, dir.file("w.obj")));
    std::vector<std::pair<OpenMesh::Vec3f, OpenMesh::Vec3f>> open;
    for (auto e : mesh.edges())
        if (mesh.is_boundary(e)) {
            const auto h = mesh.halfedge_handle(e, 0);
            open.push_back({mesh.point(mesh.from_vertex_handle(h)), mesh.point(mesh.to_vertex_handle(h))});
        }
    ASSERT_FALSE(open.empty()); // the border
    auto distanceToSegment = [](const OpenMesh::Vec3f& p, const OpenMesh::Vec3f& a,
                                const OpenMesh::Vec3f& b) {
        const OpenMesh::Vec3f ab = b - a;
        const float t = std::clamp((p - a).dot(ab) / ab.sqrnorm(), 0.0f, 1.0f);
        return (p - (a + t * ab)).norm();
    };
    size_t cracks = 0;
    for (size_t i = 0; i < open.size(); ++i) {
        const OpenMesh::Vec3f mid = 0.5f * (open[i].first + open[i].second);
        for (size_t j = 0; j < open.size(); ++j)
            if (j != i && distanceToSegment(mid, open[j].first, open[j].second) < 1e-5f) {
                ++cracks;
                break;
            }
    }
    EXPECT_EQ(cracks, 0u) << cracks << " of " << open.size() << " open edges run along another";
}

TEST(MeshExport, TrimmedPatchesExportTrimmedInEveryFormat) {
    // trimmed-plate.s3d's plate: 4 x 4 with a round hole of radius 1, a 1 x 1 square hole and
    // an island of radius 0.25 in it.
    const auto scene = loadScene("trimmed-plate.s3d");
    const double pi = 3.14159265358979323846;
    const double exact = 16 - pi - 1 + pi * 0.0625;
    const double perimeter = 16 + 2 * pi + 4 + 2 * pi * 0.25;
    const TempDir dir;
    for (double tolerance : {1e-3, 1e-4})
        for (const char* ext : {".obj", ".ply", ".stl", ".off"}) {
            ExportOptions options;
            options.tolerance = tolerance;
            options.patches = {0};
            const auto path = dir.file(std::string("plate") + ext);
            exportMesh(scene, options, path);
            ReadMesh mesh;
            ASSERT_TRUE(OpenMesh::IO::read_mesh(mesh, path)) << path;
            double area = 0;
            for (auto f : mesh.faces()) {
                std::vector<OpenMesh::Vec3f> p;
                for (auto v : mesh.fv_range(f))
                    p.push_back(mesh.point(v));
                area += 0.5 * double(OpenMesh::cross(p[1] - p[0], p[2] - p[0]).norm());
            }
            EXPECT_NEAR(area, exact, perimeter * tolerance + 1e-4) << ext << " " << tolerance;
            EXPECT_GT(std::abs(area - 16), 3.0) << "the holes are cut";
        }
}
