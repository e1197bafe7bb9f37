// OBJ free-form reading and writing: every bundled scene through OBJ and back bit for bit, files
// written by hand against analytic truth (a rational cylinder, a two-segment Bezier on a plane,
// trim loops made of curve ranges, some run backwards), and every malformed input refused with
// FILE:LINE and the reason.
#include "patchwork/io/ObjFile.h"

#include "patchwork/core/Evaluator.h"
#include "patchwork/core/S3dReader.h"
#include "patchwork/core/Text.h"
#include "patchwork/core/Trim.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <filesystem>

namespace {

// The face corners of a mesh, in order: equal for equal geometry however vertices are shared.
std::vector<glm::dvec3> corners(const core::Mesh& m) {
    if (m.kind == core::Mesh::Kind::Polyline)
        return m.positions;
    std::vector<glm::dvec3> out;
    for (uint32_t i : m.faceIndices)
        out.push_back(m.positions[i]);
    return out;
}

std::string errorOf(const std::string& text) {
    try {
        io::readObj(text, "bad.obj");
    } catch (const core::Error& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(ObjFile, EveryBundledSceneGoesThroughObjAndBackExactly) {
    int scenes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(PATCHWORK_SCENES_DIR)) {
        if (entry.path().extension() != ".s3d")
            continue;
        ++scenes;
        const core::Scene original = core::readS3dFile(entry.path().string()).scene;
        const std::string text = io::writeObj(original);
        const io::ObjReadResult back = io::readObj(text, "round-trip.obj");
        EXPECT_TRUE(back.warnings.empty()) << entry.path() << ": " << back.warnings.front();
        ASSERT_EQ(back.scene.patches.size(), original.patches.size()) << entry.path();
        for (size_t i = 0; i < original.patches.size(); ++i) {
            EXPECT_TRUE(back.scene.patches[i].surface == original.patches[i].surface) << entry.path() << " " << i;
            EXPECT_TRUE(back.scene.patches[i].trims == original.patches[i].trims) << entry.path() << " " << i;
            EXPECT_EQ(back.scene.patches[i].name, original.patches[i].name);
        }
        ASSERT_EQ(back.scene.meshes.size(), original.meshes.size()) << entry.path();
        for (size_t i = 0; i < original.meshes.size(); ++i)
            EXPECT_EQ(corners(back.scene.meshes[i].mesh), corners(original.meshes[i].mesh));
        EXPECT_EQ(io::writeObj(back.scene), text) << "writing is a fixed point: " << entry.path();
    }
    EXPECT_GE(scenes, 10);
}

TEST(ObjFile, ARationalCylinderQuarterIsExact) {
    // deg 2 x 1: a quarter circle of radius 2 (middle weight sqrt(1/2)) swept along z.
    const std::string text = R"(# quarter cylinder
v 2 0 0 1
v 2 2 0 0.70710678118654757
v 0 2 0 1
v 2 0 3
v 2 2 3 0.70710678118654757
v 0 2 3
o Quarter \
cylinder
cstype rat bspline
deg 2 1
surf 0 1 0 1 1 2 3 4/1 5/2/3 6//1
parm u 0 0 0 1 1 1
parm v 0 0 1 1
end
)";
    const io::ObjReadResult r = io::readObj(text, "cylinder.obj");
    ASSERT_EQ(r.scene.patches.size(), 1u);
    EXPECT_EQ(r.scene.patches[0].name, "Quarter cylinder");
    const core::BSplineSurface& s = r.scene.patches[0].surface;
    ASSERT_TRUE(s.isRational());
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 4; ++j) {
            const glm::dvec3 p = core::evaluate(core::EvaluatorKind::DeBoor, s, i / 20.0, j / 4.0).position;
            EXPECT_NEAR(std::hypot(p.x, p.y), 2.0, 1e-14);
            EXPECT_NEAR(p.z, 3.0 * j / 4.0, 1e-14);
        }
}

TEST(ObjFile, BezierSegmentsFollowTheirBreakpointsAndASurfRangeIsTakenExactly) {
    // Two bicubic Bezier segments in u (7 x 4 points) on the plane z = x + 2y.
    std::string text = "cstype bezier\ndeg 3 3\n";
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 7; ++i) {
            const double x = i + 0.3 * j * j, y = j + 0.1 * i * i;
            text += core::cat("v ", x, " ", y, " ", x + 2 * y, "\n");
        }
    text += "surf 0 2 0 1";
    for (int k = 1; k <= 28; ++k)
        text += core::cat(" ", k);
    text += "\nparm u 0 1 2\nparm v 0 1\nend\n";
    text += "surf 0.5 1.5 0.25 1 -28 -27 -26 -25 -24 -23 -22 -21 -20 -19 -18 -17 -16 -15 -14 "
            "-13 -12 -11 -10 -9 -8 -7 -6 -5 -4 -3 -2 -1\nparm u 0 1 2\nparm v 0 1\nend\n";
    const io::ObjReadResult r = io::readObj(text, "bezier.obj");
    ASSERT_EQ(r.scene.patches.size(), 2u);
    const core::BSplineSurface& whole = r.scene.patches[0].surface;
    const core::BSplineSurface& part = r.scene.patches[1].surface;
    EXPECT_EQ(whole.count(core::ParamDir::U), 7);
    EXPECT_EQ(whole.domain(core::ParamDir::U), std::make_pair(0.0, 2.0));
    EXPECT_EQ(part.domain(core::ParamDir::U), std::make_pair(0.5, 1.5));
    EXPECT_EQ(part.domain(core::ParamDir::V), std::make_pair(0.25, 1.0));
    EXPECT_EQ(core::evaluate(core::EvaluatorKind::Basis, whole, 2, 1).position, whole.point(6, 3));
    for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j) {
            const double u = 0.5 + i / 10.0, v = 0.25 + 0.75 * j / 10.0;
            const glm::dvec3 p = core::evaluate(core::EvaluatorKind::Basis, whole, u, v).position;
            EXPECT_NEAR(p.z, p.x + 2 * p.y, 1e-12); // affine invariance
            EXPECT_NEAR(glm::length(core::evaluate(core::EvaluatorKind::Basis, part, u, v).position - p), 0, 1e-12);
        }
}

TEST(ObjFile, TrimLoopsAreMadeOfCurveRangesInEitherDirection) {
    const std::string text = R"(v 0 0 0
v 1 0 0
v 0 1 0
v 1 1 0
cstype bspline
deg 1
vp 0.1 0.1
vp 0.9 0.1
vp 0.9 0.9
vp 0.1 0.9
vp 0.1 0.1
curv2 1 2 3 4 5
parm u 0 0 1 2 3 4 4
end
cstype rat bspline
deg 2
vp 0.7 0.5 1
vp 0.7 0.7 0.70710678118654757
vp 0.5 0.7 1
vp 0.3 0.7 0.70710678118654757
vp 0.3 0.5 1
vp 0.3 0.3 0.70710678118654757
vp 0.5 0.3 1
vp 0.7 0.3 0.70710678118654757
vp 0.7 0.5 1
curv2 6 7 8 9 10 11 12 13 14
parm u 0 0 0 1 1 2 2 3 3 4 4 4
end
cstype bspline
deg 1 1
surf 0 1 0 1 1 2 3 4
parm u 0 0 1 1
parm v 0 0 1 1
trim 0 2.5 1 2.5 4 1
hole 4 0 2
end
)";
    const io::ObjReadResult r = io::readObj(text, "trimmed.obj");
    ASSERT_EQ(r.scene.patches.size(), 1u);
    const auto& loops = r.scene.patches[0].trims;
    ASSERT_EQ(loops.size(), 2u);
    EXPECT_EQ(loops[0].kind, core::TrimLoop::Kind::Outer);
    EXPECT_EQ(loops[0].curves.size(), 2u); // the square in two pieces, split mid-side
    EXPECT_EQ(loops[1].kind, core::TrimLoop::Kind::Hole);
    EXPECT_GT(core::trimLoopSignedArea(loops[0]), 0);
    EXPECT_NEAR(core::trimLoopSignedArea(loops[0]), 0.64, 1e-12);
    EXPECT_LT(core::trimLoopSignedArea(loops[1]), 0) << "the hole's curve runs backwards";
    const core::TrimRegion region(loops, 0, 1, 0, 1);
    EXPECT_TRUE(region.contains(0.15, 0.5));  // inside the square, outside the circle
    EXPECT_FALSE(region.contains(0.5, 0.5));  // in the hole
    EXPECT_FALSE(region.contains(0.05, 0.5)); // outside the square
    EXPECT_NEAR(glm::length(loops[0].curves[0].end() - glm::dvec2(0.5, 0.9)), 0, 1e-15);
}

TEST(ObjFile, CurvesInSpaceGoThroughObjExactlyAndARangeIsTakenExactly) {
    core::Scene scene;
    scene.addCurve(core::NurbsCurve({2, {0, 0, 0, 1, 1, 1}, {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {1, 0.70710678118654757, 1}}), "Arc");
    scene.addCurve(core::NurbsCurve({3, {0, 0, 0, 0, 0.3, 1, 1, 1, 1}, {{0, 0, 0}, {1, 2, 0}, {2, -1, 1}, {3, 1, 0}, {4, 0, 2}}, {}}), "Rail");
    const std::string text = io::writeObj(scene);
    const io::ObjReadResult back = io::readObj(text, "curves.obj");
    ASSERT_EQ(back.scene.curves.size(), 2u);
    EXPECT_TRUE(back.scene.curves == scene.curves);
    EXPECT_EQ(io::writeObj(back.scene), text);
    // A curv over part of its knots' domain is that part, exactly.
    const io::ObjReadResult part = io::readObj(
        "v 0 0 0\nv 1 2 0\nv 2 -1 1\nv 3 1 0\nv 4 0 2\ncstype bspline\ndeg 3\ncurv 0.2 0.7 1 2 3 4 5\n"
        "parm u 0 0 0 0 0.3 1 1 1 1\nend\n", "part.obj");
    ASSERT_EQ(part.scene.curves.size(), 1u);
    const core::NurbsCurve& piece = part.scene.curves[0].curve;
    EXPECT_EQ(piece.domain(), std::make_pair(0.2, 0.7));
    for (int s = 0; s <= 20; ++s) {
        const double t = 0.2 + 0.5 * s / 20;
        EXPECT_NEAR(glm::length(piece.evaluate(t) - scene.curves[1].curve.evaluate(t)), 0, 1e-13);
    }
}

TEST(ObjFile, PolygonsAndLinesBecomeMeshes) {
    const io::ObjReadResult r = io::readObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\ng quad\nf 1 2 3 4\n"
                                            "g tris\nf 1 2 3\nf -4 -2 -1\nl 1 2 3 1\n",
                                            "mesh.obj");
    ASSERT_EQ(r.scene.meshes.size(), 3u);
    EXPECT_EQ(r.scene.meshes[0].name, "quad");
    EXPECT_EQ(r.scene.meshes[0].mesh.kind, core::Mesh::Kind::Polygons);
    EXPECT_EQ(r.scene.meshes[1].mesh.kind, core::Mesh::Kind::Triangles);
    EXPECT_EQ(r.scene.meshes[1].mesh.faceSizes.size(), 2u);
    EXPECT_EQ(r.scene.meshes[1].mesh.positions.size(), 4u); // shared, not repeated
    EXPECT_EQ(r.scene.meshes[2].mesh.kind, core::Mesh::Kind::Polyline);
    EXPECT_EQ(r.scene.meshes[2].mesh.positions.size(), 4u);
}

TEST(ObjFile, MalformedFilesNameTheLineAndTheReason) {
    const std::string square = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
    const std::string bspline = "cstype bspline\ndeg 1 1\n";
    const std::string knots = "parm u 0 0 1 1\nparm v 0 0 1 1\n";
    struct Case {
        std::string text, expected;
    } cases[] = {
        {square + bspline + "surf 0 1 0 1 1 2 3 9\n" + knots + "end\n",
         "bad.obj:7: v index 9 does not exist (4 v(s) so far)"},
        {square + bspline + "surf 0 1 0 1 1 2 3\n" + knots + "end\n",
         "bad.obj:7: surf has 3 control vertices; parm u, parm v and deg 1 1 need 2 x 2 = 4"},
        {square + "cstype taylor\ndeg 1 1\nsurf 0 1 0 1 1 2 3 4\nend\n",
         "bad.obj:7: cstype taylor is not supported (bezier and bspline are)"},
        {square + bspline + "surf 0 1 0 1 1 2 3 4\n" + knots, "bad.obj:7: the surf block has no 'end'"},
        {square + bspline + "surf 0 1 0 1 1 2 3 4\n" + knots + "trim 0 1 1\nend\n",
         "bad.obj:10: curv2 index 1 does not exist (0 curv2(s) so far)"},
        {square + bspline + "surf 0 1 0 1 1 2 3 4\nparm u 0 1 0 1\nparm v 0 0 1 1\nend\n",
         "bad.obj:8: surf (line 7): knot vector u decreases at index 2"},
        {square + bspline + "surf 0 1 0 1 1 2 3 4\n" + knots + "v 0 0 0\nend\n",
         "bad.obj:10: 'v' inside the surf block begun at line 7 (is its 'end' missing?)"},
        {square + bspline + "surf 0 2 0 1 1 2 3 4\n" + knots + "end\n",
         "bad.obj:7: surf range [0, 2] x [0, 1] is not inside the knots' domain [0, 1] x [0, 1]"},
        {square + "surf 0 1 0 1 1 2 3 4\nend\n", "bad.obj:5: surf before any cstype"},
        {"v 0 0 zero\n", "bad.obj:1: 'zero' is not a finite number (v)"},
        {square + "cstype bspline\ndeg 1\nvp 0 0\nvp 1 1\ncurv2 1 2\nparm u 0 0 1 1\nend\n" + "deg 1 1\nsurf 0 1 0 1 1 2 3 4\n" +
             knots + "trim 0 1 1\nend\n",
         "bad.obj:16: trim loop is open: curve 1 ends at (1, 1)"},
    };
    for (const Case& c : cases) {
        const std::string error = errorOf(c.text);
        EXPECT_EQ(error.substr(0, c.expected.size()), c.expected) << c.text;
    }
    // Unknown statements are left out with a warning naming the line, once per keyword.
    const io::ObjReadResult r = io::readObj("frobnicate 1\nfrobnicate 2\n", "odd.obj");
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0], "odd.obj:1: 'frobnicate' statements are not read (left out)");
}

TEST(ObjFile, ADegreePastTheIntegersIsRefusedNamingTheLine) {
    // Found by the OBJ fuzzer: the number was cast to int before it was checked (undefined).
    for (const char* deg : {"deg 1e300", "deg 3 -1e19", "deg 2.5", "deg nan"}) {
        const std::string text = std::string("cstype bspline\n") + deg + "\n";
        try {
            io::readObj(text, "deg.obj");
            ADD_FAILURE() << deg << " was read";
        } catch (const core::Error& e) {
            EXPECT_NE(std::string(e.what()).find("deg.obj:2"), std::string::npos) << e.what();
        }
    }
}
