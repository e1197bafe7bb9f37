#pragma once
// The open scene: the only code that changes it. Owns the undo stack, the file path and the
// selection; emits a few coarse signals. Edits go through QUndoCommands (ui/commands) that
// call the mutators below.
#include "core/Scene.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <memory>
#include <vector>

namespace ui {

struct ControlPointRef {
    core::ObjectId patch = 0;
    int i = 0, j = 0;
    bool operator==(const ControlPointRef&) const = default;
};

class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);

    const core::Scene& scene() const { return m_scene; }
    QUndoStack* undoStack() { return &m_undo; }

    // A shared, immutable copy for the renderer; rebuilt lazily after a change.
    std::shared_ptr<const core::Scene> snapshot() const;

    // --- files (errors: false plus a message naming file and line)
    bool load(const QString& path, QString* error);
    bool save(const QString& path, QString* error); // atomic (QSaveFile)
    void reset(core::Scene scene, const QString& path = {});
    const QString& filePath() const { return m_path; }
    QString displayName() const;
    bool isModified() const { return !m_undo.isClean() || m_restored; }
    // Loads an autosaved recovery file as unsaved changes to `originalPath`.
    bool restore(const QString& recoveryPath, const QString& originalPath, QString* error);
    QStringList loadWarnings() const { return m_warnings; }

    // --- the camera the user looks through (view state, saved with the file, not undoable)
    const core::Camera& viewCamera() const { return m_camera; }
    void setViewCamera(const core::Camera& camera);

    // --- mutators for commands; each emits the matching signal
    void setSurface(core::ObjectId id, const core::BSplineSurface& surface);
    void setControlPoints(core::ObjectId id, const std::vector<std::pair<int, int>>& indices,
                          const std::vector<glm::dvec3>& positions);
    void setMaterial(core::ObjectId id, const core::Material& material);
    void setPatchName(core::ObjectId id, const QString& name);
    core::ObjectId insertPatch(int index, core::PatchObject patch); // keeps patch.id if set
    core::PatchObject removePatch(core::ObjectId id);               // returns what was removed
    int patchIndex(core::ObjectId id) const { return m_scene.patchIndex(id); }
    const core::PatchObject* patch(core::ObjectId id) const { return m_scene.findPatch(id); }

    // --- visibility (view state)
    bool isVisible(core::ObjectId id) const;
    void setVisible(core::ObjectId id, bool visible);

    // --- selection
    core::ObjectId currentPatch() const { return m_currentPatch; }
    const std::vector<ControlPointRef>& selectedPoints() const { return m_selectedPoints; }
    void setCurrentPatch(core::ObjectId id);
    void setSelectedPoints(std::vector<ControlPointRef> points);

    // Reports an edit that was refused, with the reason (shown in the status bar).
    void refuse(const QString& reason) { emit editRefused(reason); }

signals:
    void sceneReset();                    // everything may have changed
    void patchChanged(core::ObjectId id); // geometry of one patch
    void materialChanged(core::ObjectId id);
    void structureChanged(); // patches added, removed, renamed, shown, hidden
    void selectionChanged();
    void viewCameraChanged();
    void editRefused(const QString& reason);
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);

private:
    void touched() { m_snapshot.reset(); }

    core::Scene m_scene;
    QUndoStack m_undo;
    QString m_path;
    QStringList m_warnings;
    core::Camera m_camera;
    std::vector<core::ObjectId> m_hidden;
    core::ObjectId m_currentPatch = 0;
    std::vector<ControlPointRef> m_selectedPoints;
    mutable std::shared_ptr<const core::Scene> m_snapshot;
    core::ObjectId m_nextId = 1u << 30; // ids for inserted patches that carry none
    bool m_restored = false;            // restored from recovery: unsaved until saved
};

} // namespace ui
