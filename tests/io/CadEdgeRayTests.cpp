// The direct method on every real CAD file of the corpus, against Open CASCADE's own geometry:
// - rays aimed at every edge two faces share (three points an edge, along the bisector of the
//   faces' outward normals) meet a surface there: none slips between two trims into the solid;
// - the direct render's coverage (parallel rays from three directions) is that of Open
//   CASCADE's own fine mesh (IoU >= 0.995), with no gap pixel (missed here, met all around).
#include "CadCorpusFiles.h"
#include "CadTestSupport.h"
#include "FileTestNames.h"

#include "patchwork/render/RenderScene.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Curve2d.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopoDS.hxx>

#include <cstdio>
#include <map>

using namespace cad_tests;
using test_support::TempDir;

namespace {

glm::dvec3 vec(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }

// The outward normal of `face` at the point of `edge` at parameter t (the edge's pcurve on it),
// or nullopt where the surface has none (a pole).
std::optional<glm::dvec3> outwardNormal(const TopoDS_Edge& edge, const TopoDS_Face& face, double t) {
    const BRepAdaptor_Curve2d pcurve(edge, face);
    const gp_Pnt2d uv = pcurve.Value(t);
    const BRepAdaptor_Surface surface(face);
    BRepLProp_SLProps props(surface, uv.X(), uv.Y(), 1, 1e-9);
    if (!props.IsNormalDefined())
        return std::nullopt;
    const glm::dvec3 n = vec(props.Normal().XYZ());
    return face.Orientation() == TopAbs_REVERSED ? -n : n;
}

struct EdgeRays {
    size_t rays = 0;
    size_t offTolerance = 0;         // points where the file's edge is off a face by more than its tolerance
    std::vector<std::string> missed; // where, for the message
};

// How far the edge's point at t lies from the face's surface at the edge's pcurve: within the
// edge's tolerance in a valid file.
double offFace(const BRepAdaptor_Curve& curve, const TopoDS_Edge& edge, const TopoDS_Face& face, double t) {
    const gp_Pnt2d uv = BRepAdaptor_Curve2d(edge, face).Value(t);
    return BRepAdaptor_Surface(face).Value(uv.X(), uv.Y()).Distance(curve.Value(t));
}

// Rays from outside at the points of shared edges: each must meet a surface before it could
// have passed through the edge (ten times the edge's tolerance, and a millionth of the model,
// past it). Points where the file's own edge is off a face by more than ten times its tolerance
// (Open CASCADE measures it) are counted, not shot: nothing can be held to a tolerance there.
EdgeRays shootAtSharedEdges(const TopoDS_Shape& shape, const render::RenderScene& scene, double diagonal) {
    TopTools_IndexedDataMapOfShapeListOfShape faces;
    TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, faces);
    EdgeRays out;
    render::RayStats stats;
    for (int i = 1; i <= faces.Extent(); ++i) {
        const TopoDS_Edge edge = TopoDS::Edge(faces.FindKey(i));
        const TopTools_ListOfShape& adjacent = faces.FindFromIndex(i);
        if (BRep_Tool::Degenerated(edge) || adjacent.Extent() != 2 ||
            adjacent.First().IsSame(adjacent.Last())) // a seam: one face on both sides
            continue;
        const TopoDS_Face a = TopoDS::Face(adjacent.First()), b = TopoDS::Face(adjacent.Last());
        const BRepAdaptor_Curve curve(edge);
        const double reach = 1e-3 * diagonal;
        const double slack = 10 * BRep_Tool::Tolerance(edge) + 1e-6 * diagonal;
        for (const double f : {0.25, 0.5, 0.75}) {
            const double t = curve.FirstParameter() + f * (curve.LastParameter() - curve.FirstParameter());
            const auto na = outwardNormal(edge, a, t), nb = outwardNormal(edge, b, t);
            if (!na || !nb || glm::length(*na + *nb) < 0.2) // a knife edge: no outside to come from
                continue;
            if (std::max(offFace(curve, edge, a, t), offFace(curve, edge, b, t)) > slack) {
                ++out.offTolerance;
                continue;
            }
            const glm::dvec3 bisector = glm::normalize(*na + *nb);
            const glm::dvec3 p = vec(curve.Value(t).XYZ());
            const core::Ray ray{p + reach * bisector, -bisector};
            ++out.rays;
            if (!scene.intersect(ray, 0, reach + slack, stats))
                out.missed.push_back("edge " + std::to_string(i) + " at (" + std::to_string(p.x) + ", " +
                                     std::to_string(p.y) + ", " + std::to_string(p.z) + ")");
        }
    }
    return out;
}

// Open CASCADE's own triangulation of every face, a ten-thousandth of the model fine.
core::Scene openCascadeMesh(const TopoDS_Shape& shape, double diagonal) {
    BRepMesh_IncrementalMesh mesher(shape, 1e-4 * diagonal, false, 0.1, true);
    core::Scene scene;
    for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
        TopLoc_Location location;
        const Handle(Poly_Triangulation) triangles =
            BRep_Tool::Triangulation(TopoDS::Face(f.Current()), location);
        if (triangles.IsNull())
            continue;
        core::Mesh mesh;
        for (int k = 1; k <= triangles->NbNodes(); ++k)
            mesh.positions.push_back(vec(triangles->Node(k).Transformed(location.Transformation()).XYZ()));
        for (int k = 1; k <= triangles->NbTriangles(); ++k) {
            int n[3];
            triangles->Triangle(k).Get(n[0], n[1], n[2]);
            for (int c : n)
                mesh.faceIndices.push_back(uint32_t(c - 1));
            mesh.faceSizes.push_back(3);
        }
        scene.addMesh(std::move(mesh), core::Material{});
    }
    return scene;
}

// Which of a grid of parallel rays (from `direction`, over the model's bounding sphere) meet it.
std::vector<uint8_t> coverage(const render::RenderScene& scene, glm::dvec3 centre, double radius,
                              glm::dvec3 direction, int size) {
    direction = glm::normalize(direction);
    const glm::dvec3 side = glm::normalize(glm::cross(direction, std::abs(direction.z) < 0.9
                                                                      ? glm::dvec3(0, 0, 1)
                                                                      : glm::dvec3(1, 0, 0)));
    const glm::dvec3 up = glm::cross(side, direction);
    std::vector<uint8_t> mask(size_t(size) * size);
    render::RayStats stats;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double sx = (2.0 * (x + 0.5) / size - 1) * radius, sy = (2.0 * (y + 0.5) / size - 1) * radius;
            const core::Ray ray{centre - 2 * radius * direction + sx * side + sy * up, direction};
            mask[size_t(y) * size + x] = scene.intersect(ray, 0, 4 * radius, stats) ? 1 : 0;
        }
    return mask;
}

// Pixels missed here whose four neighbours and Open CASCADE's own pixel are all met: a hole
// between faces, not a silhouette.
size_t gapPixels(const std::vector<uint8_t>& ours, const std::vector<uint8_t>& theirs, int size) {
    size_t gaps = 0;
    for (int y = 1; y + 1 < size; ++y)
        for (int x = 1; x + 1 < size; ++x) {
            const size_t i = size_t(y) * size + x;
            gaps += !ours[i] && theirs[i] && ours[i - 1] && ours[i + 1] && ours[i - size] && ours[i + size];
        }
    return gaps;
}

// Files where rays at shared edges still slip through, an open defect of issue 29 ("Real CAD
// files open whole and safely"), each at the count found (a ratchet: fixed files come off):
// - faces whose surfaces end at their domain's side short of the edge, within its tolerance
//   (918_pump: two near-tangent faces each 0.0019 from their edge, the surfaces stopping there);
// - points near a pole, where a thousandth of the domain is less than the tolerance's reach
//   (917_fusee, SampleCrankshaft4A);
// - points where the nearest patch is farther from the edge than its tolerance though Open
//   CASCADE's own face is not (component4, Zylkopf: to be traced to the conversion).
const std::map<std::string, size_t> kKnownEdgeGaps = {
    {"917_fusee.stp", 3}, {"918_pump_carter_sup_21_03_2006.stp", 3}, {"SampleCrankshaft4A.stp", 1},
    {"Zylkopf.stp", 1},   {"component4.step", 2}};

class CadCorpusRays : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(CadCorpusRays, SharedEdgesHaveNoGapAndCoverageIsOpenCascadesMesh) {
    if (!kMeasure)
        GTEST_SKIP() << "measured in the Release suite";
    const TempDir dir;
    const std::string path = unpacked(GetParam(), dir);
    const io::CadImportResult imported = io::importCad(path);
    ASSERT_GT(imported.report.faces, 0u);
    const TopoDS_Shape shape = readWithOpenCascade(path, imported.report.lengthUnit);
    const ShapeBox box = optimalBox(shape);
    const glm::dvec3 lo = box.lo, hi = box.hi;
    const double diagonal = box.diagonal();

    const render::RenderScene ours(std::make_shared<const core::Scene>(imported.scene),
                                   render::GeometrySettings{});
    const EdgeRays edges = shootAtSharedEdges(shape, ours, diagonal);
    const auto known = kKnownEdgeGaps.find(GetParam());
    EXPECT_LE(edges.missed.size(), known == kKnownEdgeGaps.end() ? 0 : known->second)
        << edges.missed.size() << " of " << edges.rays << " rays at shared edges met no surface, the first at "
        << edges.missed.front();

    const render::RenderScene theirs(std::make_shared<const core::Scene>(openCascadeMesh(shape, diagonal)),
                                     render::GeometrySettings{});
    constexpr int kSize = 160;
    double worstIoU = 1;
    size_t gaps = 0;
    for (const glm::dvec3 direction : {glm::dvec3(-1, -2, -1.5), glm::dvec3(2, 1, -1), glm::dvec3(0.5, -1, 2)}) {
        const auto a = coverage(ours, 0.5 * (lo + hi), 0.5 * diagonal, direction, kSize);
        const auto b = coverage(theirs, 0.5 * (lo + hi), 0.5 * diagonal, direction, kSize);
        size_t both = 0, either = 0;
        for (size_t i = 0; i < a.size(); ++i)
            both += a[i] && b[i], either += a[i] || b[i];
        worstIoU = std::min(worstIoU, either ? double(both) / double(either) : 1.0);
        gaps += gapPixels(a, b, kSize);
    }
    EXPECT_GE(worstIoU, 0.995) << "coverage against Open CASCADE's mesh";
    EXPECT_EQ(gaps, 0u) << "pixels missed between faces";
    std::printf("RAYS %s: %zu edge rays, %zu missed (%zu points off the file's own tolerance); "
                "coverage IoU %.4f, %zu gap pixels\n", GetParam().c_str(), edges.rays,
                edges.missed.size(), edges.offTolerance, worstIoU, gaps);
}

INSTANTIATE_TEST_SUITE_P(RealFiles, CadCorpusRays, ::testing::ValuesIn(corpusFiles()),
                         test_support::fileTestName);
