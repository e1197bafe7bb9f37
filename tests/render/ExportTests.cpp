// Exported meshes open in other tools: read back with OpenMesh, same vertex and face counts.
#include "RenderTestSupport.h"

#include "render/MeshExport.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <gtest/gtest.h>

#include <filesystem>

using namespace render;
using namespace render_test;

namespace {
using ReadMesh = OpenMesh::TriMesh_ArrayKernelT<>;
}

TEST(MeshExport, EveryFormatReadsBackWithTheSameCounts) {
    const auto scene = loadScene("two-patches.s3d");
    const auto dir = std::filesystem::temp_directory_path() / "patchwork-export-test";
    std::filesystem::create_directories(dir);
    for (const char* name : {"out.obj", "out.ply", "out.stl", "out.off"}) {
        const std::string path = (dir / name).string();
        ExportOptions options;
        options.level = 4;
        const ExportReport report = exportMesh(*scene, options, path);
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
    std::filesystem::remove_all(dir);
}

TEST(MeshExport, AdaptiveMeetsTheToleranceAndReportsIt) {
    const auto scene = loadScene("rational-sphere.s3d");
    const auto path = (std::filesystem::temp_directory_path() / "patchwork-sphere.obj").string();
    ExportOptions options;
    options.tolerance = 1e-3;
    const ExportReport fine = exportMesh(*scene, options, path);
    EXPECT_LE(fine.maxDeviation, 1e-3);
    EXPECT_GT(fine.maxDeviation, 0);
    options.tolerance = 1e-2;
    const ExportReport coarse = exportMesh(*scene, options, path);
    EXPECT_LT(coarse.triangles, fine.triangles);
    // Every exported vertex lies on the unit sphere (vertices are exact surface points).
    ReadMesh mesh;
    ASSERT_TRUE(OpenMesh::IO::read_mesh(mesh, path));
    for (auto v : mesh.vertices())
        ASSERT_NEAR(mesh.point(v).norm(), 1.0, 1e-6); // float storage in the reader's mesh
    std::filesystem::remove(path);
}

TEST(MeshExport, BadPathsAndPatchesAreReportedAndLeaveNothing) {
    const auto scene = loadScene("two-patches.s3d");
    EXPECT_THROW(exportMesh(*scene, {}, "/nonexistent/dir/out.obj"), ExportError);
    EXPECT_FALSE(std::filesystem::exists("/nonexistent/dir/out.obj.part.obj"));
    EXPECT_THROW(exportMesh(*scene, {}, "/tmp/out.xyz"), ExportError);
    ExportOptions options;
    options.patches = {7};
    EXPECT_THROW(exportMesh(*scene, options, "/tmp/out.obj"), ExportError);
}
