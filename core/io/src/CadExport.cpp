// Open CASCADE's writers for STEP and IGES (see CadExport.h).
#include "patchwork/io/CadExport.h"
#include "patchwork/io/CadImport.h"

#include "CadFaces.h"

#include "patchwork/io/AtomicFile.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Text.h"

#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <IGESCAFControl_Writer.hxx>
#include <IGESControl_Controller.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Controller.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <ShapeFix_Solid.hxx>
#include <Standard_Failure.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include <filesystem>

namespace io {
namespace {

double sceneDiagonal(const core::Scene& scene) {
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const core::PatchObject& p : scene.patches)
        for (const glm::dvec3& q : p.surface.points()) {
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
        }
    return lo.x <= hi.x ? glm::length(hi - lo) : 1.0;
}

struct ExportedFace {
    TopoDS_Face face;
    const core::PatchObject* patch;
};

// Sews the faces, makes closed shells solids, counts what it made.
TopoDS_Shape assemble(const std::vector<ExportedFace>& faces, double tolerance,
                      BRepBuilderAPI_Sewing& sewing, CadExportReport& report) {
    for (const ExportedFace& f : faces)
        sewing.Add(f.face);
    sewing.Perform();
    const TopoDS_Shape sewn = sewing.SewedShape();
    TopoDS_Compound result;
    BRep_Builder builder;
    builder.MakeCompound(result);
    TopTools_IndexedMapOfShape inShells;
    for (TopExp_Explorer s(sewn, TopAbs_SHELL); s.More(); s.Next()) {
        const TopoDS_Shell shell = TopoDS::Shell(s.Current());
        for (TopExp_Explorer f(shell, TopAbs_FACE); f.More(); f.Next())
            inShells.Add(f.Current());
        if (BRep_Tool::IsClosed(shell)) {
            BRepBuilderAPI_MakeSolid solid(shell);
            ShapeFix_Solid fix(solid.Solid()); // outward normals
            fix.SetPrecision(tolerance);
            fix.Perform();
            builder.Add(result, fix.Solid());
            ++report.solids;
        } else {
            builder.Add(result, shell);
            ++report.shells;
        }
    }
    for (TopExp_Explorer f(sewn, TopAbs_FACE); f.More(); f.Next())
        if (!inShells.Contains(f.Current()))
            builder.Add(result, f.Current());
    TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
    TopExp::MapShapesAndAncestors(result, TopAbs_EDGE, TopAbs_FACE, edgeFaces);
    for (int i = 1; i <= edgeFaces.Extent(); ++i) {
        const TopoDS_Edge& edge = TopoDS::Edge(edgeFaces.FindKey(i));
        const TopoDS_Face& face = TopoDS::Face(edgeFaces(i).First());
        if (edgeFaces(i).Extent() == 1 && !BRep_Tool::Degenerated(edge) &&
            !BRep_Tool::IsClosed(edge, face))
            ++report.freeEdges;
    }
    for (TopExp_Explorer f(result, TopAbs_FACE); f.More(); f.Next())
        ++report.faces;
    return result;
}

Handle(TDocStd_Document) documentOf(const TopoDS_Shape& shape,
                                    const std::vector<ExportedFace>& faces,
                                    const BRepBuilderAPI_Sewing& sewing,
                                    const std::string& productName) {
    Handle(TDocStd_Document) document;
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", document);
    const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(document->Main());
    const Handle(XCAFDoc_ColorTool) colours = XCAFDoc_DocumentTool::ColorTool(document->Main());
    const TDF_Label product = shapes->AddShape(shape, false);
    TDataStd_Name::Set(product, productName.c_str());
    for (const ExportedFace& f : faces) {
        const TopoDS_Shape sewn = sewing.IsModified(f.face) ? sewing.Modified(f.face) : f.face;
        for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) {
            if (!e.Current().IsSame(sewn))
                continue;
            const TDF_Label label = shapes->AddSubShape(product, e.Current());
            if (label.IsNull())
                break;
            const glm::dvec3 c = glm::clamp(f.patch->material.diffuse, 0.0, 1.0);
            colours->SetColor(label, Quantity_Color(c.x, c.y, c.z, Quantity_TOC_RGB),
                              XCAFDoc_ColorSurf);
            if (!f.patch->name.empty())
                TDataStd_Name::Set(label, f.patch->name.c_str());
            break;
        }
    }
    return document;
}

} // namespace

CadExportReport exportCad(const core::Scene& scene, const std::string& path,
                          const CadExportOptions& options) {
    if (!isCadFile(path))
        throw core::Error::badInput("STEP (.step, .stp) or IGES (.iges, .igs) expected", path);
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_Printer));
    CadExportReport report;
    const bool step = isStepFile(path);
    report.format = step ? "STEP" : "IGES";
    const double tolerance = options.sewingTolerance > 0 ? options.sewingTolerance
                                                          : 1e-6 * sceneDiagonal(scene);
    std::vector<ExportedFace> faces;
    for (size_t i = 0; i < scene.patches.size(); ++i) {
        const core::PatchObject& patch = scene.patches[i];
        const std::string name =
            patch.name.empty() ? core::cat("patch ", i + 1) : core::cat("patch ", i + 1, " \"", patch.name, "\"");
        try {
            for (TopoDS_Face& face : detail::makeFaces(patch, tolerance))
                faces.push_back({face, &patch});
        } catch (const core::Error& e) {
            report.warnings.push_back(core::cat(name, ": ", e.message()));
        } catch (const Standard_Failure& failure) {
            report.warnings.push_back(core::cat(name, ": Open CASCADE: ", failure.GetMessageString()));
        }
    }
    if (faces.empty())
        throw core::Error::badInput(scene.patches.empty() || report.warnings.empty()
                                        ? std::string("the scene has no patch to export")
                                        : core::cat("Open CASCADE refused every patch (",
                                                    report.warnings.front(), ")"),
                                    path);
    // Open CASCADE's writers take their settings from process-wide statics.
    if (step) {
        STEPCAFControl_Controller::Init();
    } else {
        IGESControl_Controller::Init();
    }
    // The scene's coordinates are in lengthUnit: the writer converts from the session's unit
    // (xstep.cascade.unit) to the file's, so both are set to it and nothing is converted.
    const detail::SessionUnitGuard session;
    if (!Interface_Static::SetCVal(step ? "write.step.unit" : "write.iges.unit",
                                   options.lengthUnit.c_str()) ||
        !Interface_Static::SetCVal("xstep.cascade.unit", options.lengthUnit.c_str()))
        throw core::Error::badInput(core::cat("'", options.lengthUnit,
                                              "' is not a length unit Open CASCADE writes (MM, "
                                              "CM, M, KM, INCH, FT, MI, MIL, UM, UIN)"),
                                    path);
    try {
        BRepBuilderAPI_Sewing sewing(tolerance);
        const TopoDS_Shape shape = assemble(faces, tolerance, sewing, report);
        const std::string product = options.productName.empty()
                                        ? std::filesystem::path(path).stem().string()
                                        : options.productName;
        const Handle(TDocStd_Document) document = documentOf(shape, faces, sewing, product);
        writeThroughTemporary(path, [&](const std::string& temporary, std::string& problem) {
            if (step) {
                Interface_Static::SetCVal("write.step.schema", "AP214IS");
                Interface_Static::SetIVal("write.stepcaf.subshapes.name", 1);
                STEPCAFControl_Writer writer;
                writer.SetColorMode(true);
                writer.SetNameMode(true);
                if (!writer.Transfer(document, STEPControl_AsIs)) {
                    problem = "Open CASCADE could not translate the shape to STEP";
                    return false;
                }
                if (writer.Write(temporary.c_str()) != IFSelect_RetDone) {
                    problem = "Open CASCADE could not write the STEP file";
                    return false;
                }
                return true;
            }
            Interface_Static::SetIVal("write.iges.brep.mode", 1); // faces, not trimmed surfaces
            IGESCAFControl_Writer writer;
            writer.SetColorMode(true);
            writer.SetNameMode(true);
            if (!writer.Transfer(document)) {
                problem = "Open CASCADE could not translate the shape to IGES";
                return false;
            }
            if (!writer.Write(temporary.c_str())) {
                problem = "Open CASCADE could not write the IGES file";
                return false;
            }
            return true;
        });
    } catch (const Standard_Failure& failure) {
        throw core::Error::badInput(core::cat("Open CASCADE failed to export: ",
                                              failure.GetMessageString()),
                                    path);
    }
    return report;
}

} // namespace io
