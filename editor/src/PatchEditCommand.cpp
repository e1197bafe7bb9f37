#include "patchwork/editor/PatchEditCommand.h"

#include <algorithm>

namespace editor {

PatchEditCommand::PatchEditCommand(Document* document, PatchEdit edit, const QString& text)
    : m_document(document), m_edit(std::move(edit)) {
    setText(text);
    for (const core::PatchObject& p : m_edit.replaced)
        m_before.push_back(*document->patch(p.id));
}

void PatchEditCommand::redo() {
    for (const core::PatchObject& p : m_edit.replaced) {
        m_document->setTrims(p.id, {}); // never a moment with loops outside the new domain
        m_document->setSurface(p.id, p.surface);
        m_document->setTrims(p.id, p.trims);
    }
    m_gone.clear();
    for (core::ObjectId id : m_edit.removed) {
        const int index = m_document->patchIndex(id);
        m_gone.emplace_back(index, m_document->removePatch(id));
    }
    for (core::PatchObject& p : m_edit.added)
        p.id = m_document->insertPatch(int(m_document->scene().patches.size()), p);
    if (!m_edit.added.empty())
        m_document->setCurrentPatch(m_edit.added.back().id);
    else if (!m_edit.replaced.empty())
        m_document->setCurrentPatch(m_edit.replaced.front().id);
}

void PatchEditCommand::undo() {
    for (auto it = m_edit.added.rbegin(); it != m_edit.added.rend(); ++it)
        m_document->removePatch(it->id);
    for (auto it = m_gone.rbegin(); it != m_gone.rend(); ++it) // back where each was
        m_document->insertPatch(it->first, it->second);
    for (const core::PatchObject& p : m_before) {
        m_document->setTrims(p.id, {});
        m_document->setSurface(p.id, p.surface);
        m_document->setTrims(p.id, p.trims);
    }
    if (!m_before.empty())
        m_document->setCurrentPatch(m_before.front().id);
}

} // namespace editor
