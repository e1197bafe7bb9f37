// Files from strangers: every malformed STEP and IGES file of tests/data/cad/hostile (one per
// way a file can be broken, scripts/make-hostile-cad.py) read through the helper process ends in
// a scene or in a BadInput error naming the file, never in a crash or a hang of this process;
// crashes and hangs of the helper are told as what they were.
#include "FileTestNames.h"

#include "patchwork/io/CadImportProcess.h"
#include "patchwork/io/SceneFile.h"

#include "patchwork/core/Error.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>

#include <filesystem>
#include <chrono>
#include <fstream>
#include <thread>

namespace {

const std::filesystem::path kHostile =
    std::filesystem::path(PATCHWORK_SOURCE_DIR) / "tests/data/cad/hostile";

std::vector<std::string> hostileFiles() {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(kHostile))
        if (entry.path().extension() == ".stp" || entry.path().extension() == ".igs")
            names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// Short limits: a hang is told in seconds, not in the default ten minutes.
io::CadIsolation testLimits() {
    io::CadIsolation limits;
    limits.memoryMegabytes = 4096;
    limits.timeoutSeconds = 10;
    return limits;
}

class CadHostile : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(CadHostile, RefusedNamingTheFileOrReadCleanly) {
    const std::string path = (kHostile / GetParam()).string();
    try {
        const io::CadImportResult r = io::importCadIsolated(path, {}, nullptr, testLimits());
        EXPECT_EQ(r.report.patches + r.report.meshFallbacks + r.report.lost, r.report.faces);
        EXPECT_EQ(r.scene.patches.size() + r.scene.meshes.size(), r.report.patches + r.report.meshFallbacks);
        std::printf("HOSTILE %s: read, %zu faces: %zu patches, %zu meshes, %zu lost\n",
                    GetParam().c_str(), r.report.faces, r.report.patches, r.report.meshFallbacks,
                    r.report.lost);
    } catch (const core::Error& e) {
        EXPECT_EQ(e.kind(), core::ErrorKind::BadInput) << e.what();
        EXPECT_NE(std::string(e.what()).find(GetParam()), std::string::npos)
            << "the message names the file: " << e.what();
        std::printf("HOSTILE %s: refused: %s\n", GetParam().c_str(), e.what());
    }
}

INSTANTIATE_TEST_SUITE_P(MalformedFiles, CadHostile, ::testing::ValuesIn(hostileFiles()),
                         test_support::fileTestName);

TEST(CadIsolation, ACrashOfTheReaderIsToldAsOneAndThisProcessGoesOn) {
    const std::string path = (kHostile / "zero-pole-bspline-surface.stp").string();
    try {
        io::importCadIsolated(path, {}, nullptr, testLimits());
        FAIL() << "Open CASCADE 7.6 crashes on a B-spline surface without poles";
    } catch (const core::Error& e) {
        EXPECT_NE(std::string(e.what()).find("crashed reading it"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("nothing was changed"), std::string::npos) << e.what();
    }
}

TEST(CadIsolation, FaceNamesTheReaderCrashesOnAreLeftOutAndTheFileReadAgain) {
    // Open CASCADE crashes collecting face names when a shape representation lists no items.
    const io::CadImportResult r = io::importCadIsolated(
        (kHostile / "empty-shape-representation-plain.stp").string(), {}, nullptr, testLimits());
    ASSERT_FALSE(r.report.warnings.empty());
    EXPECT_NE(r.report.warnings.front().find("faces are unnamed"), std::string::npos);
    EXPECT_GT(r.scene.patches.size(), 0u);
}

TEST(CadIsolation, AHangIsStoppedAtTheTimeLimit) {
    io::CadIsolation limits = testLimits();
    limits.timeoutSeconds = 3;
    try {
        io::importCadIsolated((kHostile / "coordinates-overflow.stp").string(), {}, nullptr, limits);
        FAIL() << "infinite coordinates keep Open CASCADE's healing busy for minutes";
    } catch (const core::Error& e) {
        EXPECT_NE(std::string(e.what()).find("took longer than 3 s"), std::string::npos) << e.what();
    }
}

TEST(CadIsolation, CancelStopsTheHelper) {
    std::atomic<bool> cancel{false};
    std::thread user([&] { // the user presses Cancel while the reader is busy
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
        cancel = true;
    });
    io::CadIsolation limits;
    limits.timeoutSeconds = 120; // far longer than the test takes: Cancel, not the limit, stops it
    try {
        io::importCadIsolated((kHostile / "coordinates-overflow.stp").string(), {}, &cancel, limits);
        ADD_FAILURE() << "the import went on past Cancel";
    } catch (const core::Error& e) {
        EXPECT_EQ(e.kind(), core::ErrorKind::Cancelled) << e.what();
    }
    user.join();
}

TEST(CadIsolation, TheSceneComesBackAsTheInProcessImportReadsIt) {
    const std::string path =
        std::string(PATCHWORK_SOURCE_DIR) + "/tests/data/cad/xr2-ct-214_l-bracket.stp";
    const io::CadImportResult here = io::importCad(path);
    const io::CadImportResult there = io::importCadIsolated(path);
    EXPECT_TRUE(here.scene == there.scene) << "s3d carries every bit of the patches";
    EXPECT_EQ(here.report.summary(), there.report.summary());
    EXPECT_EQ(here.report.warnings, there.report.warnings);
}

TEST(CadIsolation, AFaceThatCannotBeAPatchIsKeptAsOpenCascadesMeshNamedAfterIt) {
    // Directions of (0, 0, 0) leave some faces with pcurves that do not close: no exact patch,
    // but Open CASCADE still triangulates them.
    const io::CadImportResult r =
        io::importCadIsolated((kHostile / "direction-zero.stp").string(), {}, nullptr, testLimits());
    ASSERT_GT(r.report.meshFallbacks, 0u);
    ASSERT_EQ(r.scene.meshes.size(), r.report.meshFallbacks);
    for (const core::MeshObject& m : r.scene.meshes) {
        EXPECT_NE(m.name.find("face"), std::string::npos) << m.name;
        EXPECT_FALSE(m.mesh.faceIndices.empty());
        ASSERT_EQ(m.mesh.normals.size(), m.mesh.positions.size());
        for (const glm::dvec3& n : m.mesh.normals)
            EXPECT_NEAR(glm::length(n), 1.0, 1e-9);
        const bool said = std::any_of(r.report.warnings.begin(), r.report.warnings.end(),
                                      [&](const std::string& w) {
                                          return w.rfind(m.name + ": kept as a mesh", 0) == 0;
                                      });
        EXPECT_TRUE(said) << m.name << " is named in a warning saying why";
    }
}
