// STEP and IGES export, read back by Open CASCADE (the peer): areas against analytic values and
// against Gauss-Legendre quadrature of |Su x Sv| over the exact surface (written here, not by
// Open CASCADE), a closed CAD solid through import and export with the area it had, names and
// colours back through the importer, unwritable paths refused with the old file kept.
#include "CadTestSupport.h"
#include "TempDir.h"

#include "patchwork/io/CadExport.h"
#include "patchwork/io/CadImport.h"
#include "patchwork/io/SceneFile.h"

#include "patchwork/core/Evaluator.h"

#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <Bnd_Box.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <IGESControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using test_support::TempDir;

namespace {

TopoDS_Shape readBack(const std::string& path) {
    return cad_tests::readWithOpenCascade(path);
}

double occtArea(const TopoDS_Shape& shape) {
    GProp_GProps props;
    BRepGProp::SurfaceProperties(shape, props, 1e-10);
    return props.Mass();
}

int count(const TopoDS_Shape& shape, TopAbs_ShapeEnum kind) {
    int n = 0;
    for (TopExp_Explorer e(shape, kind); e.More(); e.Next())
        ++n;
    return n;
}

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n from the Chebyshev guesses).
void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w) {
    x.assign(n, 0);
    w.assign(n, 0);
    for (int i = 0; i < n; ++i) {
        double t = std::cos(glm::pi<double>() * (i + 0.75) / (n + 0.5)), dp = 0;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1, p1 = t;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (t * p1 - p0) / (t * t - 1);
            const double step = p1 / dp;
            t -= step;
            if (std::abs(step) < 1e-16)
                break;
        }
        x[i] = t;
        w[i] = 2 / ((1 - t * t) * dp * dp);
    }
}

// The untrimmed surface's area: 24 x 24 points per knot span.
double quadratureArea(const core::BSplineSurface& s) {
    std::vector<double> x, w;
    gaussLegendre(24, x, w);
    auto breaks = [&](core::ParamDir d) {
        const auto [a, b] = s.domain(d);
        std::vector<double> out{a};
        for (double k : s.knots(d))
            if (k > out.back() && k < b)
                out.push_back(k);
        out.push_back(b);
        return out;
    };
    const std::vector<double> us = breaks(core::ParamDir::U), vs = breaks(core::ParamDir::V);
    double area = 0;
    for (size_t i = 0; i + 1 < us.size(); ++i)
        for (size_t j = 0; j + 1 < vs.size(); ++j) {
            const double hu = 0.5 * (us[i + 1] - us[i]), hv = 0.5 * (vs[j + 1] - vs[j]);
            for (size_t a = 0; a < x.size(); ++a)
                for (size_t b = 0; b < x.size(); ++b) {
                    const core::SurfacePoint p = core::evaluate(
                        core::EvaluatorKind::Basis, s, us[i] + hu * (1 + x[a]), vs[j] + hv * (1 + x[b]));
                    area += w[a] * w[b] * hu * hv * glm::length(glm::cross(p.du, p.dv));
                }
        }
    return area;
}

core::Scene plateWithHolesAndIsland() {
    core::SurfaceData d;
    d.degree[0] = d.degree[1] = 1;
    d.count[0] = d.count[1] = 2;
    d.knots[0] = d.knots[1] = {0, 0, 1, 1};
    d.points = {{0, 0, 0}, {10, 0, 0}, {0, 8, 0}, {10, 8, 0}};
    core::Scene scene;
    const core::ObjectId id = scene.addPatch(core::BSplineSurface(d), core::Material{}, "Plate");
    using Kind = core::TrimLoop::Kind;
    scene.findPatch(id)->trims = {
        {Kind::Outer, {core::trimRectangle({0, 0}, {1, 1}, false)}}, // the plate's rim
        {Kind::Hole, {core::trimCircle({0.3, 0.5}, 0.15, true)}},
        {Kind::Hole, {core::trimRectangle({0.6, 0.2}, {0.9, 0.8}, true)}},
        {Kind::Outer, {core::trimCircle({0.75, 0.5}, 0.1, false)}}, // an island in the square hole
    };
    return scene;
}

} // namespace

TEST(CadExport, TrimmedPlateHasItsAnalyticAreaInStepAndIges) {
    TempDir dir;
    const double pi = glm::pi<double>();
    const double exact = 80.0 * (1 - pi * 0.15 * 0.15 - 0.3 * 0.6 + pi * 0.1 * 0.1);
    for (const char* name : {"plate.step", "plate.igs"}) {
        const std::string path = dir.file(name);
        const io::CadExportReport report = io::exportCad(plateWithHolesAndIsland(), path);
        EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
        EXPECT_EQ(report.faces, 2u) << "the plate with its two holes, and the island";
        const TopoDS_Shape shape = readBack(path);
        EXPECT_EQ(count(shape, TopAbs_FACE), 2) << name;
        EXPECT_NEAR(occtArea(shape) / exact, 1.0, 1e-6) << name;
    }
}

TEST(CadExport, AnExportInInchesReadsBackAtItsSizeInMillimetres) {
    // The plate's coordinates taken as inches: Open CASCADE, reading in millimetres, must find
    // every coordinate 25.4 times larger (its tight box) and the area 25.4^2 times.
    TempDir dir;
    const double pi = glm::pi<double>();
    const double exact = 80.0 * (1 - pi * 0.15 * 0.15 - 0.3 * 0.6 + pi * 0.1 * 0.1);
    const core::Bounds inches = plateWithHolesAndIsland().bounds();
    for (const char* name : {"inch.step", "inch.igs"}) {
        const std::string path = dir.file(name);
        io::CadExportOptions options;
        options.lengthUnit = "INCH";
        const io::CadExportReport report = io::exportCad(plateWithHolesAndIsland(), path, options);
        EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
        const TopoDS_Shape shape = readBack(path);
        EXPECT_NEAR(occtArea(shape) / (exact * 25.4 * 25.4), 1.0, 1e-6) << name;
        Bnd_Box box;
        BRepBndLib::AddOptimal(shape, box, false, false);
        double x0, y0, z0, x1, y1, z1;
        box.Get(x0, y0, z0, x1, y1, z1);
        const glm::dvec3 lo(x0, y0, z0), hi(x1, y1, z1);
        EXPECT_LT(glm::length(lo - 25.4 * inches.lo), 1e-6 * 25.4 * 10) << name;
        EXPECT_LT(glm::length(hi - 25.4 * inches.hi), 1e-6 * 25.4 * 10) << name;
        // And our own importer reads the unit back and keeps the inches.
        const io::CadImportResult again = io::importCad(path);
        EXPECT_EQ(again.report.lengthUnit, "INCH") << name;
        EXPECT_LT(glm::length(again.scene.bounds().hi - inches.hi), 1e-9 * 10) << name;
    }
}

TEST(CadExport, CurvedScenesKeepTheirAreaAndSharedEdgesAreSewn) {
    TempDir dir;
    for (const char* file : {"rational-sphere.s3d", "two-patches.s3d", "bezier-vase.s3d",
                             "high-degree.s3d", "nonuniform-knots.s3d"}) {
        const io::LoadedScene loaded = io::readSceneFile(std::string(PATCHWORK_SCENES_DIR) + "/" + file);
        double expected = 0;
        for (const core::PatchObject& p : loaded.scene.patches)
            expected += quadratureArea(p.surface);
        for (const char* ext : {".step", ".igs"}) {
            const std::string path = dir.file(std::string("out") + ext);
            const io::CadExportReport report = io::exportCad(loaded.scene, path);
            EXPECT_TRUE(report.warnings.empty()) << file << ": " << report.warnings.front();
            const TopoDS_Shape shape = readBack(path);
            EXPECT_EQ(size_t(count(shape, TopAbs_FACE)), loaded.scene.patches.size()) << file;
            EXPECT_NEAR(occtArea(shape) / expected, 1.0, 1e-6) << file << ext;
            if (std::string(file) == "bezier-vase.s3d") { // 32 patches meeting edge to edge
                EXPECT_LT(report.freeEdges, 32u) << "shared edges were not sewn";
            }
        }
    }
}

TEST(CadExport, ACadSolidComesBackClosedWithItsArea) {
    TempDir dir;
    const std::string original = std::string(PATCHWORK_SCENES_DIR) + "/bracket.step";
    const double area = occtArea(readBack(original));
    const io::LoadedScene loaded = io::readSceneFile(original);
    for (const char* name : {"bracket.step", "bracket.igs"}) {
        const io::CadExportReport report = io::exportCad(loaded.scene, dir.file(name));
        EXPECT_EQ(report.solids, 1u) << name;
        EXPECT_EQ(report.freeEdges, 0u) << name;
        const TopoDS_Shape back = readBack(dir.file(name));
        EXPECT_NEAR(occtArea(back) / area, 1.0, 1e-6) << name;
        if (std::string(name) == "bracket.step") {
            EXPECT_EQ(count(back, TopAbs_SOLID), 1);
        }
    }
}

TEST(CadExport, NamesAndColoursComeBackThroughTheImporter) {
    TempDir dir;
    core::Scene scene = plateWithHolesAndIsland();
    scene.patches[0].material.diffuse = {0.8, 0.1, 0.2};
    for (const char* name : {"named.step", "named.igs"}) {
        io::exportCad(scene, dir.file(name));
        const io::LoadedScene back = io::readSceneFile(dir.file(name));
        ASSERT_EQ(back.scene.patches.size(), 2u) << name;
        for (const core::PatchObject& p : back.scene.patches) {
            EXPECT_NEAR(glm::length(p.material.diffuse - glm::dvec3(0.8, 0.1, 0.2)), 0, 1e-2) << name;
            EXPECT_NE(p.name.find("Plate"), std::string::npos) << name << ": " << p.name;
        }
    }
}

TEST(CadExport, UnwritableOrEmptyIsRefusedAndTheOldFileStays) {
    TempDir dir;
    EXPECT_THROW(io::exportCad(plateWithHolesAndIsland(), "/nonexistent/dir/x.step"), core::Error);
    const std::string keep = dir.file("keep.step");
    { std::ofstream(keep) << "old"; }
    EXPECT_THROW(io::exportCad(core::Scene{}, keep), core::Error);
    EXPECT_THROW(io::exportCad(plateWithHolesAndIsland(), dir.file("x.dwg")), core::Error);
    std::ifstream in(keep);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), "old");
}
