// Open CASCADE lives in this file only (its headers are many and heavy).
#include "patchwork/io/CadImport.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Text.h"
#include "patchwork/core/Trim.h"

#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Geom2dConvert.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_TrimmedCurve.hxx>
#include <GeomConvert.hxx>
#include <Geom_BSplineSurface.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPControl_Reader.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Wire.hxx>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>

namespace io {
namespace {

std::string extensionOf(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// Open CASCADE reports to stdout through its messenger: keep the CLI's output ours.
void silenceOpenCascade() {
    static const bool done = [] {
        Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_Printer));
        return true;
    }();
    (void)done;
}

// The length unit a file names (STEP: "millimetre", "inch"; IGES: "MM", "IN") as the name
// Open CASCADE's xstep.cascade.unit takes: transferring in it keeps the file's coordinates
// (Open CASCADE would convert them to millimetres otherwise).
std::string cascadeUnit(std::string name) {
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    static const std::pair<const char*, const char*> kUnits[] = {
        {"millimetre", "MM"}, {"millimeter", "MM"}, {"mm", "MM"},   {"metre", "M"},
        {"meter", "M"},       {"m", "M"},           {"inch", "INCH"}, {"in", "INCH"},
        {"foot", "FT"},       {"ft", "FT"},         {"mile", "MI"},   {"mi", "MI"},
        {"kilometre", "KM"},  {"km", "KM"},         {"mil", "MIL"},   {"micrometre", "UM"},
        {"micron", "UM"},     {"um", "UM"},         {"centimetre", "CM"}, {"cm", "CM"},
        {"microinch", "UIN"}, {"uin", "UIN"}};
    for (const auto& [file, cascade] : kUnits)
        if (name == file)
            return cascade;
    return {};
}

void keepUnit(CadImportReport& report, const std::string& named) {
    const std::string unit = cascadeUnit(named);
    if (!unit.empty() && Interface_Static::SetCVal("xstep.cascade.unit", unit.c_str())) {
        report.lengthUnit = unit;
        return;
    }
    Interface_Static::SetCVal("xstep.cascade.unit", "MM");
    report.lengthUnit = "MM";
    report.warnings.push_back(core::cat("the file's length unit '", named,
                                        "' is not one Open CASCADE knows: coordinates in mm"));
}

// A face to convert with what the file says of it (XDE: names and colours).
struct StyledFace {
    TopoDS_Face face;
    std::string product; // the free shape's name, or empty
    std::optional<glm::dvec3> colour;
};

std::optional<glm::dvec3> colourOf(const Handle(XCAFDoc_ColorTool)& colours, const TopoDS_Shape& s) {
    Quantity_Color c;
    for (XCAFDoc_ColorType type : {XCAFDoc_ColorSurf, XCAFDoc_ColorGen})
        if (colours->GetColor(s, type, c))
            return glm::dvec3(c.Red(), c.Green(), c.Blue());
    return std::nullopt;
}

// Every face of the document's free shapes, with the colour of the face, else of its solid,
// else of the shape, and the shape's name.
std::vector<StyledFace> facesOf(const Handle(TDocStd_Document)& document) {
    const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(document->Main());
    const Handle(XCAFDoc_ColorTool) colours = XCAFDoc_DocumentTool::ColorTool(document->Main());
    TDF_LabelSequence free;
    shapes->GetFreeShapes(free);
    std::vector<StyledFace> faces;
    for (int i = 1; i <= free.Length(); ++i) {
        const TopoDS_Shape shape = shapes->GetShape(free.Value(i));
        std::string product;
        Handle(TDataStd_Name) name;
        if (free.Value(i).FindAttribute(TDataStd_Name::GetID(), name))
            product = TCollection_AsciiString(name->Get()).ToCString();
        const std::optional<glm::dvec3> shapeColour = colourOf(colours, shape);
        auto add = [&](const TopoDS_Face& face, const std::optional<glm::dvec3>& inherited) {
            std::optional<glm::dvec3> c = colourOf(colours, face);
            faces.push_back({face, product, c ? c : inherited});
        };
        TopTools_IndexedMapOfShape seen;
        for (TopExp_Explorer solid(shape, TopAbs_SOLID); solid.More(); solid.Next()) {
            const std::optional<glm::dvec3> solidColour = colourOf(colours, solid.Current());
            for (TopExp_Explorer f(solid.Current(), TopAbs_FACE); f.More(); f.Next()) {
                seen.Add(f.Current());
                add(TopoDS::Face(f.Current()), solidColour ? solidColour : shapeColour);
            }
        }
        for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next())
            if (!seen.Contains(f.Current()))
                add(TopoDS::Face(f.Current()), shapeColour);
    }
    return faces;
}

Handle(TDocStd_Document) newDocument() {
    Handle(TDocStd_Document) document;
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", document);
    return document;
}

std::vector<StyledFace> readStep(const std::string& path, CadImportReport& report) {
    STEPCAFControl_Reader reader;
    reader.SetColorMode(true);
    reader.SetNameMode(true);
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
        throw core::Error::badInput("Open CASCADE cannot read this STEP file", path);
    TColStd_SequenceOfAsciiString lengths, angles, solidAngles;
    reader.ChangeReader().FileUnits(lengths, angles, solidAngles);
    keepUnit(report, lengths.IsEmpty() ? "millimetre" : lengths.First().ToCString());
    Handle(TDocStd_Document) document = newDocument();
    if (!reader.Transfer(document))
        throw core::Error::badInput("Open CASCADE read the STEP file but could not transfer it", path);
    return facesOf(document);
}

std::vector<StyledFace> readIges(const std::string& path, CadImportReport& report) {
    IGESCAFControl_Reader reader;
    reader.SetColorMode(true);
    reader.SetNameMode(true);
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
        throw core::Error::badInput("Open CASCADE cannot read this IGES file", path);
    const Handle(IGESData_IGESModel) model = reader.IGESModel();
    const Handle(TCollection_HAsciiString) unit = model->GlobalSection().UnitName();
    keepUnit(report, unit.IsNull() ? "MM" : unit->ToCString());
    Handle(TDocStd_Document) document = newDocument();
    if (!reader.Transfer(document))
        throw core::Error::badInput("Open CASCADE read the IGES file but could not transfer it", path);
    return facesOf(document);
}

std::vector<double> flatKnots(const TColStd_Array1OfReal& sequence) {
    std::vector<double> knots;
    for (int i = sequence.Lower(); i <= sequence.Upper(); ++i)
        knots.push_back(sequence(i));
    return knots;
}

core::TrimCurve toTrimCurve(const Handle(Geom2d_BSplineCurve)& c) {
    core::TrimCurve t;
    t.degree = c->Degree();
    TColStd_Array1OfReal knots(1, c->NbPoles() + c->Degree() + 1);
    c->KnotSequence(knots);
    t.knots = flatKnots(knots);
    for (int i = 1; i <= c->NbPoles(); ++i) {
        const gp_Pnt2d p = c->Pole(i);
        t.points.push_back({p.X(), p.Y()});
        if (c->IsRational())
            t.weights.push_back(c->Weight(i));
    }
    return t;
}

void reverse(core::TrimCurve& c) {
    const auto [a, b] = std::pair{c.knots.front(), c.knots.back()};
    std::reverse(c.points.begin(), c.points.end());
    std::reverse(c.weights.begin(), c.weights.end());
    std::reverse(c.knots.begin(), c.knots.end());
    for (double& k : c.knots)
        k = a + b - k;
}

// Chains the loop's curves head to tail (Open CASCADE's edge orientations are honoured where
// they agree; where not, the curve that fits is taken) and closes the joints exactly: the gaps
// are within the edges' tolerances, the s3d rule is 1e-9 of the domain.
void chain(std::vector<core::TrimCurve>& curves) {
    if (curves.size() < 2)
        return;
    auto gap = [](glm::dvec2 a, glm::dvec2 b) { return glm::length(a - b); };
    {
        core::TrimCurve& first = curves[0];
        const core::TrimCurve& second = curves[1];
        const double keep = std::min(gap(first.points.back(), second.points.front()),
                                     gap(first.points.back(), second.points.back()));
        const double flip = std::min(gap(first.points.front(), second.points.front()),
                                     gap(first.points.front(), second.points.back()));
        if (flip < keep)
            reverse(first);
    }
    for (size_t k = 1; k < curves.size(); ++k) {
        const glm::dvec2 end = curves[k - 1].points.back();
        if (gap(curves[k].points.back(), end) < gap(curves[k].points.front(), end))
            reverse(curves[k]);
        curves[k].points.front() = end;
    }
    curves.back().points.back() = curves.front().points.front();
}

struct Domain {
    double u0, u1, v0, v1;
};

// A face whose one loop runs along the domain's edges is the untrimmed surface.
bool naturalBoundary(const core::TrimLoop& loop, const Domain& d) {
    const double eps = 1e-9 * std::max(d.u1 - d.u0, d.v1 - d.v0);
    for (const core::TrimCurve& c : loop.curves)
        for (const glm::dvec2& p : c.points) {
            const bool onU = std::abs(p.x - d.u0) < eps || std::abs(p.x - d.u1) < eps;
            const bool onV = std::abs(p.y - d.v0) < eps || std::abs(p.y - d.v1) < eps;
            if (!onU && !onV)
                return false;
        }
    return true;
}

struct FacePatch {
    core::BSplineSurface surface;
    std::vector<core::TrimLoop> trims;
};

FacePatch convertFace(const TopoDS_Face& original, std::vector<std::string>& notes) {
    BRepBuilderAPI_NurbsConvert convert(original, true);
    const TopoDS_Face face = TopoDS::Face(convert.Shape());
    Handle(Geom_BSplineSurface) surface =
        GeomConvert::SurfaceToBSplineSurface(BRep_Tool::Surface(face)); // located
    surface = Handle(Geom_BSplineSurface)::DownCast(surface->Copy());
    const double uPeriod = surface->IsUPeriodic() ? surface->UPeriod() : 0;
    const double vPeriod = surface->IsVPeriodic() ? surface->VPeriod() : 0;
    if (surface->IsUPeriodic())
        surface->SetUNotPeriodic();
    if (surface->IsVPeriodic())
        surface->SetVNotPeriodic();

    core::SurfaceData d;
    const int nu = surface->NbUPoles(), nv = surface->NbVPoles();
    d.degree[0] = surface->UDegree();
    d.degree[1] = surface->VDegree();
    d.count[0] = nu;
    d.count[1] = nv;
    TColStd_Array1OfReal uk(1, nu + d.degree[0] + 1), vk(1, nv + d.degree[1] + 1);
    surface->UKnotSequence(uk);
    surface->VKnotSequence(vk);
    d.knots[0] = flatKnots(uk);
    d.knots[1] = flatKnots(vk);
    const bool rational = surface->IsURational() || surface->IsVRational();
    for (int j = 1; j <= nv; ++j)
        for (int i = 1; i <= nu; ++i) {
            const gp_Pnt p = surface->Pole(i, j);
            d.points.push_back({p.X(), p.Y(), p.Z()});
            if (rational)
                d.weights.push_back(surface->Weight(i, j));
        }
    Domain domain{d.knots[0][size_t(d.degree[0])], d.knots[0][size_t(nu)],
                  d.knots[1][size_t(d.degree[1])], d.knots[1][size_t(nv)]};

    std::vector<core::TrimLoop> loops;
    const TopoDS_Wire outer = BRepTools::OuterWire(face);
    for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next()) {
        const TopoDS_Wire wire = TopoDS::Wire(w.Current());
        core::TrimLoop loop;
        loop.kind = wire.IsSame(outer) ? core::TrimLoop::Kind::Outer : core::TrimLoop::Kind::Hole;
        for (BRepTools_WireExplorer e(wire, face); e.More(); e.Next()) {
            const TopoDS_Edge& edge = e.Current();
            double first = 0, last = 0;
            const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, face, first, last);
            if (pcurve.IsNull())
                throw core::Error::badInput("an edge has no curve on the face's surface");
            Handle(Geom2d_BSplineCurve) b =
                Geom2dConvert::CurveToBSplineCurve(new Geom2d_TrimmedCurve(pcurve, first, last));
            if (b->IsPeriodic())
                b->SetNotPeriodic();
            core::TrimCurve curve = toTrimCurve(b);
            if (edge.Orientation() == TopAbs_REVERSED)
                reverse(curve);
            loop.curves.push_back(std::move(curve));
        }
        if (loop.curves.empty())
            continue;
        chain(loop.curves);
        // A periodic surface's curves may lie a period away from its domain.
        glm::dvec2 lo(1e300), hi(-1e300);
        for (const auto& c : loop.curves)
            for (const auto& p : c.points) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
        glm::dvec2 shift(0.0);
        if (uPeriod > 0)
            shift.x = -uPeriod * std::floor((0.5 * (lo.x + hi.x) - domain.u0) / uPeriod);
        if (vPeriod > 0)
            shift.y = -vPeriod * std::floor((0.5 * (lo.y + hi.y) - domain.v0) / vPeriod);
        // Within the edges' tolerances outside the domain: onto its edge.
        const double slack = 1e-6 * std::max(domain.u1 - domain.u0, domain.v1 - domain.v0);
        for (auto& c : loop.curves)
            for (auto& p : c.points) {
                p += shift;
                if (p.x < domain.u0 && p.x > domain.u0 - slack)
                    p.x = domain.u0;
                if (p.x > domain.u1 && p.x < domain.u1 + slack)
                    p.x = domain.u1;
                if (p.y < domain.v0 && p.y > domain.v0 - slack)
                    p.y = domain.v0;
                if (p.y > domain.v1 && p.y < domain.v1 + slack)
                    p.y = domain.v1;
            }
        loops.push_back(std::move(loop));
    }
    if (loops.size() == 1 && naturalBoundary(loops[0], domain))
        loops.clear();

    // Reversed faces: mirror u, so the normal (Su x Sv) points out of the solid.
    if (face.Orientation() == TopAbs_REVERSED) {
        std::vector<double> mirrored(d.knots[0].rbegin(), d.knots[0].rend());
        for (double& k : mirrored) // u -> first + last - u
            k = d.knots[0].front() + d.knots[0].back() - k;
        d.knots[0] = mirrored;
        for (int j = 0; j < nv; ++j) {
            std::reverse(d.points.begin() + j * nu, d.points.begin() + (j + 1) * nu);
            if (rational)
                std::reverse(d.weights.begin() + j * nu, d.weights.begin() + (j + 1) * nu);
        }
        const double sum = d.knots[0].front() + d.knots[0].back();
        for (auto& loop : loops)
            for (auto& c : loop.curves)
                for (auto& p : c.points)
                    p.x = sum - p.x;
        notes.push_back("reversed");
    }
    return {core::BSplineSurface(std::move(d)), std::move(loops)};
}

} // namespace

bool isCadFile(const std::string& path) {
    const std::string ext = extensionOf(path);
    return ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs";
}

CadImportResult importCad(const std::string& path, const std::function<void(double)>& progress,
                          const std::atomic<bool>* cancel) {
    silenceOpenCascade();
    if (!std::filesystem::exists(path))
        throw core::Error::io("no such file", path);
    CadImportResult result;
    CadImportReport& report = result.report;
    const std::string ext = extensionOf(path);
    const bool step = ext == ".step" || ext == ".stp";
    report.format = step ? "STEP" : "IGES";
    std::vector<StyledFace> faces;
    try {
        faces = step ? readStep(path, report) : readIges(path, report);
    } catch (const Standard_Failure& failure) {
        throw core::Error::badInput(core::cat("Open CASCADE failed to read it: ",
                                              failure.GetMessageString()),
                                    path);
    }
    if (faces.empty())
        throw core::Error::badInput("the file holds no face Open CASCADE can transfer", path);
    report.faces = faces.size();
    for (size_t index = 0; index < faces.size(); ++index) {
        if (cancel && cancel->load())
            throw core::Error::cancelled();
        if (progress)
            progress(double(index) / double(faces.size()));
        const StyledFace& styled = faces[index];
        const std::string name = styled.product.empty()
                                     ? core::cat("Face ", index + 1)
                                     : core::cat(styled.product, " face ", index + 1);
        try {
            std::vector<std::string> notes;
            FacePatch patch = convertFace(styled.face, notes);
            const auto [u0, u1] = patch.surface.domain(core::ParamDir::U);
            const auto [v0, v1] = patch.surface.domain(core::ParamDir::V);
            bool usable = true;
            for (size_t l = 0; l < patch.trims.size() && usable; ++l) {
                for (const auto& c : patch.trims[l].curves)
                    if (const auto problem = core::trimCurveProblem(c)) {
                        report.warnings.push_back(core::cat(name, ": trim curve: ", *problem));
                        usable = false;
                    }
                if (const auto problem = core::trimLoopProblem(patch.trims[l], u0, u1, v0, v1)) {
                    report.warnings.push_back(
                        core::cat(name, ": trim loop ", l + 1, ": ", problem->message));
                    usable = false;
                }
            }
            if (!usable)
                continue;
            core::Material material;
            if (styled.colour)
                material.diffuse = *styled.colour;
            const core::ObjectId id = result.scene.addPatch(std::move(patch.surface), material, name);
            result.scene.findPatch(id)->trims = std::move(patch.trims);
            ++report.patches;
        } catch (const core::Error& e) {
            report.warnings.push_back(core::cat(name, ": ", e.message()));
        } catch (const Standard_Failure& failure) {
            report.warnings.push_back(core::cat(name, ": Open CASCADE: ", failure.GetMessageString()));
        }
    }
    if (progress)
        progress(1.0);
    return result;
}

} // namespace io
