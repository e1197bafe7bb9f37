// Builds an assembly-sized STEP file from one real part: N copies of its shape side by side,
// each copy with geometry of its own (as a flattened assembly exported by a CAD system is), so
// a reader has N times the entities to parse, transfer and convert.
//   make_cad_assembly PART.stp OUT.stp N
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRep_Builder.hxx>
#include <Bnd_Box.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Trsf.hxx>

#include <cmath>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: make_cad_assembly PART.stp OUT.stp COPIES\n");
        return 2;
    }
    const int copies = std::atoi(argv[3]);
    STEPControl_Reader reader;
    if (reader.ReadFile(argv[1]) != IFSelect_RetDone || reader.TransferRoots() == 0) {
        std::fprintf(stderr, "make_cad_assembly: cannot read %s\n", argv[1]);
        return 1;
    }
    const TopoDS_Shape part = reader.OneShape();
    Bnd_Box box;
    BRepBndLib::Add(part, box);
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    const double pitchX = 1.2 * (x1 - x0), pitchY = 1.2 * (y1 - y0);
    const int columns = int(std::ceil(std::sqrt(double(copies))));
    BRep_Builder builder;
    TopoDS_Compound assembly;
    builder.MakeCompound(assembly);
    for (int i = 0; i < copies; ++i) {
        gp_Trsf move;
        move.SetTranslation(gp_Vec(pitchX * (i % columns), pitchY * (i / columns), 0));
        const TopoDS_Shape copy = BRepBuilderAPI_Copy(part).Shape(); // geometry of its own
        builder.Add(assembly, BRepBuilderAPI_Transform(copy, move, false).Shape());
    }
    Interface_Static::SetCVal("write.step.schema", "AP214IS");
    STEPControl_Writer writer;
    if (writer.Transfer(assembly, STEPControl_AsIs) != IFSelect_RetDone ||
        writer.Write(argv[2]) != IFSelect_RetDone) {
        std::fprintf(stderr, "make_cad_assembly: cannot write %s\n", argv[2]);
        return 1;
    }
    return 0;
}
