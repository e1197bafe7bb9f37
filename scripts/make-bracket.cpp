#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <STEPControl_Writer.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>
// Writes scenes/bracket.step and scenes/bracket.igs with Open CASCADE: a filleted block with a
// drilled hole and a dome fused on (planes, cylinders, tori, a sphere: 28 faces). Build:
//   g++ -I/usr/include/opencascade scripts/make-bracket.cpp -o make-bracket -lTKBO -lTKPrim \
//     -lTKFillet -lTKSTEP -lTKIGES -lTKXSBase -lTKBRep -lTKTopAlgo -lTKGeomAlgo -lTKGeomBase \
//     -lTKG3d -lTKG2d -lTKMath -lTKernel
//   ./make-bracket scenes/bracket.step scenes/bracket.igs
int main(int argc, char** argv) {
    if (argc < 3)
        return 2;
    TopoDS_Shape block = BRepPrimAPI_MakeBox(gp_Pnt(-20, -15, 0), 40, 30, 12).Shape();
    BRepFilletAPI_MakeFillet fillet(block);
    for (TopExp_Explorer e(block, TopAbs_EDGE); e.More(); e.Next()) fillet.Add(3, TopoDS::Edge(e.Current()));
    TopoDS_Shape rounded = fillet.Shape();
    TopoDS_Shape drill = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(6, 0, -5), gp_Dir(0, 0, 1)), 5, 30).Shape();
    TopoDS_Shape dome = BRepPrimAPI_MakeSphere(gp_Pnt(-8, 0, 12), 6).Shape();
    TopoDS_Shape part = BRepAlgoAPI_Fuse(BRepAlgoAPI_Cut(rounded, drill).Shape(), dome).Shape();
    STEPControl_Writer w; w.Transfer(part, STEPControl_AsIs); w.Write(argv[1]);
    IGESControl_Controller::Init(); IGESControl_Writer iw("MM", 1); iw.AddShape(part); iw.ComputeModel(); iw.Write(argv[2]);
}
