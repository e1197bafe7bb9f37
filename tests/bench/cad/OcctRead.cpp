// The peer for assembly import speed: Open CASCADE's own STEP or IGES reader, reading and
// transferring the whole file on one core, as its documentation shows; prints the face count.
//   occt_read FILE
#include <IGESControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Shape.hxx>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: occt_read FILE\n");
        return 2;
    }
    const std::string path = argv[1];
    const bool iges = path.size() > 4 && (path.ends_with(".igs") || path.ends_with(".iges") ||
                                          path.ends_with(".IGS") || path.ends_with(".IGES"));
    TopoDS_Shape shape;
    if (iges) {
        IGESControl_Reader reader;
        if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
            return 1;
        reader.TransferRoots();
        shape = reader.OneShape();
    } else {
        STEPControl_Reader reader;
        if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
            return 1;
        reader.TransferRoots();
        shape = reader.OneShape();
    }
    int faces = 0;
    for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next())
        ++faces;
    std::printf("%d faces\n", faces);
    return 0;
}
