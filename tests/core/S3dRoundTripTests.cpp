// read(write(s)) == s bit for bit, and write(read(f)) is a fixed point, for every scene.
#include "patchwork/core/S3dReader.h"
#include "patchwork/core/S3dWriter.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <filesystem>

using namespace core;

namespace {

std::vector<std::string> sceneFiles() {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(PATCHWORK_SCENES_DIR))
        if (e.path().extension() == ".s3d")
            files.push_back(e.path().string());
    files.push_back(std::string(PATCHWORK_TEST_DATA_DIR) + "/pooh-13k-triangles.s3d");
    std::sort(files.begin(), files.end());
    return files;
}

} // namespace

TEST(S3dRoundTrip, EverySceneReadsBackIdentically) {
    const auto files = sceneFiles();
    ASSERT_GE(files.size(), 5u);
    for (const auto& file : files) {
        SCOPED_TRACE(file);
        const S3dReadResult first = readS3dFile(file);
        EXPECT_TRUE(first.warnings.empty()) << first.warnings.front();
        const std::string text = writeS3d(first.scene);
        const S3dReadResult second = readS3d(text, "written");
        EXPECT_TRUE(second.scene == first.scene);
        EXPECT_EQ(writeS3d(second.scene), text); // the writer's output is a fixed point
    }
}

TEST(S3dRoundTrip, CurvesInSpaceReadBackBitForBit) {
    // A rational quarter circle (default knots: clamped uniform) and a named cubic.
    const std::string text = "N 2 3 0\nv 1 0 0 1\nv 1 1 0 0.70710678118654757\nv 0 1 0 1\nE 0 0 0\n"
                             "#@name Rail\nN 3 5 0\nk 0 0 0 0 0 0.3 1 1 1 1\nv 0 0 0\nv 1 2 0\nv 2 -1 1\n"
                             "v 3 1 0\nv 4 0 2\nE 0 0 0\n";
    const S3dReadResult r = readS3d(text, "curves.s3d");
    ASSERT_EQ(r.scene.curves.size(), 2u);
    const NurbsCurve& arc = r.scene.curves[0].curve;
    EXPECT_TRUE(arc.isRational());
    for (int i = 0; i <= 10; ++i) // on the unit circle
        EXPECT_NEAR(glm::length(arc.evaluate(i / 10.0)), 1.0, 1e-15);
    EXPECT_EQ(r.scene.curves[1].name, "Rail");
    EXPECT_EQ(r.scene.curves[1].curve.knots()[4], 0.3);
    const std::string written = writeS3d(r.scene);
    const S3dReadResult back = readS3d(written, "written");
    EXPECT_TRUE(back.scene == r.scene);
    EXPECT_EQ(writeS3d(back.scene), written);
}

TEST(S3dRoundTrip, AnOrthographicCameraReadsBackAsOne) {
    const S3dReadResult r = readS3d("C 0 1 7.5\nv 0 -10 0\nv 0 0 0\nv 0 0 1\nE 0 0 0\n", "ortho.s3d");
    ASSERT_TRUE(r.scene.camera);
    EXPECT_TRUE(r.scene.camera->orthographic());
    EXPECT_EQ(r.scene.camera->orthographicHeight, 7.5);
    const std::string written = writeS3d(r.scene);
    EXPECT_NE(written.find("C 0 1 7.5\n"), std::string::npos) << written;
    EXPECT_TRUE(readS3d(written, "written").scene == r.scene);
    EXPECT_THROW(readS3d("C 0 1 -2\nv 0 -10 0\nv 0 0 0\nv 0 0 1\nE 0 0 0\n", "bad.s3d"), Error);
}

TEST(S3dRoundTrip, SpecExampleLoadsAsDescribed) {
    const S3dReadResult r = readS3d(R"(# Patchwork s3d
d 0.7 0.7 0.2
s 1 1 1
g 40 0 0
T 3 3 0
k 0 0 0 0 0 0.5 1 1 1 1
k 1 0 0 0 0 1 1 1 1
v 0 0 0
v 1 0 0.5
v 2 0 0.5
v 3 0 0.5
v 4 0 0
v 0 1 0.5
v 1 1 1.5
v 2 1 1.5
v 3 1 1.5
v 4 1 0.5
v 0 2 0.5
v 1 2 1.5
v 2 2 1.5
v 3 2 1.5
v 4 2 0.5
v 0 3 0
v 1 3 0.5
v 2 3 0.5
v 3 3 0.5
v 4 3 0
E 0 0 0
C 40 0 0
v 2 -7 5
v 2 1.5 0.5
v 0 0 1
E 0 0 0
l 5 -5 10 1 1 1
)",
                                    "example.s3d");
    ASSERT_EQ(r.scene.patches.size(), 1u);
    const auto& p = r.scene.patches[0];
    EXPECT_EQ(p.surface.count(ParamDir::U), 5);
    EXPECT_EQ(p.surface.count(ParamDir::V), 4);
    EXPECT_EQ(p.surface.point(1, 1), glm::dvec3(1, 1, 1.5)); // u index fastest
    EXPECT_EQ(p.material.diffuse, glm::dvec3(0.7, 0.7, 0.2));
    EXPECT_EQ(p.material.phongExponent, 40);
    ASSERT_TRUE(r.scene.camera.has_value());
    EXPECT_EQ(r.scene.camera->eye, glm::dvec3(2, -7, 5));
    EXPECT_EQ(r.scene.camera->fovyDegrees, 40);
    ASSERT_EQ(r.scene.lights.size(), 1u);
    EXPECT_EQ(r.scene.lights[0].color, glm::dvec3(1, 1, 1));
}

TEST(S3dRoundTrip, TrimLoopsOfTheSpecExampleLoadAndRoundTripBitForBit) {
    // docs/s3d.md, "Trim loops": a plate with an exact rational circle hole of radius 0.25.
    const std::string text = "T 1 1 0\nk 0 0 0 1 1\nk 1 0 0 1 1\nv -2 -2 0\nv 2 -2 0\nv -2 2 0\n"
                             "v 2 2 0\nU 1 1 0\nQ 2 9 0\n"
                             "k 2 0 0 0 0.25 0.25 0.5 0.5 0.75 0.75 1 1 1\n"
                             "p 0.75 0.5 1\np 0.75 0.25 0.70710678118654757\np 0.5 0.25 1\n"
                             "p 0.25 0.25 0.70710678118654757\np 0.25 0.5 1\n"
                             "p 0.25 0.75 0.70710678118654757\np 0.5 0.75 1\n"
                             "p 0.75 0.75 0.70710678118654757\np 0.75 0.5 1\nE 0 0 0\n"
                             "T 1 1 0\nk 0 0 0 1 1\nk 1 0 0 1 1\nv 3 0 0\nv 4 0 0\nv 3 1 0\nv 4 1 0\n"
                             "U 0 1 0\nQ 1 4 0\np 0.1 0.1\np 0.9 0.1\np 0.5 0.9\np 0.1 0.1\n"
                             "U 1 1 0\nQ 3 4 0\np 0.4 0.3\np 0.6 0.3\np 0.5 0.5\np 0.4 0.3\nE 0 0 0\n";
    const auto read = readS3d(text, "trims.s3d");
    ASSERT_EQ(read.scene.patches.size(), 2u);
    const auto& plate = read.scene.patches[0];
    ASSERT_EQ(plate.trims.size(), 1u);
    EXPECT_EQ(plate.trims[0].kind, TrimLoop::Kind::Hole);
    ASSERT_EQ(plate.trims[0].curves.size(), 1u);
    const TrimCurve& hole = plate.trims[0].curves[0];
    EXPECT_EQ(hole.degree, 2);
    EXPECT_EQ(hole.weights.size(), 9u);
    for (double t : {0.0, 0.1, 0.37, 0.5, 0.9})
        EXPECT_NEAR(glm::length(hole.evaluate(t) - glm::dvec2(0.5)), 0.25, 1e-15);
    const auto& second = read.scene.patches[1];
    ASSERT_EQ(second.trims.size(), 2u);
    EXPECT_EQ(second.trims[0].kind, TrimLoop::Kind::Outer);
    EXPECT_EQ(second.trims[1].curves[0].knots, core::clampedUniformTrimKnots(3, 4)); // no 'k'
    EXPECT_TRUE(read.warnings.empty()) << read.warnings.front();
    // Written and read again: the same scene, to the bit.
    const std::string written = writeS3d(read.scene);
    const auto again = readS3d(written, "again.s3d");
    EXPECT_EQ(again.scene, read.scene);
    EXPECT_EQ(writeS3d(again.scene), written);
}

TEST(S3dRoundTrip, CountLineGivesClampedUniformBezier) {
    std::string text = "T 3 3 0\nc 4 4 0\n";
    for (int k = 0; k < 16; ++k)
        text += "v " + std::to_string(k % 4) + " " + std::to_string(k / 4) + " 0\n";
    text += "E 0 0 0\n";
    const S3dReadResult r = readS3d(text, "bezier.s3d");
    ASSERT_EQ(r.scene.patches.size(), 1u);
    EXPECT_EQ(r.scene.patches[0].surface.knots(ParamDir::U), clampedUniformKnots(3, 4));
}

TEST(S3dRoundTrip, LexicalRules) {
    // CRLF, trailing comments, '+' signs, exponents, tabs, header fields that are not used.
    const std::string text = "# comment\r\n\r\nd 0.5 +0.25 2.5e-1 # grey\r\n"
                             "P 0 0 0\r\nv 0 0 0\r\nv\t1 0 0\r\nv 0 1 -1.5E+0\r\nE 0 0 0\r\n";
    const S3dReadResult r = readS3d(text, "lex.s3d");
    ASSERT_EQ(r.scene.meshes.size(), 1u);
    EXPECT_EQ(r.scene.meshes[0].mesh.positions[2], glm::dvec3(0, 1, -1.5));
    EXPECT_EQ(r.scene.meshes[0].material.diffuse, glm::dvec3(0.5, 0.25, 0.25));
}

TEST(S3dRoundTrip, RationalPatchesMeshesPolylinesAndNamesSurvive) {
    const std::string text = "a 0.2 0.2 0.2\nr 0.5 0 0\n#@name Curved\nT 1 1 0\nk 0 0 0 1 1\n"
                             "k 1 0 0 1 1\nv 0 0 0 1\nv 1 0 0 2\nv 0 1 0 0.5\nv 1 1 1 1\nE 0 0 0\n"
                             "M 3 1 0\nn 0 0 1\nv 0 0 0\nn 0 0 1\nv 1 0 0\nn 0 0 1\nv 0 1 0\n"
                             "f 0 1 2\nE 0 0 0\nL 3 2 0\nv 0 0 0\nv 1 1 1\nv 2 0 0\nE 0 0 0\n";
    const S3dReadResult r = readS3d(text, "mix.s3d");
    ASSERT_EQ(r.scene.patches.size(), 1u);
    EXPECT_EQ(r.scene.patches[0].name, "Curved");
    EXPECT_TRUE(r.scene.patches[0].surface.isRational());
    EXPECT_EQ(r.scene.patches[0].material.reflectance, 0.5);
    ASSERT_EQ(r.scene.meshes.size(), 2u);
    EXPECT_EQ(r.scene.meshes[0].mesh.kind, Mesh::Kind::Triangles);
    EXPECT_EQ(r.scene.meshes[1].mesh.kind, Mesh::Kind::Polyline);
    const S3dReadResult again = readS3d(writeS3d(r.scene), "again.s3d");
    EXPECT_TRUE(again.scene == r.scene);
}

TEST(S3dRoundTrip, AwkwardDoublesSurviveBitForBit) {
    Scene s;
    SurfaceData d = BSplineSurface().data();
    d.points[5] = {0.1 + 0.2, 1.0 / 3.0, -5e-324};
    d.points[6] = {1e300, -2.2250738585072014e-308, 123456789.123456789};
    s.addPatch(BSplineSurface(d), Material{}, "awkward");
    const Scene back = readS3d(writeS3d(s), "awkward.s3d").scene;
    EXPECT_TRUE(back == s);
    EXPECT_EQ(back.patches[0].surface.point(1, 1), d.points[5]);
}

TEST(S3dRoundTrip, ConsecutivePolygonsGroupIntoOneMesh) {
    const S3dReadResult r =
        readS3dFile(std::string(PATCHWORK_TEST_DATA_DIR) + "/pooh-13k-triangles.s3d");
    ASSERT_EQ(r.scene.meshes.size(), 1u);
    EXPECT_EQ(r.scene.meshes[0].mesh.faceSizes.size(), 13314u);
    EXPECT_EQ(r.scene.meshes[0].mesh.normals.size(), r.scene.meshes[0].mesh.positions.size());
}

TEST(S3dRoundTrip, TriangularBezierBlocksAreSkippedWithAWarning) {
    const S3dReadResult r = readS3d(
        "P 3 0 0\nv 0 0 0\nv 1 0 0\nv 0 1 0\nE 0 0 0\nB 3 2 0\nv 0 0 0\nE 0 0 0\n", "tri.s3d");
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].rfind("tri.s3d:6: ", 0), 0u) << r.warnings[0];
    EXPECT_EQ(r.scene.meshes.size(), 1u);
}

TEST(S3dRoundTrip, NamesWithControlCharactersRoundTrip) {
    // Found by the fuzzer: a vertical tab in a name came back as a space.
    Scene s;
    s.addPatch(BSplineSurface(), Material{}, "a\vb\tc  ");
    const Scene once = readS3d(writeS3d(s), "names.s3d").scene;
    EXPECT_EQ(once.patches[0].name, "a b c");
    EXPECT_TRUE(readS3d(writeS3d(once), "again.s3d").scene == once);
    const Scene read = readS3d("#@name \v x\v\r\nT 1 1 0\nc 2 2 0\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                               "v 1 1 0\nE 0 0 0\n",
                               "vt.s3d")
                           .scene;
    EXPECT_EQ(read.patches[0].name, "x");
    EXPECT_TRUE(readS3d(writeS3d(read), "again.s3d").scene == read);
}

TEST(S3dTrims, CrossingLoopsLoadWithAWarningNamingBothLines) {
    const std::string text = "T 1 1 0\nk 0 0 0 1 1\nk 1 0 0 1 1\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                             "U 1 1 0\nQ 1 5 0\np 0.2 0.2\np 0.2 0.6\np 0.6 0.6\np 0.6 0.2\np 0.2 0.2\n"
                             "U 1 1 0\nQ 1 5 0\np 0.4 0.4\np 0.4 0.8\np 0.8 0.8\np 0.8 0.4\np 0.4 0.4\n"
                             "E 0 0 0\n";
    const auto read = readS3d(text, "crossing.s3d");
    ASSERT_EQ(read.scene.patches.size(), 1u);
    EXPECT_EQ(read.scene.patches[0].trims.size(), 2u); // kept: the user's data, not ours to drop
    ASSERT_EQ(read.warnings.size(), 1u);
    EXPECT_NE(read.warnings[0].find("crossing.s3d:15"), std::string::npos) << read.warnings[0];
    EXPECT_NE(read.warnings[0].find("line 8"), std::string::npos) << read.warnings[0];
}

TEST(S3dRoundTrip, AnEdgeToleranceBelongsToTheNextPatchOnlyAndReadsBackBitForBit) {
    const std::string patch = "T 1 1 0\nk 0 0 0 1 1\nk 1 0 0 1 1\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nE 0 0 0\n";
    const std::string mesh = "M 3 1 0\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\nE 0 0 0\n";
    // A CAD file's stated accuracy of a face's trims, before its patch; a mesh between drops it.
    const S3dReadResult r = readS3d("#@edge-tolerance 0.0019317\n" + patch + "#@edge-tolerance 1e-3\n" +
                                        mesh + patch, "tolerances.s3d");
    ASSERT_EQ(r.scene.patches.size(), 2u);
    EXPECT_EQ(r.scene.patches[0].edgeTolerance, 0.0019317);
    EXPECT_EQ(r.scene.patches[1].edgeTolerance, 0.0);
    const std::string written = writeS3d(r.scene);
    EXPECT_TRUE(readS3d(written, "written").scene == r.scene);
    EXPECT_NE(written.find("#@edge-tolerance "), std::string::npos);
    // Not a number >= 0: refused, naming the line and the field.
    for (const char* bad : {"#@edge-tolerance -1\n", "#@edge-tolerance x\n", "#@edge-tolerance nan\n"}) {
        try {
            readS3d(bad + patch, "bad.s3d");
            ADD_FAILURE() << bad;
        } catch (const Error& e) {
            EXPECT_EQ(e.line(), 1) << bad;
            EXPECT_NE(e.message().find("edge tolerance"), std::string::npos) << e.message();
        }
    }
}

TEST(S3dRoundTrip, TheRenderSizeReadsBackAndBadOnesAreRefusedWithTheLine) {
    const std::string camera = "C 40 0 0\nv 0 -5 0\nv 0 0 0\nv 0 0 1\nE 0 0 0\n";
    const S3dReadResult r = readS3d("#@render-size 1920 1080\n" + camera, "sized.s3d");
    ASSERT_TRUE(r.scene.renderSize);
    EXPECT_EQ(r.scene.renderSize->width, 1920);
    EXPECT_EQ(r.scene.renderSize->height, 1080);
    EXPECT_TRUE(readS3d(writeS3d(r.scene), "written").scene == r.scene);
    EXPECT_FALSE(readS3d(camera, "unsized.s3d").scene.renderSize);
    for (const char* bad : {"#@render-size 0 10\n", "#@render-size 10\n", "#@render-size 10 20 30\n",
                            "#@render-size 16385 10\n", "#@render-size a b\n",
                            "#@render-size 10 10\n#@render-size 20 20\n"}) {
        try {
            readS3d(bad + camera, "bad.s3d");
            ADD_FAILURE() << bad;
        } catch (const Error& e) {
            EXPECT_EQ(e.field(), "render size") << bad;
            EXPECT_GE(e.line(), 1);
        }
    }
}
