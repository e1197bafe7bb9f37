#pragma once
// The open scene: the only code that changes it. Owns the undo stack, the file path and the
// selection; emits a few coarse signals. Edits come from the Editor service as undo commands,
// which alone call the mutators (private, below); the stack itself is never handed out.
#include "patchwork/core/Error.h"
#include "patchwork/core/Scene.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

class QAction;
class QAbstractItemModel;

#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

namespace editor {

// A control point of a patch (i, j), or of a curve in space (i; j = 0): `patch` holds the
// object's id either way (ids are unique across patches and curves).
struct ControlPointRef {
    core::ObjectId patch = 0;
    int i = 0, j = 0;
    bool operator==(const ControlPointRef&) const = default;
};

class Editor;
class HistoryModel;

class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    const core::Scene& scene() const { return m_scene; }

    // --- history (edits themselves come through Editor)
    void undo() { m_undo.undo(); }
    void redo() { m_undo.redo(); }
    bool canUndo() const { return m_undo.canUndo(); }
    bool canRedo() const { return m_undo.canRedo(); }
    int historyCount() const { return m_undo.count(); }
    QString undoText() const { return m_undo.undoText(); }
    // Undo/redo menu actions that follow the stack (text, enabled state).
    QAction* createUndoAction(QObject* parent, const QString& prefix) const;
    QAction* createRedoAction(QObject* parent, const QString& prefix) const;
    // The steps as a list (row 0: the state at load), for a history view.
    HistoryModel* historyModel() const;
    void goToHistoryStep(int row); // undoes or redoes to just after step `row`
    // Marks the current state as saved without writing (a discarded change, tests).
    void markClean() { m_undo.setClean(); }

    // A shared, immutable copy for the renderer; rebuilt lazily after a change.
    std::shared_ptr<const core::Scene> snapshot() const;

    // --- files (a failure names file and line, and leaves the open scene as it was)
    core::Status load(const QString& path);
    // A scene imported from another format (STEP, IGES): untitled and unsaved, so saving asks
    // for an s3d name and closing asks first; `warnings` as loadWarnings().
    void adoptImported(core::Scene scene, const QStringList& warnings);
    core::Status save(const QString& path); // atomic (QSaveFile)
    void reset(core::Scene scene, const QString& path = {});
    const QString& filePath() const { return m_path; }
    QString displayName() const;
    bool isModified() const { return !m_undo.isClean() || m_restored; }
    // Loads an autosaved recovery file as unsaved changes to `originalPath`.
    core::Status restore(const QString& recoveryPath, const QString& originalPath);
    QStringList loadWarnings() const { return m_warnings; }

    // --- the camera the user looks through (view state, saved with the file, not undoable)
    const core::Camera& viewCamera() const { return m_camera; }
    void setViewCamera(const core::Camera& camera);

    // By id in constant time (the views look every patch up each frame).
    int patchIndex(core::ObjectId id) const;
    const core::PatchObject* patch(core::ObjectId id) const;

    const core::CurveObject* curve(core::ObjectId id) const;
    int curveIndex(core::ObjectId id) const; // -1 when absent
    // Where a referenced control point is now, or nullopt when it does not exist.
    std::optional<glm::dvec3> pointPosition(const ControlPointRef& ref) const;

    // --- visibility (view state)
    bool isVisible(core::ObjectId id) const;
    void setVisible(core::ObjectId id, bool visible);

    // --- selection
    core::ObjectId currentPatch() const { return m_currentPatch; }
    // The curve the docks show (0: none; a current curve and a current patch exclude each
    // other), and the curves picked for a surface tool, in the order they were picked.
    core::ObjectId currentCurve() const { return m_currentCurve; }
    const std::vector<core::ObjectId>& selectedCurves() const { return m_selectedCurves; }
    void setCurrentCurve(core::ObjectId id);
    void setSelectedCurves(std::vector<core::ObjectId> curves);
    const std::vector<ControlPointRef>& selectedPoints() const { return m_selectedPoints; }
    void setCurrentPatch(core::ObjectId id);
    void setSelectedPoints(std::vector<ControlPointRef> points);

    // Reports an edit that was refused, with the reason (shown in the status bar).
    void refuse(const QString& reason) { emit editRefused(reason); }

signals:
    void sceneReset();                    // everything may have changed
    void patchChanged(core::ObjectId id); // geometry of one patch
    void curveChanged(core::ObjectId id); // geometry of one curve in space
    void materialChanged(core::ObjectId id);
    void structureChanged(); // patches added, removed, renamed, shown, hidden
    void selectionChanged();
    void viewCameraChanged();
    void renderSizeChanged(); // the scene's picture size (none: the view's)
    void editRefused(const QString& reason);
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);

private:
    friend class Editor;
    friend class MoveControlPointsCommand;
    friend class SetSurfaceCommand;
    friend class SetMaterialCommand;
    friend class AddPatchCommand;
    friend class RemovePatchCommand;
    friend class AddObjectsCommand;
    friend class SetRenderSizeCommand;
    friend class RenamePatchCommand;
    friend class SetTrimsCommand;
    friend class PatchEditCommand;

    void push(QUndoCommand* command) { m_undo.push(command); }
    bool lastCommandIsDrag(int dragId) const;

    // --- mutators for the undo commands; each emits the matching signal
    void setSurface(core::ObjectId id, const core::BSplineSurface& surface);
    void setControlPoints(core::ObjectId id, const std::vector<std::pair<int, int>>& indices,
                          const std::vector<glm::dvec3>& positions);
    void setMaterial(core::ObjectId id, const core::Material& material);
    void setTrims(core::ObjectId id, const std::vector<core::TrimLoop>& loops);
    void setPatchName(core::ObjectId id, const QString& name);
    core::ObjectId insertPatch(int index, core::PatchObject patch); // keeps patch.id if set
    core::PatchObject removePatch(core::ObjectId id);               // returns what was removed
    void setCurve(core::ObjectId id, const core::NurbsCurve& curve);
    core::ObjectId insertCurve(int index, core::CurveObject curve); // keeps curve.id if set
    core::CurveObject removeCurve(core::ObjectId id);
    void setRenderSize(std::optional<core::ImageSize> size);
    // An import: appended with one notification (not one per object: 11,000 faces), ids kept
    // if set. Returns the ids; takeObjects removes them again and hands the objects back.
    std::vector<core::ObjectId> appendObjects(std::vector<core::PatchObject> patches,
                                              std::vector<core::MeshObject> meshes);
    std::pair<std::vector<core::PatchObject>, std::vector<core::MeshObject>>
    takeObjects(const std::vector<core::ObjectId>& ids);

    void touched() { m_snapshot.reset(); }
    core::PatchObject* findPatch(core::ObjectId id);

    core::Scene m_scene;
    QUndoStack m_undo;
    QString m_path;
    QStringList m_warnings;
    core::Camera m_camera;
    std::vector<core::ObjectId> m_hidden;
    core::ObjectId m_currentPatch = 0, m_currentCurve = 0;
    std::vector<core::ObjectId> m_selectedCurves;
    std::vector<ControlPointRef> m_selectedPoints;
    mutable std::shared_ptr<const core::Scene> m_snapshot;
    // Patch id -> index into m_scene.patches, made on first use after patches were inserted,
    // removed or the scene replaced (which clear it).
    mutable std::unordered_map<core::ObjectId, int> m_patchIndex;
    core::ObjectId m_nextId = 1u << 30; // ids for inserted patches that carry none
    bool m_restored = false;            // restored from recovery: unsaved until saved
    HistoryModel* m_history;
};

} // namespace editor
