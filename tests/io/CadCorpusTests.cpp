// Every real CAD file of tests/data/cad/corpus (STEP and IGES that other systems wrote; their
// writers and sources in tests/data/cad/README.md) opens whole: every face Open CASCADE's own
// reader finds is kept (exact patches plus mesh fallbacks, none lost), each face's area is
// Open CASCADE's (BRepGProp; sorted lists, the orders may differ), and the model's extent is
// Open CASCADE's. One test per file, named after it.
#include "CadCorpusFiles.h"
#include "CadTestSupport.h"
#include "FileTestNames.h"
#include "MeshMeasures.h"
#include "TempDir.h"

#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

using namespace cad_tests;
using test_support::TempDir;

namespace {

double meshArea(const core::Mesh& mesh) {
    const std::vector<uint32_t> t = mesh.triangleIndices();
    double sum = 0;
    for (size_t k = 0; k < t.size(); k += 3)
        sum += 0.5 * glm::length(glm::cross(mesh.positions[t[k + 1]] - mesh.positions[t[k]],
                                            mesh.positions[t[k + 2]] - mesh.positions[t[k]]));
    return sum;
}

struct Extent {
    glm::dvec3 lo{1e300}, hi{-1e300};
    void add(const glm::dvec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
};

// Grid steps a knot span: some 64 along the longer direction in all (a file's surfaces reach
// 50 spans), at least 2 a span; chords along the trims 1e-6 of the domain's size (domains of
// faces in metres are thousandths wide).
int stepsFor(const core::PatchObject& p) {
    auto spans = [&](core::ParamDir dir) {
        const std::vector<double>& k = p.surface.knots(dir);
        const auto [lo, hi] = p.surface.domain(dir);
        int n = 0;
        for (size_t i = 0; i + 1 < k.size(); ++i)
            n += k[i] < k[i + 1] && k[i] >= lo && k[i + 1] <= hi;
        return std::max(n, 1);
    };
    return std::clamp(128 / std::max(spans(core::ParamDir::U), spans(core::ParamDir::V)), 2, 64);
}

double chordFor(const core::PatchObject& p) {
    const auto [u0, u1] = p.surface.domain(core::ParamDir::U);
    const auto [v0, v1] = p.surface.domain(core::ParamDir::V);
    return 1e-6 * std::hypot(u1 - u0, v1 - v0);
}

// The trimmed region's points on the exact surface.
void addPatchExtent(const core::PatchObject& p, Extent& extent) {
    const auto us = core::uniformParameters(p.surface, core::ParamDir::U, 2 * stepsFor(p));
    const auto vs = core::uniformParameters(p.surface, core::ParamDir::V, 2 * stepsFor(p));
    for (const glm::dvec3& q :
         tessellation::tessellateGridTrimmed(p.surface, p.trims, us, vs, chordFor(p),
                                             core::EvaluatorKind::DeBoor, tessellation::Refinement::None)
             .positions)
        extent.add(q);
}

// Files with faces whose area here is not Open CASCADE's, an open defect of issue 29 ("Real CAD
// files open whole and safely"), most on faces the import healed. Each bound is the worst face's
// relative error measured when it was found: it keeps them from getting worse until they are
// fixed, and a fixed file is taken off (the test then holds it to 1e-4 like the rest).
const std::map<std::string, double> kKnownAreaDefects = {
    {"917_fusee.stp", 0.08},       {"918_pump_carter_sup_21_03_2006.stp", 3e-4},
    {"CAP_50SGV_8_10.stp", 2e-4},  {"SOD_323.igs", 600},
    {"SampleCrankshaft4A.stp", 0.01}, {"Solid_56.step", 0.4},
    {"bearing.iges", 0.03},        {"component4.step", 0.01},
    {"wing_fuselage.step", 0.006}};

// The area to the measurement's own convergence: the grid doubled until two in a row agree to
// 1e-7 (or 64 steps a span). Some rational faces (revolutions with fast parameters) need 64 a
// span where 2 do for the rest, so this runs only when the quick measure disagrees.
double convergedArea(const core::PatchObject& p) {
    int steps = stepsFor(p);
    double area = patchArea(p, chordFor(p), steps);
    while (steps < 64) {
        steps = std::min(64, 2 * steps);
        const double finer = patchArea(p, chordFor(p), steps);
        const bool converged = std::abs(finer - area) <= 1e-7 * std::abs(finer);
        area = finer;
        if (converged)
            break;
    }
    return area;
}

bool agree(std::vector<double> ours, const std::vector<double>& theirs, double relative, double total) {
    std::sort(ours.begin(), ours.end());
    for (size_t k = 0; k < ours.size(); ++k)
        if (std::abs(ours[k] - theirs[k]) > relative * theirs[k] + 1e-9 * total)
            return false;
    return true;
}

class CadCorpus : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(CadCorpus, EveryFaceKeptWithOpenCascadesAreaAndExtent) {
    const TempDir dir;
    const std::string path = unpacked(GetParam(), dir);
    const io::CadImportResult r = io::importCad(path);
    EXPECT_EQ(r.report.lost, 0u);
    EXPECT_EQ(r.report.patches + r.report.meshFallbacks, r.report.faces);
    EXPECT_EQ(r.scene.patches.size(), r.report.patches);
    EXPECT_EQ(r.scene.meshes.size(), r.report.meshFallbacks);
    if (!kMeasure) {
        std::printf("CORPUS %s: %s\n", GetParam().c_str(), r.report.summary().c_str());
        return;
    }

    // Open CASCADE's own reader, in the unit the import kept.
    const TopoDS_Shape shape = readWithOpenCascade(path, r.report.lengthUnit);
    std::vector<double> theirs;
    for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
        GProp_GProps props;
        BRepGProp::SurfaceProperties(TopoDS::Face(f.Current()), props, 1e-9); // adaptive
        theirs.push_back(props.Mass());
    }
    std::vector<double> ours;
    Extent extent;
    for (const core::PatchObject& p : r.scene.patches) {
        ours.push_back(patchArea(p, chordFor(p), stepsFor(p)));
        addPatchExtent(p, extent);
    }
    for (const core::MeshObject& m : r.scene.meshes) {
        ours.push_back(meshArea(m.mesh));
        for (const glm::dvec3& q : m.mesh.positions)
            extent.add(q);
    }
    ASSERT_EQ(ours.size(), theirs.size()) << "faces kept against Open CASCADE's faces";
    std::sort(theirs.begin(), theirs.end());
    double total = 0;
    for (double a : theirs)
        total += a;
    // Exact patches integrate the exact surface; a mesh fallback is Open CASCADE's triangulation
    // at a thousandth of the face's size, its area a little short of the surface's.
    const double relative = r.scene.meshes.empty() ? 1e-4 : 5e-3;
    if (!agree(ours, theirs, relative, total))
        for (size_t i = 0; i < r.scene.patches.size(); ++i)
            ours[i] = convergedArea(r.scene.patches[i]);
    std::sort(ours.begin(), ours.end());
    const auto known = kKnownAreaDefects.find(GetParam());
    double worst = 0;
    for (size_t k = 0; k < ours.size(); ++k) {
        const double error = std::abs(ours[k] - theirs[k]);
        worst = std::max(worst, error / std::max(theirs[k], 1e-12 * total));
        if (known == kKnownAreaDefects.end()) {
            EXPECT_LE(error, relative * theirs[k] + 1e-9 * total)
                << "a face of area " << theirs[k] << " (Open CASCADE) is " << ours[k] << " here";
        }
    }
    if (known != kKnownAreaDefects.end()) {
        EXPECT_LE(worst, known->second) << "a known area defect got worse";
    }
    const ShapeBox box = optimalBox(shape);
    const glm::dvec3 lo = box.lo, hi = box.hi;
    const double diagonal = box.diagonal();
    // The extent of sampled points: a curved face's top may fall between them.
    const double off = std::max(glm::length(extent.lo - lo), glm::length(extent.hi - hi));
    EXPECT_LT(off, 1e-3 * diagonal) << "extent (" << extent.lo.x << ", " << extent.lo.y << ", "
                                    << extent.lo.z << ") - (" << extent.hi.x << ", " << extent.hi.y
                                    << ", " << extent.hi.z << ") against Open CASCADE's";
    std::printf("CORPUS %s: %s; worst face area %.1e relative; extent off %.1e of the diagonal\n",
                GetParam().c_str(), r.report.summary().c_str(), worst, off / diagonal);
}

// The tessellation every view, the tessellated method and mesh export use, at a hundredth of
// each face's size on the grid refined for it: every trim chord and every triangle measured
// within the tolerance (the grid's cells are within it by proof), and the face's area within
// perimeter x tolerance of the exact surface's (which the test above holds to Open CASCADE's).
TEST_P(CadCorpus, EveryTriangleWithinTheToleranceAndTheAreaWithinPerimeterTimesIt) {
    if (!kMeasure)
        GTEST_SKIP() << "measured in the Release suite";
    const TempDir dir;
    const io::CadImportResult r = io::importCad(unpacked(GetParam(), dir));
    size_t unconverged = 0;
    double worstShare = 0; // of the area bound
    for (const core::PatchObject& p : r.scene.patches) {
        Extent box;
        addPatchExtent(p, box);
        const double tolerance = 1e-2 * glm::length(box.hi - box.lo);
        const core::AdaptiveResult grid = core::tessellateAdaptive(p.surface, tolerance);
        if (!grid.converged) { // a degenerate face the grid cannot bring within it
            ++unconverged;
            continue;
        }
        const tessellation::TrimmedTessellation t =
            tessellation::tessellateTrimmed(p.surface, p.trims, grid.us, grid.vs, tolerance);
        EXPECT_LE(t.interiorDeviation, tolerance) << p.name;
        EXPECT_LE(t.boundaryDeviation, tolerance) << p.name;
        const double perimeter = test_support::boundaryLength(t.mesh);
        const double flat = test_support::meshArea(t.mesh);
        const double bound = perimeter * tolerance + 1e-9 * tolerance * tolerance; // slivers' 0
        double exact = patchArea(p, chordFor(p), stepsFor(p));
        if (std::abs(flat - exact) > bound)
            exact = convergedArea(p); // the quick measure is not always converged (above)
        EXPECT_LE(std::abs(flat - exact), bound) << p.name << ": area " << flat << ", exactly " << exact;
        worstShare = std::max(worstShare, std::abs(flat - exact) / std::max(bound, 1e-300));
    }
    EXPECT_LE(unconverged, r.scene.patches.size() / 100) << "faces the adaptive grid gave up on";
    std::printf("TESSELLATION %s: %zu faces, area error at most %.2f of perimeter x tolerance, "
                "%zu grids unconverged\n", GetParam().c_str(), r.scene.patches.size(), worstShare,
                unconverged);
}

INSTANTIATE_TEST_SUITE_P(RealFiles, CadCorpus, ::testing::ValuesIn(corpusFiles()),
                         test_support::fileTestName);
