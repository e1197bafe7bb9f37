#include "patchwork/editor/SetSurfaceCommand.h"

#include <QCoreApplication>

namespace editor {

namespace {
QString tr(const char* text) {
    return QCoreApplication::translate("Commands", text);
}
} // namespace

SetSurfaceCommand::SetSurfaceCommand(Document* document, core::ObjectId patch,
                                     core::BSplineSurface after, const QString& text)
    : m_document(document), m_patch(patch), m_before(document->patch(patch)->surface),
      m_after(std::move(after)) {
    setText(text);
}

SetMaterialCommand::SetMaterialCommand(Document* document, core::ObjectId patch,
                                       core::Material after, const QString& text)
    : m_document(document), m_patch(patch), m_before(document->patch(patch)->material),
      m_after(after) {
    setText(text);
}

SetTrimsCommand::SetTrimsCommand(Document* document, core::ObjectId patch,
                                 std::vector<core::TrimLoop> after, const QString& text)
    : m_document(document), m_patch(patch), m_before(document->patch(patch)->trims),
      m_after(std::move(after)) {
    setText(text);
}

AddPatchCommand::AddPatchCommand(Document* document, int index, core::PatchObject patch,
                                 const QString& text)
    : m_document(document), m_index(index), m_patch(std::move(patch)) {
    setText(text);
}

void AddPatchCommand::redo() {
    // The first redo assigns the id; later ones reuse it, so references in later commands hold.
    m_patch.id = m_document->insertPatch(m_index, m_patch);
    m_document->setCurrentPatch(m_patch.id);
}

void AddPatchCommand::undo() {
    m_document->removePatch(m_patch.id);
}

AddObjectsCommand::AddObjectsCommand(Document* document, std::vector<core::PatchObject> patches,
                                     std::vector<core::MeshObject> meshes, const QString& text)
    : m_document(document), m_patches(std::move(patches)), m_meshes(std::move(meshes)) {
    setText(text);
}

void AddObjectsCommand::redo() { // ids assigned on the first redo, kept on later ones
    m_ids = m_document->appendObjects(std::move(m_patches), std::move(m_meshes));
    m_patches.clear();
    m_meshes.clear();
}

void AddObjectsCommand::undo() {
    std::tie(m_patches, m_meshes) = m_document->takeObjects(m_ids);
}

SetRenderSizeCommand::SetRenderSizeCommand(Document* document, std::optional<core::ImageSize> size)
    : m_document(document), m_before(document->scene().renderSize), m_after(size) {
    setText(size ? tr("Render Size %1 x %2").arg(size->width).arg(size->height)
                 : tr("Render Size of the View"));
}

void SetRenderSizeCommand::redo() {
    m_document->setRenderSize(m_after);
}

void SetRenderSizeCommand::undo() {
    m_document->setRenderSize(m_before);
}

RemovePatchCommand::RemovePatchCommand(Document* document, core::ObjectId patch)
    : m_document(document), m_id(patch) {
    const auto* p = document->patch(patch);
    setText(tr("Delete %1").arg(p ? QString::fromStdString(p->name) : QString()));
}

void RemovePatchCommand::redo() {
    m_index = m_document->patchIndex(m_id);
    m_patch = m_document->removePatch(m_id);
}

void RemovePatchCommand::undo() {
    m_document->insertPatch(m_index, m_patch);
    m_document->setCurrentPatch(m_id);
}

RenamePatchCommand::RenamePatchCommand(Document* document, core::ObjectId patch,
                                       const QString& name)
    : m_document(document), m_patch(patch),
      m_before(QString::fromStdString(document->patch(patch)->name)), m_after(name) {
    setText(tr("Rename %1 to %2").arg(m_before, m_after));
}

} // namespace editor
