// Open CASCADE lives in this file only (its headers are many and heavy).
#include "patchwork/io/CadImport.h"

#include "patchwork/io/AtomicFile.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Text.h"
#include "patchwork/core/Trim.h"

#include "CadFaceConversion.h"
#include "CadFaces.h"
#include "FileReadWatch.h"

#include <IGESCAFControl_Reader.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_ProgressIndicator.hxx>
#include <Message_ProgressScope.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Controller.hxx>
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
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TopExp_Explorer.hxx>
#include <NCollection_DataMap.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ShapeMapHasher.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>


#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>

namespace io {
namespace {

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
    std::string name;    // the face's own name (a sub-shape label's), or empty
    std::optional<glm::dvec3> colour;
};

// The document's labels (parts, assembly components, named or coloured sub-shapes) by their
// shape without its location, gathered in one walk: XCAFDoc_ShapeTool::Search walks the tree
// for every face asked about (1.7 s of an 11,000-face assembly's import). Instances of one part
// find the same label: per-instance styles are not told apart.
class LabelIndex {
public:
    explicit LabelIndex(const Handle(XCAFDoc_ShapeTool)& shapes) {
        TDF_LabelSequence all;
        shapes->GetShapes(all);
        for (int i = 1; i <= all.Length(); ++i)
            add(shapes, all.Value(i));
    }
    const TDF_Label* find(const TopoDS_Shape& shape) const {
        return m_labels.Seek(shape.Located(TopLoc_Location()));
    }

private:
    void add(const Handle(XCAFDoc_ShapeTool)& shapes, const TDF_Label& label) {
        const TopoDS_Shape key = shapes->GetShape(label).Located(TopLoc_Location());
        if (key.IsNull() || m_labels.IsBound(key))
            return;
        m_labels.Bind(key, label);
        TDF_LabelSequence below;
        shapes->GetSubShapes(label, below);
        if (XCAFDoc_ShapeTool::IsAssembly(label))
            XCAFDoc_ShapeTool::GetComponents(label, below);
        for (int i = 1; i <= below.Length(); ++i)
            add(shapes, below.Value(i));
    }

    NCollection_DataMap<TopoDS_Shape, TDF_Label, TopTools_ShapeMapHasher> m_labels;
};

std::optional<glm::dvec3> colourOf(const Handle(XCAFDoc_ColorTool)& colours, const TDF_Label* label) {
    Quantity_Color c;
    if (label)
        for (XCAFDoc_ColorType type : {XCAFDoc_ColorSurf, XCAFDoc_ColorGen})
            if (colours->GetColor(*label, type, c))
                return glm::dvec3(c.Red(), c.Green(), c.Blue());
    return std::nullopt;
}

std::string nameOf(const TDF_Label& label) {
    Handle(TDataStd_Name) name;
    return label.FindAttribute(TDataStd_Name::GetID(), name)
               ? std::string(TCollection_AsciiString(name->Get()).ToCString())
               : std::string();
}

// Every face of the document's free shapes, with the colour of the face, else of its solid,
// else of the shape, and the shape's name.
std::vector<StyledFace> facesOf(const Handle(TDocStd_Document)& document) {
    const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(document->Main());
    const Handle(XCAFDoc_ColorTool) colours = XCAFDoc_DocumentTool::ColorTool(document->Main());
    const LabelIndex labels(shapes);
    TDF_LabelSequence free;
    shapes->GetFreeShapes(free);
    std::vector<StyledFace> faces;
    for (int i = 1; i <= free.Length(); ++i) {
        const TopoDS_Shape shape = shapes->GetShape(free.Value(i));
        const std::string product = nameOf(free.Value(i));
        const std::optional<glm::dvec3> shapeColour = colourOf(colours, &free.Value(i));
        auto add = [&](const TopoDS_Face& face, const std::optional<glm::dvec3>& inherited) {
            const TDF_Label* label = labels.find(face);
            const std::optional<glm::dvec3> c = colourOf(colours, label);
            faces.push_back({face, product, label ? nameOf(*label) : std::string(), c ? c : inherited});
        };
        TopTools_IndexedMapOfShape seen;
        for (TopExp_Explorer solid(shape, TopAbs_SOLID); solid.More(); solid.Next()) {
            const std::optional<glm::dvec3> solidColour = colourOf(colours, labels.find(solid.Current()));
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

// The import's progress bar: parsing by the bytes Open CASCADE has read (it reports nothing
// while it parses), then its transfer, which reports its position here and asks whether to stop
// (Cancel honoured inside a big file's transfer), then the conversion of the faces. The shares
// are those of a 100 MB assembly's times (12, 13 and 6 s).
class TransferProgress final : public Message_ProgressIndicator {
public:
    static constexpr double kParsed = 0.4, kTransferred = 0.8;

    TransferProgress(const std::function<void(double)>& report, const std::atomic<bool>* cancel)
        : m_report(report), m_cancel(cancel) {}
    bool stopped() const { return m_cancel && m_cancel->load(); }

    // Reads `path` with `read` while the bytes read move the bar.
    template <class Read>
    auto parse(const std::string& path, Read read) {
        const detail::FileReadWatch watch(path, [this](double fraction) {
            if (m_report)
                m_report(kParsed * fraction);
        });
        return read();
    }

protected:
    Standard_Boolean UserBreak() override { return stopped(); }
    void Show(const Message_ProgressScope&, const Standard_Boolean) override {
        if (m_report)
            m_report(kParsed + (kTransferred - kParsed) * transferred(GetPosition()));
    }

    // Open CASCADE 7.6's XDE transfer spends nearly all its time in the first quarter of its
    // range (the shapes; names, colours and layers after them are quick): spread evenly.
    static double transferred(double position) {
        constexpr double kShapes = 0.25, kShapesShare = 0.95;
        return position < kShapes ? kShapesShare * position / kShapes
                                  : kShapesShare + (1 - kShapesShare) * (position - kShapes) / (1 - kShapes);
    }

private:
    const std::function<void(double)>& m_report;
    const std::atomic<bool>* m_cancel;
};

std::vector<StyledFace> readStep(const std::string& path, CadImportReport& report,
                                 TransferProgress& progress, bool faceNames) {
    STEPCAFControl_Controller::Init();
    Interface_Static::SetIVal("read.stepcaf.subshapes.name", faceNames ? 1 : 0);
    STEPCAFControl_Reader reader;
    reader.SetColorMode(true);
    reader.SetNameMode(true);
    if (progress.parse(path, [&] { return reader.ReadFile(path.c_str()); }) != IFSelect_RetDone)
        throw core::Error::badInput("Open CASCADE cannot read this STEP file", path);
    TColStd_SequenceOfAsciiString lengths, angles, solidAngles;
    reader.ChangeReader().FileUnits(lengths, angles, solidAngles);
    keepUnit(report, lengths.IsEmpty() ? "millimetre" : lengths.First().ToCString());
    Handle(TDocStd_Document) document = newDocument();
    const bool transferred = reader.Transfer(document, progress.Start());
    if (progress.stopped())
        throw core::Error::cancelled();
    if (!transferred)
        throw core::Error::badInput("Open CASCADE read the STEP file but could not transfer it", path);
    return facesOf(document);
}

std::vector<StyledFace> readIges(const std::string& path, CadImportReport& report,
                                 TransferProgress& progress) {
    IGESCAFControl_Reader reader;
    reader.SetColorMode(true);
    reader.SetNameMode(true);
    if (progress.parse(path, [&] { return reader.ReadFile(path.c_str()); }) != IFSelect_RetDone)
        throw core::Error::badInput("Open CASCADE cannot read this IGES file", path);
    const Handle(IGESData_IGESModel) model = reader.IGESModel();
    const Handle(TCollection_HAsciiString) unit = model->GlobalSection().UnitName();
    keepUnit(report, unit.IsNull() ? "MM" : unit->ToCString());
    Handle(TDocStd_Document) document = newDocument();
    const bool transferred = reader.Transfer(document, progress.Start());
    if (progress.stopped())
        throw core::Error::cancelled();
    if (!transferred)
        throw core::Error::badInput("Open CASCADE read the IGES file but could not transfer it", path);
    return facesOf(document);
}

} // namespace

bool hasOpenCascade() {
    return true;
}

CadImportResult importCad(const std::string& path, const std::function<void(double)>& progress,
                          const std::atomic<bool>* cancel, const CadReadOptions& options) {
    silenceOpenCascade();
    if (!std::filesystem::exists(path))
        throw core::Error::io("no such file", path);
    const detail::SessionUnitGuard session; // the transfer is in the file's unit
    CadImportResult result;
    CadImportReport& report = result.report;
    const bool step = isStepFile(path);
    report.format = step ? "STEP" : "IGES";
    std::vector<StyledFace> faces;
    try {
        const Handle(TransferProgress) transfer = new TransferProgress(progress, cancel);
        faces = step ? readStep(path, report, *transfer, options.faceNames)
                     : readIges(path, report, *transfer);
    } catch (const Standard_Failure& failure) {
        throw core::Error::badInput(core::cat("Open CASCADE failed to read it: ",
                                              failure.GetMessageString()),
                                    path);
    }
    if (faces.empty())
        throw core::Error::badInput("the file holds no face Open CASCADE can transfer", path);
    report.faces = faces.size();
    std::vector<TopoDS_Face> shapes;
    for (const StyledFace& styled : faces)
        shapes.push_back(styled.face);
    const auto toBar = [&](double share) {
        if (progress)
            progress(TransferProgress::kTransferred + (1 - TransferProgress::kTransferred) * share);
    };
    std::vector<detail::FaceOutcome> outcomes = detail::convertFaces(shapes, toBar, cancel);
    for (size_t index = 0; index < faces.size(); ++index) {
        const StyledFace& styled = faces[index];
        const std::string name = !styled.name.empty()      ? styled.name
                                 : styled.product.empty() ? core::cat("Face ", index + 1)
                                                          : core::cat(styled.product, " face ", index + 1);
        core::Material material;
        if (styled.colour)
            material.diffuse = *styled.colour;
        if (auto& patch = outcomes[index].patch) {
            const core::ObjectId id = result.scene.addPatch(std::move(patch->surface), material, name);
            result.scene.findPatch(id)->trims = std::move(patch->trims);
            result.scene.findPatch(id)->edgeTolerance = patch->edgeTolerance;
            ++report.patches;
            if (!patch->healed.empty()) {
                ++report.healed;
                for (const std::string& what : patch->healed)
                    report.healing.push_back(core::cat(name, ": ", what));
            }
            continue;
        }
        const std::string& why = outcomes[index].why;
        try { // nothing disappears: the face as Open CASCADE meshes it
            result.scene.addMesh(detail::faceTriangulation(styled.face), material, name);
            ++report.meshFallbacks;
            report.warnings.push_back(core::cat(name, ": kept as a mesh (", why, ")"));
        } catch (const core::Error& e) {
            ++report.lost;
            report.warnings.push_back(core::cat(name, ": lost (", why, "; ", e.message(), ")"));
        } catch (const Standard_Failure& failure) {
            ++report.lost;
            report.warnings.push_back(core::cat(name, ": lost (", why, "; Open CASCADE: ",
                                                failure.GetMessageString(), ")"));
        }
    }
    if (progress)
        progress(1.0);
    return result;
}

} // namespace io
