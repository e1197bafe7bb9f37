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

AddPatchesCommand::AddPatchesCommand(Document* document, std::vector<core::PatchObject> patches,
                                     const QString& text)
    : m_document(document), m_patches(std::move(patches)) {
    setText(text);
}

void AddPatchesCommand::redo() {
    for (core::PatchObject& p : m_patches) // ids assigned once, kept on redo
        p.id = m_document->insertPatch(int(m_document->scene().patches.size()), p);
}

void AddPatchesCommand::undo() {
    for (auto it = m_patches.rbegin(); it != m_patches.rend(); ++it)
        m_document->removePatch(it->id);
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
