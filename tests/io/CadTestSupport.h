#pragma once
// What the CAD tests share: solids Open CASCADE builds (a drilled block, a sphere, a torus, a
// sphere cut by a plane, a cylinder with a slot through its wall), its writers, its area, and
// the area of imported patches measured on the exact surfaces.
#include "patchwork/io/CadImport.h"
#include "patchwork/tessellation/PatchTessellation.h"

#include "patchwork/core/Evaluator.h"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <GProp_GProps.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Controller.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <gp_Ax2.hxx>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <string>

namespace cad_tests {

inline TopoDS_Shape drilledBlock() {
    const TopoDS_Shape block = BRepPrimAPI_MakeBox(gp_Pnt(-20, -15, 0), 40, 30, 20).Shape();
    const TopoDS_Shape drill =
        BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(5, 0, -5), gp_Dir(0, 0, 1)), 6, 30).Shape();
    return BRepAlgoAPI_Cut(block, drill).Shape();
}

inline TopoDS_Shape sphere() {
    return BRepPrimAPI_MakeSphere(gp_Pnt(60, 0, 10), 8).Shape();
}

inline TopoDS_Shape torus() {
    return BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(0, 60, 5), gp_Dir(0, 1, 1)), 10, 3).Shape();
}

inline double area(const TopoDS_Shape& shape) {
    GProp_GProps props;
    BRepGProp::SurfaceProperties(shape, props);
    return props.Mass();
}

inline std::string writeStep(const TopoDS_Shape& shape, const std::string& path, const char* unit = "MM") {
    STEPControl_Controller::Init(); // defines write.step.unit
    EXPECT_TRUE(Interface_Static::SetCVal("write.step.unit", unit));
    STEPControl_Writer writer;
    EXPECT_EQ(writer.Transfer(shape, STEPControl_AsIs), IFSelect_RetDone);
    EXPECT_EQ(writer.Write(path.c_str()), IFSelect_RetDone);
    Interface_Static::SetCVal("write.step.unit", "MM");
    return path;
}

inline std::string writeIges(const TopoDS_Shape& shape, const std::string& path) {
    IGESControl_Controller::Init();
    IGESControl_Writer writer("MM", 1); // faces as B-rep entities (186/510)
    EXPECT_TRUE(writer.AddShape(shape));
    writer.ComputeModel();
    EXPECT_TRUE(writer.Write(path.c_str()));
    return path;
}

// The area of a patch's trimmed region on the exact surface: |Su x Sv| integrated over the
// trimmed tessellation's (u, v) triangles (a grid of `steps` per knot span, the loops as
// constraints) with Dunavant's 7-point rule (exact for polynomials of degree 5: a rational
// parametrisation's |Su x Sv| varies within a triangle), so only the region's chords along the
// curves (`chord`) are approximate.
inline double patchArea(const core::PatchObject& p, double chord = 1e-5, int steps = 24) {
    const auto us = core::uniformParameters(p.surface, core::ParamDir::U, steps);
    const auto vs = core::uniformParameters(p.surface, core::ParamDir::V, steps);
    const core::TriangleMesh m = tessellation::tessellateGridTrimmed(
        p.surface, p.trims, us, vs, chord, core::EvaluatorKind::DeBoor, tessellation::Refinement::None);
    // Barycentric points (a, b, b) in every order, and their weights.
    constexpr double kA[3] = {1.0 / 3, 0.059715871789770, 0.797426985353087};
    constexpr double kB[3] = {1.0 / 3, 0.470142064105115, 0.101286507323456};
    constexpr double kW[3] = {0.225, 0.132394152788506, 0.125939180544827};
    double sum = 0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::dvec2 a = m.uvs[m.indices[t]], b = m.uvs[m.indices[t + 1]], c = m.uvs[m.indices[t + 2]];
        const double uvArea = 0.5 * std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
        double integral = 0;
        for (int k = 0; k < 3; ++k) {
            const double x = kA[k], y = kB[k];
            const glm::dvec3 orders[3] = {{x, y, y}, {y, x, y}, {y, y, x}};
            for (int o = 0; o < (k == 0 ? 1 : 3); ++o) {
                const glm::dvec2 q = orders[o].x * a + orders[o].y * b + orders[o].z * c;
                const core::SurfacePoint sp = core::evaluate(core::EvaluatorKind::DeBoor, p.surface, q.x, q.y);
                integral += kW[k] * glm::length(glm::cross(sp.du, sp.dv));
            }
        }
        sum += uvArea * integral;
    }
    return sum;
}

inline double importedArea(const core::Scene& scene) {
    double sum = 0;
    for (const core::PatchObject& p : scene.patches)
        sum += patchArea(p);
    return sum;
}

// The file as Open CASCADE reads it (in millimetres, its session's default unit).
inline TopoDS_Shape readWithOpenCascade(const std::string& path) {
    if (io::isStepFile(path)) {
        STEPControl_Reader reader;
        EXPECT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone) << path;
        reader.TransferRoots();
        return reader.OneShape();
    }
    IGESControl_Reader reader;
    EXPECT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone) << path;
    reader.TransferRoots();
    return reader.OneShape();
}

// The file as Open CASCADE reads it in `unit` (the one the import kept), the session's unit
// set back to millimetres after.
inline TopoDS_Shape readWithOpenCascade(const std::string& path, const std::string& unit) {
    STEPControl_Controller::Init();
    IGESControl_Controller::Init();
    EXPECT_TRUE(Interface_Static::SetCVal("xstep.cascade.unit", unit.c_str()));
    const TopoDS_Shape shape = readWithOpenCascade(path);
    Interface_Static::SetCVal("xstep.cascade.unit", "MM");
    return shape;
}

// Open CASCADE's tight bounding box of a shape.
struct ShapeBox {
    glm::dvec3 lo, hi;
    double diagonal() const { return glm::length(hi - lo); }
};
inline ShapeBox optimalBox(const TopoDS_Shape& shape) {
    Bnd_Box box;
    BRepBndLib::AddOptimal(shape, box, false, false);
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    return {{x0, y0, z0}, {x1, y1, z1}};
}

// A sphere of radius 8 with its top cut off by the plane z = 13 (its centre at z = 10): a
// spherical face bounded by a circle, and a planar disc.
inline TopoDS_Shape cutSphere() {
    const TopoDS_Shape ball = BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 10), 8).Shape();
    const TopoDS_Shape top = BRepPrimAPI_MakeBox(gp_Pnt(-20, -20, 13), 40, 40, 20).Shape();
    return BRepAlgoAPI_Cut(ball, top).Shape();
}

// A tube (outer radius 10, inner 7, height 30) with a slot 6 wide and 12 high cut through one
// side of its wall: cylindrical faces with rectangular-ish holes, bounded by lines and by
// arcs of the cylinders.
inline TopoDS_Shape slottedTube() {
    const TopoDS_Shape outer = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 10, 30).Shape();
    const TopoDS_Shape inner = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -1), gp_Dir(0, 0, 1)), 7, 32).Shape();
    const TopoDS_Shape tube = BRepAlgoAPI_Cut(outer, inner).Shape();
    const TopoDS_Shape slot = BRepPrimAPI_MakeBox(gp_Pnt(0, -3, 9), 15, 6, 12).Shape();
    return BRepAlgoAPI_Cut(tube, slot).Shape();
}

} // namespace cad_tests
