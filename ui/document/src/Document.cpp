#include "patchwork/editor/Document.h"

#include "patchwork/editor/HistoryModel.h"
#include "patchwork/editor/MoveControlPointsCommand.h"

#include "patchwork/core/S3dReader.h"
#include "patchwork/core/S3dWriter.h"
#include "patchwork/io/AtomicFile.h"
#include "patchwork/core/Lighting.h"

#include <QFileInfo>

#include <algorithm>
#include <unordered_set>

namespace editor {

Document::Document(QObject* parent)
    : QObject(parent), m_history(new HistoryModel(&m_undo, this)) {
    connect(&m_undo, &QUndoStack::cleanChanged, this,
            [this](bool) { emit modifiedChanged(isModified()); });
    reset(core::Scene{});
}

Document::~Document() = default;

QAction* Document::createUndoAction(QObject* parent, const QString& prefix) const {
    return m_undo.createUndoAction(parent, prefix);
}

QAction* Document::createRedoAction(QObject* parent, const QString& prefix) const {
    return m_undo.createRedoAction(parent, prefix);
}

HistoryModel* Document::historyModel() const {
    return m_history;
}

void Document::goToHistoryStep(int row) {
    if (row >= 0 && row <= m_undo.count())
        m_undo.setIndex(row);
}

bool Document::lastCommandIsDrag(int dragId) const {
    if (m_undo.index() == 0)
        return false;
    const auto* last = dynamic_cast<const MoveControlPointsCommand*>(m_undo.command(m_undo.index() - 1));
    return last && last->dragId() == dragId;
}

std::shared_ptr<const core::Scene> Document::snapshot() const {
    if (!m_snapshot) {
        auto copy = std::make_shared<core::Scene>(m_scene);
        // Hidden patches and meshes are not rendered.
        std::erase_if(copy->patches,
                      [this](const core::PatchObject& p) { return !isVisible(p.id); });
        std::erase_if(copy->meshes, [this](const core::MeshObject& m) { return !isVisible(m.id); });
        m_snapshot = std::move(copy);
    }
    return m_snapshot;
}

core::Status Document::load(const QString& path) {
    try {
        core::S3dReadResult result = core::readS3dFile(path.toStdString());
        reset(std::move(result.scene), path);
        for (const auto& w : result.warnings)
            m_warnings << QString::fromStdString(w);
        return {};
    } catch (const core::Error& e) {
        return e;
    }
}

void Document::adoptImported(core::Scene scene, const QStringList& warnings) {
    reset(std::move(scene));
    m_warnings = warnings;
    m_restored = true; // unsaved until saved
    emit modifiedChanged(true);
}

core::Status Document::restore(const QString& recoveryPath, const QString& originalPath) {
    if (auto loaded = load(recoveryPath); !loaded)
        return loaded;
    m_path = originalPath;
    m_restored = true;
    emit filePathChanged(m_path);
    emit modifiedChanged(true);
    return {};
}

core::Status Document::save(const QString& path) {
    core::Scene out = m_scene;
    out.camera = m_camera;
    if (out.lights.empty()) // write the headlight the editor shows, so renders match
        out.lights = core::effectiveLighting(m_scene, m_camera).lights;
    try {
        io::writeFileAtomically(path.toStdString(), core::writeS3d(out));
    } catch (const core::Error& e) {
        return e;
    }
    m_scene.camera = m_camera;
    m_scene.lights = out.lights;
    touched();
    if (m_path != path) {
        m_path = path;
        emit filePathChanged(m_path);
    }
    m_restored = false;
    m_undo.setClean();
    emit modifiedChanged(false);
    return {};
}

void Document::reset(core::Scene scene, const QString& path) {
    m_undo.clear();
    m_scene = std::move(scene);
    m_patchIndex.clear();
    m_warnings.clear();
    m_hidden.clear();
    m_selectedPoints.clear();
    m_selectedCurves.clear();
    m_currentCurve = 0;
    m_currentPatch = m_scene.patches.empty() ? 0 : m_scene.patches.front().id;
    m_camera = m_scene.effectiveCamera(4.0 / 3.0);
    m_path = path;
    m_restored = false;
    touched();
    m_undo.setClean();
    emit sceneReset();
    emit modifiedChanged(false);
    emit filePathChanged(m_path);
    emit selectionChanged();
    emit viewCameraChanged();
}

QString Document::displayName() const {
    return m_path.isEmpty() ? tr("Untitled") : QFileInfo(m_path).fileName();
}

void Document::setViewCamera(const core::Camera& camera) {
    if (camera == m_camera)
        return;
    m_camera = camera;
    emit viewCameraChanged();
}

void Document::setTrims(core::ObjectId id, const std::vector<core::TrimLoop>& loops) {
    if (auto* p = findPatch(id)) {
        p->trims = loops;
        touched();
        emit patchChanged(id); // the visible surface changed: re-tessellate, re-render
    }
}

void Document::setSurface(core::ObjectId id, const core::BSplineSurface& surface) {
    if (auto* p = findPatch(id)) {
        p->surface = surface;
        // A point selection may now point past the net: keep only what still exists.
        std::erase_if(m_selectedPoints, [&](const ControlPointRef& r) {
            return r.patch == id && (r.i >= surface.count(core::ParamDir::U) ||
                                     r.j >= surface.count(core::ParamDir::V));
        });
        touched();
        emit patchChanged(id);
    }
}

void Document::setControlPoints(core::ObjectId id, const std::vector<std::pair<int, int>>& indices,
                                const std::vector<glm::dvec3>& positions) {
    auto* p = findPatch(id);
    if (!p) {
        if (const int c = curveIndex(id); c >= 0) {
            core::CurveData d = m_scene.curves[size_t(c)].curve.data();
            for (size_t k = 0; k < indices.size(); ++k)
                d.points[size_t(indices[k].first)] = positions[k];
            m_scene.curves[size_t(c)].curve = core::NurbsCurve(std::move(d));
            touched();
            emit curveChanged(id);
        }
        return;
    }
    for (size_t k = 0; k < indices.size(); ++k)
        p->surface.setPoint(indices[k].first, indices[k].second, positions[k]);
    touched();
    emit patchChanged(id);
}

void Document::setMaterial(core::ObjectId id, const core::Material& material) {
    if (auto* p = findPatch(id)) {
        p->material = material;
        touched();
        emit materialChanged(id);
    }
}

void Document::setPatchName(core::ObjectId id, const QString& name) {
    if (auto* p = findPatch(id)) {
        p->name = name.toStdString();
        touched();
        emit structureChanged();
    }
}

int Document::patchIndex(core::ObjectId id) const {
    const auto& patches = m_scene.patches;
    if (m_patchIndex.size() != patches.size()) {
        m_patchIndex.clear();
        for (size_t i = 0; i < patches.size(); ++i)
            m_patchIndex.emplace(patches[i].id, int(i));
    }
    const auto found = m_patchIndex.find(id);
    return found == m_patchIndex.end() ? -1 : found->second;
}

const core::PatchObject* Document::patch(core::ObjectId id) const {
    const int i = patchIndex(id);
    return i < 0 ? nullptr : &m_scene.patches[size_t(i)];
}

core::PatchObject* Document::findPatch(core::ObjectId id) {
    return const_cast<core::PatchObject*>(patch(id)); // m_scene is this document's own
}

core::ObjectId Document::insertPatch(int index, core::PatchObject patch) {
    if (patch.id == 0)
        patch.id = m_nextId++;
    index = std::clamp(index, 0, static_cast<int>(m_scene.patches.size()));
    const core::ObjectId id = patch.id;
    m_scene.patches.insert(m_scene.patches.begin() + index, std::move(patch));
    m_patchIndex.clear();
    touched();
    emit structureChanged();
    return id;
}

core::PatchObject Document::removePatch(core::ObjectId id) {
    const int index = patchIndex(id);
    if (index < 0)
        return {};
    core::PatchObject removed = std::move(m_scene.patches[index]);
    m_scene.patches.erase(m_scene.patches.begin() + index);
    m_patchIndex.clear();
    std::erase_if(m_selectedPoints, [&](const ControlPointRef& r) { return r.patch == id; });
    if (m_currentPatch == id)
        m_currentPatch = 0;
    touched();
    emit structureChanged();
    emit selectionChanged();
    return removed;
}

const core::CurveObject* Document::curve(core::ObjectId id) const {
    const int i = curveIndex(id);
    return i < 0 ? nullptr : &m_scene.curves[size_t(i)];
}

int Document::curveIndex(core::ObjectId id) const {
    for (size_t i = 0; i < m_scene.curves.size(); ++i)
        if (m_scene.curves[i].id == id)
            return int(i);
    return -1;
}

std::optional<glm::dvec3> Document::pointPosition(const ControlPointRef& ref) const {
    if (const auto* p = patch(ref.patch)) {
        const auto& s = p->surface;
        if (ref.i >= 0 && ref.j >= 0 && ref.i < s.count(core::ParamDir::U) &&
            ref.j < s.count(core::ParamDir::V))
            return s.point(ref.i, ref.j);
        return std::nullopt;
    }
    if (const auto* c = curve(ref.patch))
        if (ref.i >= 0 && ref.j == 0 && size_t(ref.i) < c->curve.points().size())
            return c->curve.points()[size_t(ref.i)];
    return std::nullopt;
}

void Document::setCurve(core::ObjectId id, const core::NurbsCurve& curve) {
    const int i = curveIndex(id);
    if (i < 0)
        return;
    m_scene.curves[size_t(i)].curve = curve;
    std::erase_if(m_selectedPoints, [&](const ControlPointRef& r) {
        return r.patch == id && size_t(r.i) >= curve.points().size();
    });
    touched();
    emit curveChanged(id);
}

core::ObjectId Document::insertCurve(int index, core::CurveObject curve) {
    if (curve.id == 0)
        curve.id = m_nextId++;
    index = std::clamp(index, 0, static_cast<int>(m_scene.curves.size()));
    const core::ObjectId id = curve.id;
    m_scene.curves.insert(m_scene.curves.begin() + index, std::move(curve));
    touched();
    emit structureChanged();
    return id;
}

core::CurveObject Document::removeCurve(core::ObjectId id) {
    const int index = curveIndex(id);
    if (index < 0)
        return {0, {}, core::NurbsCurve(core::CurveData{1, {0, 0, 1, 1}, {{0, 0, 0}, {1, 0, 0}}, {}})};
    core::CurveObject removed = std::move(m_scene.curves[size_t(index)]);
    m_scene.curves.erase(m_scene.curves.begin() + index);
    std::erase_if(m_selectedPoints, [&](const ControlPointRef& r) { return r.patch == id; });
    std::erase(m_selectedCurves, id);
    if (m_currentCurve == id)
        m_currentCurve = 0;
    touched();
    emit structureChanged();
    emit selectionChanged();
    return removed;
}

std::vector<core::ObjectId> Document::appendObjects(std::vector<core::PatchObject> patches,
                                                    std::vector<core::MeshObject> meshes) {
    std::vector<core::ObjectId> ids;
    ids.reserve(patches.size() + meshes.size());
    auto append = [&](auto& from, auto& to) {
        for (auto& object : from) {
            if (object.id == 0)
                object.id = m_nextId++;
            ids.push_back(object.id);
            to.push_back(std::move(object));
        }
    };
    append(patches, m_scene.patches);
    append(meshes, m_scene.meshes);
    m_patchIndex.clear();
    touched();
    emit structureChanged();
    return ids;
}

std::pair<std::vector<core::PatchObject>, std::vector<core::MeshObject>>
Document::takeObjects(const std::vector<core::ObjectId>& ids) {
    const std::unordered_set<core::ObjectId> taken(ids.begin(), ids.end());
    std::pair<std::vector<core::PatchObject>, std::vector<core::MeshObject>> out;
    auto take = [&](auto& from, auto& to) {
        auto kept = from.begin();
        for (auto it = from.begin(); it != from.end(); ++it) {
            if (taken.contains(it->id))
                to.push_back(std::move(*it));
            else if (kept++ != it) // never moved onto itself
                *std::prev(kept) = std::move(*it);
        }
        from.erase(kept, from.end());
    };
    take(m_scene.patches, out.first);
    take(m_scene.meshes, out.second);
    m_patchIndex.clear();
    std::erase_if(m_selectedPoints, [&](const ControlPointRef& r) { return taken.contains(r.patch); });
    if (taken.contains(m_currentPatch))
        m_currentPatch = 0;
    touched();
    emit structureChanged();
    emit selectionChanged();
    return out;
}

void Document::setRenderSize(std::optional<core::ImageSize> size) {
    m_scene.renderSize = size;
    touched();
    emit renderSizeChanged();
}

void Document::setCurrentCurve(core::ObjectId id) {
    if (id == m_currentCurve && (id == 0 || m_currentPatch == 0))
        return;
    m_currentCurve = id;
    if (id != 0)
        m_currentPatch = 0;
    if (id != 0 && std::find(m_selectedCurves.begin(), m_selectedCurves.end(), id) == m_selectedCurves.end())
        m_selectedCurves = {id};
    emit selectionChanged();
}

void Document::setSelectedCurves(std::vector<core::ObjectId> curves) {
    if (curves == m_selectedCurves)
        return;
    m_selectedCurves = std::move(curves);
    if (!m_selectedCurves.empty()) {
        m_currentCurve = m_selectedCurves.back();
        m_currentPatch = 0;
    }
    emit selectionChanged();
}

bool Document::isVisible(core::ObjectId id) const {
    return std::find(m_hidden.begin(), m_hidden.end(), id) == m_hidden.end();
}

void Document::setVisible(core::ObjectId id, bool visible) {
    if (visible == isVisible(id))
        return;
    if (visible)
        std::erase(m_hidden, id);
    else
        m_hidden.push_back(id);
    touched();
    emit structureChanged();
}

void Document::setCurrentPatch(core::ObjectId id) {
    if (id == m_currentPatch && (id == 0 || m_currentCurve == 0))
        return;
    m_currentPatch = id;
    if (id != 0) // a patch is now what the docks show
        m_currentCurve = 0, m_selectedCurves.clear();
    emit selectionChanged();
}

void Document::setSelectedPoints(std::vector<ControlPointRef> points) {
    if (points == m_selectedPoints)
        return;
    m_selectedPoints = std::move(points);
    if (!m_selectedPoints.empty()) {
        const core::ObjectId last = m_selectedPoints.back().patch;
        if (patch(last)) {
            m_currentPatch = last, m_currentCurve = 0;
        } else if (curve(last)) {
            m_currentCurve = last, m_currentPatch = 0;
            if (std::find(m_selectedCurves.begin(), m_selectedCurves.end(), last) == m_selectedCurves.end())
                m_selectedCurves = {last};
        }
    }
    emit selectionChanged();
}

} // namespace editor
