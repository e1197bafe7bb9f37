#include "patchwork/editor/Editor.h"

#include "patchwork/editor/MoveControlPointsCommand.h"
#include "patchwork/editor/SetSurfaceCommand.h"

#include "patchwork/render/RenderSettings.h"

#include "patchwork/core/S3dReader.h"
#include "patchwork/core/SurfaceEdits.h"

#include <cmath>

namespace editor {

namespace {

// "no patch selected" is the one refusal every patch edit shares.
const std::string kPatchField = "patch";

QString axis(core::ParamDir dir) {
    return QChar(core::name(dir));
}

} // namespace

Editor::Editor(Document* document, QObject* parent) : QObject(parent), m_document(document) {}

core::Status Editor::refuse(const QString& reason, const std::string& field) const {
    m_document->refuse(reason);
    return core::Error::refused(reason.toStdString(), field);
}

core::Result<const core::PatchObject*> Editor::requirePatch(core::ObjectId patch,
                                                            const QString& purpose) const {
    if (const core::PatchObject* p = m_document->patch(patch))
        return p;
    return refuse(purpose, kPatchField).error();
}

core::Status Editor::replaceSurface(core::ObjectId patch, core::BSplineSurface surface,
                                    const QString& text) {
    // A knot edit may shrink the domain under the trim loops: the loops stay where they are.
    if (const auto* p = m_document->patch(patch); p && !p->trims.empty())
        if (const QString problem = trimProblem(p->trims, surface); !problem.isEmpty())
            return refuse(tr("Refused: %1").arg(problem), "trims");
    m_document->push(new SetSurfaceCommand(m_document, patch, std::move(surface), text));
    return {};
}

core::Status Editor::moveControlPoints(const std::vector<ControlPointRef>& points,
                                       const std::vector<glm::dvec3>& from,
                                       const std::vector<glm::dvec3>& to, int dragId) {
    if (points.size() != from.size() || points.size() != to.size())
        return refuse(tr("Refused: %n point(s) but other counts of positions", nullptr,
                         int(points.size())));
    for (const auto& ref : points)
        if (!m_document->pointPosition(ref))
            return refuse(tr("Refused: control point (%1, %2) does not exist").arg(ref.i).arg(ref.j),
                          "point");
    for (const auto& q : to)
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
            return refuse(tr("Refused: control points must be finite"), "point");
    m_document->push(new MoveControlPointsCommand(m_document, points, from, to, dragId));
    return {};
}

void Editor::cancelDrag(int dragId) {
    if (m_document->lastCommandIsDrag(dragId))
        m_document->undo();
}

core::Status Editor::setControlPoint(const ControlPointRef& point, const glm::dvec3& position) {
    const auto at = m_document->pointPosition(point); // a patch's or a curve's
    if (!at)
        return refuse(tr("Select a patch or curve first"), kPatchField);
    const glm::dvec3 before = *at;
    if (before == position)
        return {};
    return moveControlPoints({point}, {before}, {position});
}

core::Status Editor::setWeight(const ControlPointRef& point, double weight) {
    if (const auto* c = m_document->curve(point.patch)) {
        if (weight == c->curve.weight(size_t(std::max(0, point.i))))
            return {};
        return setCurveWeight(point.patch, point.i, weight);
    }
    const auto found = requirePatch(point.patch, tr("Select a patch first"));
    if (!found)
        return found.error();
    const core::PatchObject* p = *found;
    const QString cell = tr("w of point (%1, %2)").arg(point.i).arg(point.j);
    if (!std::isfinite(weight) || !(weight > 0))
        return refuse(tr("Refused: weight must be > 0 (%1)").arg(cell), "w");
    if (weight == p->surface.weight(point.i, point.j))
        return {};
    core::BSplineSurface s = p->surface;
    s.setWeight(point.i, point.j, weight);
    return replaceSurface(point.patch, std::move(s),
                          tr("Set weight of point (%1, %2)").arg(point.i).arg(point.j));
}

core::Status Editor::setKnot(core::ObjectId patch, core::ParamDir dir, int index, double value) {
    const auto found = requirePatch(patch, tr("Select a patch first"));
    if (!found)
        return found.error();
    const core::PatchObject* p = *found;
    core::SurfaceData data = p->surface.data();
    auto& knots = data.knots[core::index(dir)];
    const std::string field = "knots " + axis(dir).toStdString();
    if (index < 0 || index >= int(knots.size()))
        return refuse(tr("Refused: there is no knot %1[%2]").arg(axis(dir)).arg(index), field);
    if (knots[index] == value)
        return {};
    knots[index] = value;
    if (auto error = core::validate(data))
        return refuse(tr("Refused knot %1[%2] = %3: %4")
                          .arg(axis(dir))
                          .arg(index)
                          .arg(value)
                          .arg(QString::fromStdString(error->message)),
                      field);
    return replaceSurface(patch, core::BSplineSurface(std::move(data)),
                          tr("Set knot %1[%2] to %3").arg(axis(dir)).arg(index).arg(value));
}

core::Status Editor::insertKnot(core::ObjectId patch, core::ParamDir dir, double value) {
    const auto found = requirePatch(patch, tr("Select a patch to insert a knot into"));
    if (!found)
        return found.error();
    const core::PatchObject* p = *found;
    try {
        core::BSplineSurface s = core::insertKnot(p->surface, dir, value);
        return replaceSurface(patch, std::move(s),
                              tr("Insert knot %1 = %2").arg(axis(dir)).arg(value));
    } catch (const core::Error& e) {
        return refuse(tr("Refused: %1").arg(QString::fromStdString(e.message())),
                      "knots " + axis(dir).toStdString());
    }
}

core::Status Editor::applyKnotPreset(core::ObjectId patch, core::ParamDir dir, KnotPreset preset) {
    const auto found = requirePatch(patch, tr("Select a patch first"));
    if (!found)
        return found.error();
    const core::PatchObject* p = *found;
    core::SurfaceData data = p->surface.data();
    const int d = core::index(dir);
    const bool clamped = preset == KnotPreset::ClampedUniform;
    data.knots[d] = clamped ? core::clampedUniformKnots(data.degree[d], data.count[d])
                            : core::uniformKnots(data.degree[d], data.count[d]);
    return replaceSurface(patch, core::BSplineSurface(std::move(data)),
                          (clamped ? tr("Clamped uniform knots %1") : tr("Uniform knots %1"))
                              .arg(axis(dir)));
}

core::Status Editor::raiseDegree(core::ObjectId patch, core::ParamDir dir) {
    const auto found = requirePatch(patch, tr("Select a patch first"));
    if (!found)
        return found.error();
    const core::PatchObject* p = *found;
    try {
        core::BSplineSurface s = core::elevateDegree(p->surface, dir);
        return replaceSurface(
            patch, std::move(s),
            tr("Raise degree %1 to %2").arg(axis(dir)).arg(p->surface.degree(dir) + 1));
    } catch (const core::Error& e) {
        return refuse(tr("Refused: %1").arg(QString::fromStdString(e.message())),
                      "degree " + axis(dir).toStdString());
    }
}

core::Status Editor::setDegrees(core::ObjectId patch, int du, int dv) {
    const auto found = requirePatch(patch, tr("Select a patch first"));
    if (!found)
        return found.error();
    const core::PatchObject* p = *found;
    core::SurfaceData data = p->surface.data();
    data.degree[0] = du;
    data.degree[1] = dv;
    for (int d = 0; d < 2; ++d)
        if (data.degree[d] >= core::kMinDegree && data.count[d] >= data.degree[d] + 1)
            data.knots[d] = core::clampedUniformKnots(data.degree[d], data.count[d]);
    if (auto error = core::validate(data))
        return refuse(tr("Refused degree %1 x %2: %3")
                          .arg(du)
                          .arg(dv)
                          .arg(QString::fromStdString(error->message)),
                      "degree");
    if (du == p->surface.degree(core::ParamDir::U) && dv == p->surface.degree(core::ParamDir::V))
        return {};
    return replaceSurface(patch, core::BSplineSurface(std::move(data)),
                          tr("Set degrees to %1 x %2").arg(du).arg(dv));
}

core::Result<core::ObjectId> Editor::addPatch(const core::BSplineSurface& surface,
                                              const QString& name) {
    core::PatchObject patch;
    patch.surface = surface;
    patch.name = name.toStdString();
    auto* command = new AddPatchCommand(m_document, int(m_document->scene().patches.size()),
                                        std::move(patch), tr("New %1").arg(name));
    m_document->push(command);
    return command->patchId();
}

core::Result<core::ObjectId> Editor::duplicatePatch(core::ObjectId patch) {
    const auto found = requirePatch(patch, tr("Select a patch to duplicate"));
    if (!found)
        return found.error();
    const core::PatchObject* p = *found;
    core::PatchObject copy = *p;
    copy.id = 0;
    copy.name += " copy";
    auto* command =
        new AddPatchCommand(m_document, m_document->patchIndex(patch) + 1, std::move(copy),
                            tr("Duplicate %1").arg(QString::fromStdString(p->name)));
    m_document->push(command);
    return command->patchId();
}

core::Status Editor::importObjects(std::vector<core::PatchObject> patches,
                                   std::vector<core::MeshObject> meshes, const QString& source) {
    if (patches.empty() && meshes.empty())
        return refuse(tr("Nothing to import: %1 has no patches or meshes").arg(source), "file");
    for (core::PatchObject& p : patches)
        p.id = 0; // new ids in this scene
    for (core::MeshObject& m : meshes)
        m.id = 0;
    const int count = int(patches.size() + meshes.size());
    m_document->push(new AddObjectsCommand(m_document, std::move(patches), std::move(meshes),
                                           tr("Import %n object(s) from %1", nullptr, count).arg(source)));
    return {};
}

core::Status Editor::setRenderSize(std::optional<core::ImageSize> size) {
    if (size && (size->width < 1 || size->height < 1 || size->width > render::kMaxImageSide ||
                 size->height > render::kMaxImageSide))
        return refuse(tr("Refused: a render is 1 to %1 pixels a side").arg(render::kMaxImageSide), "size");
    if (size == m_document->scene().renderSize)
        return {};
    m_document->push(new SetRenderSizeCommand(m_document, size));
    return {};
}

core::Status Editor::removePatch(core::ObjectId patch) {
    if (const auto found = requirePatch(patch, tr("Nothing to delete: select a patch first"));
        !found)
        return found.error();
    m_document->push(new RemovePatchCommand(m_document, patch));
    return {};
}

core::Status Editor::renamePatch(core::ObjectId patch, const QString& name) {
    const auto found = requirePatch(patch, tr("Select a patch first"));
    if (!found)
        return found.error();
    const core::PatchObject* p = *found;
    const QString clean = QString::fromStdString(core::normalizedName(name.toStdString()));
    if (clean.isEmpty())
        return refuse(tr("Refused: a patch needs a name"), "name");
    if (clean.toStdString() == p->name)
        return {};
    m_document->push(new RenamePatchCommand(m_document, patch, clean));
    return {};
}

core::Status Editor::setMaterial(core::ObjectId patch, const core::Material& material,
                                 const QString& what) {
    const auto found = requirePatch(patch, tr("Select a patch first"));
    if (!found)
        return found.error();
    const core::PatchObject* p = *found;
    if (material == p->material)
        return {};
    m_document->push(new SetMaterialCommand(m_document, patch, material,
                                            tr("%1 of %2").arg(what, QString::fromStdString(p->name))));
    return {};
}

void Editor::undo() {
    m_document->undo();
}

void Editor::redo() {
    m_document->redo();
}

} // namespace editor
