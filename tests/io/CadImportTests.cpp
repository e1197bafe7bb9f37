// STEP and IGES import against Open CASCADE as the peer: solids it builds (a block with a
// drilled hole, a sphere, a torus) written by its writers, read by Patchwork; areas of the
// trimmed tessellation against Open CASCADE's own surface integrals, normals out of the solid
// by its point classifier, units kept, bad files refused with their name.
#include "CadTestSupport.h"
#include "TempDir.h"

#include "patchwork/io/CadImport.h"
#include "patchwork/io/CadImportProcess.h"
#include "patchwork/tessellation/PatchTessellation.h"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <GProp_GProps.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <STEPControl_Controller.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <STEPControl_Writer.hxx>
#include <BRepBndLib.hxx>
#include <BRep_Builder.hxx>
#include <Bnd_Box.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Ax2.hxx>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <fstream>

using namespace cad_tests;
using test_support::TempDir;

TEST(CadImport, StepAndIgesSolidsKeepOpenCascadesAreas) {
    const TempDir dir;
    struct Solid {
        const char* name;
        TopoDS_Shape shape;
        size_t faces;
    };
    const Solid solids[] = {{"block", drilledBlock(), 7}, {"sphere", sphere(), 1}, {"torus", torus(), 1}};
    for (const Solid& solid : solids)
        for (bool step : {true, false}) {
            SCOPED_TRACE(std::string(solid.name) + (step ? " STEP" : " IGES"));
            const std::string path =
                step ? writeStep(solid.shape, dir.file(std::string(solid.name) + ".step"))
                     : writeIges(solid.shape, dir.file(std::string(solid.name) + ".igs"));
            const io::CadImportResult r = io::importCad(path);
            for (const std::string& w : r.report.warnings)
                ADD_FAILURE() << w;
            EXPECT_EQ(r.report.faces, solid.faces);
            EXPECT_EQ(r.scene.patches.size(), solid.faces);
            const double exact = area(solid.shape);
            const double ours = importedArea(r.scene);
            std::printf("AREA %s %s Open CASCADE %.6f Patchwork %.6f relative %.2e\n", solid.name,
                        step ? "STEP" : "IGES", exact, ours, std::abs(ours - exact) / exact);
            EXPECT_NEAR(ours / exact, 1.0, 1e-6);
        }
}

TEST(CadImport, NormalsPointOutOfTheSolid) {
    const TempDir dir;
    const TopoDS_Shape block = drilledBlock();
    const io::CadImportResult r = io::importCad(writeStep(block, dir.file("block.stp")));
    ASSERT_EQ(r.scene.patches.size(), 7u);
    BRepClass3d_SolidClassifier classify(block);
    for (const core::PatchObject& p : r.scene.patches) {
        const core::TriangleMesh m = tessellation::tessellatePatch(p, 4);
        ASSERT_FALSE(m.indices.empty()) << p.name;
        size_t checked = 0;
        for (size_t t = 0; t < m.indices.size(); t += 3 * 7) {
            // On the exact surface (chords of the drilled hole lie inside it), at a point of the
            // trimmed region: the parameters of a display triangle's centroid.
            const glm::dvec2 uv = (m.uvs[m.indices[t]] + m.uvs[m.indices[t + 1]] +
                                   m.uvs[m.indices[t + 2]]) / 3.0;
            const core::SurfacePoint sp =
                core::evaluate(core::EvaluatorKind::DeBoor, p.surface, uv.x, uv.y);
            const glm::dvec3 c = sp.position, n = glm::normalize(glm::cross(sp.du, sp.dv));
            const glm::dvec3 out = c + 0.05 * n, in = c - 0.05 * n;
            classify.Perform(gp_Pnt(out.x, out.y, out.z), 1e-7);
            EXPECT_EQ(classify.State(), TopAbs_OUT) << p.name;
            classify.Perform(gp_Pnt(in.x, in.y, in.z), 1e-7);
            EXPECT_EQ(classify.State(), TopAbs_IN) << p.name;
            ++checked;
        }
        EXPECT_GT(checked, 0u);
    }
}

TEST(CadImport, TheFilesLengthUnitIsKept) {
    const TempDir dir;
    const io::CadImportResult mm = io::importCad(writeStep(sphere(), dir.file("mm.step"), "MM"));
    const io::CadImportResult inch =
        io::importCad(writeStep(sphere(), dir.file("inch.step"), "INCH"));
    EXPECT_EQ(mm.report.lengthUnit, "MM");
    EXPECT_EQ(inch.report.lengthUnit, "INCH");
    ASSERT_EQ(inch.scene.patches.size(), 1u);
    ASSERT_EQ(mm.scene.patches.size(), 1u);
    // The same sphere, its coordinates in inches in the second file.
    const core::Bounds a = mm.scene.bounds(), b = inch.scene.bounds();
    EXPECT_NEAR(b.lo.x * 25.4, a.lo.x, 1e-6 * 70);
    EXPECT_NEAR(b.hi.z * 25.4, a.hi.z, 1e-6 * 70);
    const auto point = [](const core::Scene& s) {
        return core::evaluate(core::EvaluatorKind::DeBoor, s.patches[0].surface, 0.3, 0.4).position;
    };
    EXPECT_NEAR(glm::length(point(inch.scene) * 25.4 - point(mm.scene)), 0, 1e-6 * 70);
}

TEST(CadImport, AFileOpenCascadeCannotReadIsRefusedNamingIt) {
    const TempDir dir;
    const std::string path = dir.file("broken.step");
    std::ofstream(path) << "ISO-10303-21;\nHEADER;\nthis is not STEP\n";
    try {
        io::importCad(path);
        FAIL() << "no error";
    } catch (const core::Error& e) {
        EXPECT_EQ(e.kind(), core::ErrorKind::BadInput);
        EXPECT_NE(e.what(), nullptr);
        EXPECT_EQ(e.file(), path);
    }
    EXPECT_TRUE(io::isCadFile("a/B.STP"));
    EXPECT_FALSE(io::isCadFile("a/b.s3d"));
}

TEST(CadImport, NamesAndColoursComeFromTheDocument) {
    // A STEP file with a named, coloured product, as CAD systems write them (XDE).
    const TempDir dir;
    Handle(TDocStd_Document) doc;
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
    const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    const Handle(XCAFDoc_ColorTool) colours = XCAFDoc_DocumentTool::ColorTool(doc->Main());
    const TDF_Label ball = shapes->AddShape(sphere(), false);
    TDataStd_Name::Set(ball, "Ball");
    colours->SetColor(ball, Quantity_Color(0.8, 0.1, 0.1, Quantity_TOC_RGB), XCAFDoc_ColorSurf);
    STEPCAFControl_Writer writer;
    writer.SetColorMode(true);
    writer.SetNameMode(true);
    ASSERT_TRUE(writer.Transfer(doc, STEPControl_AsIs));
    const std::string path = dir.file("ball.step");
    ASSERT_EQ(writer.Write(path.c_str()), IFSelect_RetDone);
    const io::CadImportResult r = io::importCad(path);
    ASSERT_EQ(r.scene.patches.size(), 1u);
    EXPECT_NE(r.scene.patches[0].name.find("Ball"), std::string::npos) << r.scene.patches[0].name;
    const glm::dvec3 d = r.scene.patches[0].material.diffuse;
    EXPECT_NEAR(d.x, 0.8, 1e-3);
    EXPECT_NEAR(d.y, 0.1, 1e-3);
    EXPECT_NEAR(d.z, 0.1, 1e-3);
}

TEST(CadImport, NamesWithAnyCharactersComeThroughTheHelperUnchanged) {
    // Names as assemblies carry them (an instance path with '|', brackets, quotes, non-ASCII),
    // through STEP's encoding, Open CASCADE's document, and the helper's s3d hand-over.
    const std::string named = "component1_1|dipole1 (rev. \"B\") #2; 50% \xc3\xbc\xc3\xa9";
    const TempDir dir;
    Handle(TDocStd_Document) doc;
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
    const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    const TDF_Label ball = shapes->AddShape(sphere(), false);
    TDataStd_Name::Set(ball, TCollection_ExtendedString(named.c_str(), true)); // UTF-8
    STEPCAFControl_Writer writer;
    writer.SetNameMode(true);
    ASSERT_TRUE(writer.Transfer(doc, STEPControl_AsIs));
    const std::string path = dir.file("named.step");
    ASSERT_EQ(writer.Write(path.c_str()), IFSelect_RetDone);
    const io::CadImportResult here = io::importCad(path);
    const io::CadImportResult there = io::importCadIsolated(path);
    ASSERT_EQ(there.scene.patches.size(), 1u);
    EXPECT_EQ(there.scene.patches[0].name, here.scene.patches[0].name);
    EXPECT_EQ(there.scene.patches[0].name.rfind(named, 0), 0u) << there.scene.patches[0].name;
}

TEST(CadImport, AssemblyInstancesArePlacedByTheirLocations) {
    // One part (a sphere of radius 8 at the origin) used twice in an assembly, moved by +100 in x
    // and by +50 in z: written by Open CASCADE's XDE writer as product structure.
    const TempDir dir;
    Handle(TDocStd_Document) document;
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", document);
    const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(document->Main());
    const TDF_Label part = shapes->AddShape(BRepPrimAPI_MakeSphere(8).Shape(), false);
    TDataStd_Name::Set(part, "Ball");
    const TDF_Label assembly = shapes->NewShape();
    TDataStd_Name::Set(assembly, "Pair");
    for (const gp_Vec& offset : {gp_Vec(100, 0, 0), gp_Vec(0, 0, 50)}) {
        gp_Trsf move;
        move.SetTranslation(offset);
        shapes->AddComponent(assembly, part, TopLoc_Location(move));
    }
    shapes->UpdateAssemblies();
    const std::string path = dir.file("assembly.step");
    STEPCAFControl_Writer writer;
    ASSERT_TRUE(writer.Transfer(document, STEPControl_AsIs));
    ASSERT_EQ(writer.Write(path.c_str()), IFSelect_RetDone);

    const io::CadImportResult r = io::importCad(path);
    ASSERT_EQ(r.scene.patches.size(), 2u);
    int near = 0, far = 0; // the instance at z = 50 and the one at x = 100
    for (const core::PatchObject& p : r.scene.patches) {
        const glm::dvec3 probe =
            core::evaluate(core::EvaluatorKind::DeBoor, p.surface, 0.5, 0.5).position;
        const glm::dvec3 centre = probe.x > 50 ? glm::dvec3(100, 0, 0) : glm::dvec3(0, 0, 50);
        ++(probe.x > 50 ? far : near);
        const auto [u0, u1] = p.surface.domain(core::ParamDir::U);
        const auto [v0, v1] = p.surface.domain(core::ParamDir::V);
        for (int i = 0; i <= 12; ++i)
            for (int j = 0; j <= 12; ++j) {
                const glm::dvec3 q = core::evaluate(core::EvaluatorKind::DeBoor, p.surface,
                                                    u0 + (u1 - u0) * i / 12, v0 + (v1 - v0) * j / 12)
                                         .position;
                EXPECT_NEAR(glm::length(q - centre), 8.0, 1e-9);
            }
    }
    EXPECT_EQ(near, 1);
    EXPECT_EQ(far, 1);
}

TEST(CadImport, ABigFileReportsProgressAndCancelStopsItWithNothingReturned) {
    // 200 drilled blocks (1,400 faces) in one compound.
    const TempDir dir;
    TopoDS_Compound blocks;
    BRep_Builder builder;
    builder.MakeCompound(blocks);
    const TopoDS_Shape block = drilledBlock();
    for (int i = 0; i < 200; ++i) {
        gp_Trsf move;
        move.SetTranslation(gp_Vec(50.0 * (i % 20), 40.0 * (i / 20), 0));
        builder.Add(blocks, block.Moved(TopLoc_Location(move)));
    }
    const std::string path = writeStep(blocks, dir.file("blocks.step"));
    std::vector<double> seen;
    const io::CadImportResult all = io::importCad(path, [&](double f) { seen.push_back(f); });
    EXPECT_EQ(all.scene.patches.size(), 1400u);
    ASSERT_GT(seen.size(), 20u);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_EQ(seen.back(), 1.0);
    EXPECT_GT(std::count_if(seen.begin(), seen.end(), [](double f) { return f > 0 && f < 0.7; }), 5)
        << "the transfer itself reports progress";
    // Cancel during the transfer, and during the conversion of faces.
    for (const double stopAt : {0.2, 0.8}) {
        std::atomic<bool> cancel{false};
        try {
            io::importCad(path, [&](double f) { if (f >= stopAt) cancel = true; }, &cancel);
            ADD_FAILURE() << "not cancelled at " << stopAt;
        } catch (const core::Error& e) {
            EXPECT_EQ(e.kind(), core::ErrorKind::Cancelled) << stopAt << ": " << e.what();
        }
    }
}

TEST(CadImport, AFileWrittenByCatiaMatchesOpenCascadeAndCatiasOwnArea) {
    // tests/data/cad/xr2-ct-214_l-bracket.stp: CAX-IF round-robin file written by CATIA V5 R13
    // (see tests/data/cad/README.md), with CATIA's validation properties in the file: surface
    // area 24628.3256671 mm^2.
    const std::string path = std::string(PATCHWORK_SOURCE_DIR) + "/tests/data/cad/xr2-ct-214_l-bracket.stp";
    STEPControl_Reader reader;
    ASSERT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
    reader.TransferRoots();
    const TopoDS_Shape shape = reader.OneShape();
    int faces = 0;
    for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next())
        ++faces;
    const io::CadImportResult r = io::importCad(path);
    EXPECT_TRUE(r.report.warnings.empty()) << r.report.warnings.front();
    EXPECT_EQ(r.scene.patches.size(), size_t(faces));
    EXPECT_EQ(r.report.lengthUnit, "MM");
    const double occt = area(shape), ours = importedArea(r.scene), catia = 24628.3256671;
    std::printf("AREA CATIA l-bracket: CATIA %.4f Open CASCADE %.4f Patchwork %.4f (relative %.2e, %.2e)\n",
                catia, occt, ours, std::abs(ours - occt) / occt, std::abs(ours - catia) / catia);
    EXPECT_NEAR(ours / occt, 1.0, 1e-6); // measured 4e-8 (every face: CadFaceAreas)
    EXPECT_NEAR(ours / catia, 1.0, 1e-6); // measured 2.3e-7
    // Bounding boxes: Open CASCADE's tight box against the trimmed surfaces' sampled points.
    Bnd_Box box;
    BRepBndLib::AddOptimal(shape, box, false, false);
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    core::Bounds ourBox;
    for (const core::PatchObject& p : r.scene.patches)
        for (const glm::dvec3& q : tessellation::tessellatePatch(p, 16).positions)
            ourBox.add(q);
    const double diagonal = std::hypot(x1 - x0, y1 - y0, z1 - z0);
    for (const auto& [a, b] : {std::pair{ourBox.lo, glm::dvec3(x0, y0, z0)}, std::pair{ourBox.hi, glm::dvec3(x1, y1, z1)}})
        EXPECT_LT(glm::length(a - b), 1e-4 * diagonal) << a.x << " " << a.y << " " << a.z;
}
