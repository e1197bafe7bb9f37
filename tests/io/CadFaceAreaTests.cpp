// Every face's area against Open CASCADE's surface integral (BRepGProp), to 1e-6, on every CAD
// file the tests read: the solids Open CASCADE builds (trimmed curved faces among them: a sphere
// cut by a plane, a tube with a slot through its wall), each written as STEP and as IGES, the
// CATIA file of tests/data/cad and the bracket of scenes/. A hole imported at the wrong radius,
// or a face trimmed by the wrong loop, changes one face's area where the whole shape's barely
// moves. Faces are compared as sorted lists of areas (the file's order and ours may differ).
#include "CadTestSupport.h"
#include "TempDir.h"

#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <algorithm>
#include <cstdio>

using namespace cad_tests;
using test_support::TempDir;

namespace {

constexpr double kFaceTolerance = 1e-6; // relative, per face
constexpr double kChord = 1e-7;         // the test's own area: chords this close to the curves
constexpr int kSteps = 48;              // ... and a grid this fine per knot span

std::vector<double> openCascadeFaceAreas(const TopoDS_Shape& shape) {
    std::vector<double> areas;
    for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
        GProp_GProps props;
        BRepGProp::SurfaceProperties(TopoDS::Face(f.Current()), props, 1e-12);
        areas.push_back(props.Mass());
    }
    std::sort(areas.begin(), areas.end());
    return areas;
}

// The file read by both; every face kept, and each face's area Open CASCADE's.
void expectEveryFaceArea(const std::string& path, const std::string& what) {
    SCOPED_TRACE(what);
    const std::vector<double> theirs = openCascadeFaceAreas(readWithOpenCascade(path));
    const io::CadImportResult r = io::importCad(path);
    for (const std::string& w : r.report.warnings)
        ADD_FAILURE() << w;
    std::vector<double> ours;
    for (const core::PatchObject& p : r.scene.patches)
        ours.push_back(patchArea(p, kChord, kSteps));
    std::sort(ours.begin(), ours.end());
    ASSERT_EQ(ours.size(), theirs.size()) << "faces kept";
    double worst = 0;
    for (size_t k = 0; k < ours.size(); ++k) {
        const double relative = std::abs(ours[k] - theirs[k]) / theirs[k];
        worst = std::max(worst, relative);
        EXPECT_LT(relative, kFaceTolerance)
            << "a face of area " << theirs[k] << " (Open CASCADE) is " << ours[k] << " here";
    }
    std::printf("FACE AREAS %s: %zu faces, worst relative %.2e\n", what.c_str(), ours.size(), worst);
}

} // namespace

TEST(CadFaceAreas, EveryFaceOfEverySolidIsOpenCascadesInStepAndIges) {
    const TempDir dir;
    const std::pair<const char*, TopoDS_Shape> solids[] = {
        {"block", drilledBlock()}, {"sphere", sphere()},          {"torus", torus()},
        {"cut-sphere", cutSphere()}, {"slotted-tube", slottedTube()},
        // Discs: a circle filling its plane's domain, whose control points all lie on the
        // domain's edges (once taken for the untrimmed square).
        {"rod", BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, -40, 0), gp_Dir(1, 0, 0)), 4, 25).Shape()}};
    for (const auto& [name, shape] : solids) {
        expectEveryFaceArea(writeStep(shape, dir.file(std::string(name) + ".step")), std::string(name) + " STEP");
        expectEveryFaceArea(writeIges(shape, dir.file(std::string(name) + ".igs")), std::string(name) + " IGES");
    }
}

TEST(CadFaceAreas, CurvedFacesCutByPlanesAndSlotsAreTrimmedWhereTheCutIs) {
    // The cut sphere's spherical face: the sphere's area less the cap above z = 13, 2 pi r h
    // with h = 18 - 13 = 5; the tube's outer face: 2 pi 10 30 less the slot's part of it.
    const TempDir dir;
    const io::CadImportResult r = io::importCad(writeStep(cutSphere(), dir.file("cut.step")));
    ASSERT_EQ(r.scene.patches.size(), 2u);
    std::vector<double> areas;
    for (const core::PatchObject& p : r.scene.patches)
        areas.push_back(patchArea(p, kChord, kSteps));
    std::sort(areas.begin(), areas.end());
    const double pi = 3.14159265358979323846;
    EXPECT_NEAR(areas[1] / (4 * pi * 64 - 2 * pi * 8 * 5), 1.0, kFaceTolerance); // the sphere
    EXPECT_NEAR(areas[0] / (pi * (64 - 9)), 1.0, kFaceTolerance); // the disc: radius^2 = 8^2 - 3^2
    size_t trimmed = 0;
    const io::CadImportResult tube = io::importCad(writeStep(slottedTube(), dir.file("tube.step")));
    for (const core::PatchObject& p : tube.scene.patches)
        trimmed += !p.trims.empty();
    EXPECT_GE(trimmed, 2u) << "both walls carry the slot as a loop";
}

TEST(CadFaceAreas, FilesOtherSystemsWroteAndTheBundledBracket) {
    expectEveryFaceArea(std::string(PATCHWORK_SOURCE_DIR) + "/tests/data/cad/xr2-ct-214_l-bracket.stp",
                        "CATIA V5 l-bracket");
    expectEveryFaceArea(std::string(PATCHWORK_SCENES_DIR) + "/bracket.step", "bracket.step");
    expectEveryFaceArea(std::string(PATCHWORK_SCENES_DIR) + "/bracket.igs", "bracket.igs");
}
