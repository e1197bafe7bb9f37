// A face that cannot become an exact patch is kept as Open CASCADE's own triangulation of it
// (see CadFaces.h): the model on screen stays the model in the file.
#include "CadFaces.h"

#include "patchwork/core/Error.h"

#include <BRepBndLib.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Poly_Triangulation.hxx>
#include <TopLoc_Location.hxx>

#include <cmath>

namespace io::detail {

core::Mesh faceTriangulation(const TopoDS_Face& face) {
    Bnd_Box box;
    BRepBndLib::Add(face, box);
    if (box.IsVoid())
        throw core::Error::badInput("the face has no extent to triangulate");
    // A thousandth of the face's size: finer than the display needs, coarse enough to be quick.
    const double deflection = 1e-3 * std::sqrt(box.SquareExtent());
    BRepMesh_IncrementalMesh mesher(face, deflection, false, 0.2);
    TopLoc_Location location;
    const Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
    if (triangulation.IsNull() || triangulation->NbTriangles() == 0)
        throw core::Error::badInput("Open CASCADE could not triangulate the face either");
    triangulation->ComputeNormals(); // where the surface's own is undefined (a pole)
    const BRepAdaptor_Surface surface(face, true); // located as the face
    const gp_Trsf placement = location.Transformation();
    core::Mesh mesh;
    mesh.kind = core::Mesh::Kind::Triangles;
    for (int i = 1; i <= triangulation->NbNodes(); ++i) {
        const gp_Pnt p = triangulation->Node(i).Transformed(placement);
        mesh.positions.push_back({p.X(), p.Y(), p.Z()});
        gp_Dir n = triangulation->Normal(i).Transformed(placement);
        if (triangulation->HasUVNodes()) { // the exact normal, as the patches have
            gp_Pnt on;
            gp_Vec du, dv;
            const gp_Pnt2d uv = triangulation->UVNode(i);
            surface.D1(uv.X(), uv.Y(), on, du, dv);
            const gp_Vec cross = du.Crossed(dv);
            if (cross.Magnitude() > 1e-12 * (du.Magnitude() * dv.Magnitude() + 1e-300))
                n = gp_Dir(cross);
        }
        if (face.Orientation() == TopAbs_REVERSED)
            n.Reverse();
        mesh.normals.push_back({n.X(), n.Y(), n.Z()});
    }
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (int t = 1; t <= triangulation->NbTriangles(); ++t) {
        int a, b, c;
        triangulation->Triangle(t).Get(a, b, c);
        if (reversed)
            std::swap(b, c);
        for (int index : {a, b, c})
            mesh.faceIndices.push_back(static_cast<uint32_t>(index - 1));
        mesh.faceSizes.push_back(3);
    }
    return mesh;
}

} // namespace io::detail
