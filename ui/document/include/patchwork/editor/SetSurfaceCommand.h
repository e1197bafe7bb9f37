#pragma once
#include "patchwork/editor/Document.h"

#include <QUndoCommand>

namespace editor {

// Structural edits (knot insertion, knot values, degree changes, presets): the surface before
// and after, which is simple and exact.
class SetSurfaceCommand : public QUndoCommand {
public:
    SetSurfaceCommand(Document* document, core::ObjectId patch, core::BSplineSurface after,
                      const QString& text);
    void undo() override { m_document->setSurface(m_patch, m_before); }
    void redo() override { m_document->setSurface(m_patch, m_after); }

private:
    Document* m_document;
    core::ObjectId m_patch;
    core::BSplineSurface m_before, m_after;
};

// Material edits of one patch.
class SetMaterialCommand : public QUndoCommand {
public:
    SetMaterialCommand(Document* document, core::ObjectId patch, core::Material after,
                       const QString& text);
    void undo() override { m_document->setMaterial(m_patch, m_before); }
    void redo() override { m_document->setMaterial(m_patch, m_after); }

private:
    Document* m_document;
    core::ObjectId m_patch;
    core::Material m_before, m_after;
};

// Adds a patch at an index (also used by duplicate), or removes one: each the other's undo.
class AddPatchCommand : public QUndoCommand {
public:
    AddPatchCommand(Document* document, int index, core::PatchObject patch, const QString& text);
    void undo() override;
    void redo() override;
    core::ObjectId patchId() const { return m_patch.id; }

private:
    Document* m_document;
    int m_index;
    core::PatchObject m_patch;
};

// Adds patches and meshes at the end (an import into the scene): one step. The objects live
// in the document or in the command, never in both (an assembly is hundreds of MB).
class AddObjectsCommand : public QUndoCommand {
public:
    AddObjectsCommand(Document* document, std::vector<core::PatchObject> patches,
                      std::vector<core::MeshObject> meshes, const QString& text);
    void undo() override;
    void redo() override;

private:
    Document* m_document;
    std::vector<core::PatchObject> m_patches;
    std::vector<core::MeshObject> m_meshes;
    std::vector<core::ObjectId> m_ids;
};

// The scene's picture size (the render window's Size), saved with it.
class SetRenderSizeCommand : public QUndoCommand {
public:
    SetRenderSizeCommand(Document* document, std::optional<core::ImageSize> size);
    void undo() override;
    void redo() override;

private:
    Document* m_document;
    std::optional<core::ImageSize> m_before, m_after;
};

class RemovePatchCommand : public QUndoCommand {
public:
    RemovePatchCommand(Document* document, core::ObjectId patch);
    void undo() override;
    void redo() override;

private:
    Document* m_document;
    core::ObjectId m_id;
    int m_index = 0;
    core::PatchObject m_patch;
};

// Trim loops of one patch, before and after.
class SetTrimsCommand : public QUndoCommand {
public:
    SetTrimsCommand(Document* document, core::ObjectId patch, std::vector<core::TrimLoop> after,
                    const QString& text);
    void undo() override { m_document->setTrims(m_patch, m_before); }
    void redo() override { m_document->setTrims(m_patch, m_after); }

private:
    Document* m_document;
    core::ObjectId m_patch;
    std::vector<core::TrimLoop> m_before, m_after;
};

class RenamePatchCommand : public QUndoCommand {
public:
    RenamePatchCommand(Document* document, core::ObjectId patch, const QString& name);
    void undo() override { m_document->setPatchName(m_patch, m_before); }
    void redo() override { m_document->setPatchName(m_patch, m_after); }

private:
    Document* m_document;
    core::ObjectId m_patch;
    QString m_before, m_after;
};

} // namespace editor
