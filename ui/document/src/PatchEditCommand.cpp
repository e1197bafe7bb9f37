#include "patchwork/editor/PatchEditCommand.h"

#include <algorithm>

namespace editor {

PatchEditCommand::PatchEditCommand(Document* document, PatchEdit edit, const QString& text)
    : m_document(document), m_edit(std::move(edit)) {
    setText(text);
    for (const core::PatchObject& p : m_edit.replaced)
        m_before.push_back(*document->patch(p.id));
    for (const core::CurveObject& c : m_edit.replacedCurves)
        m_curvesBefore.push_back(*document->curve(c.id));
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
    for (const core::CurveObject& c : m_edit.replacedCurves)
        m_document->setCurve(c.id, c.curve);
    m_curvesGone.clear();
    for (core::ObjectId id : m_edit.removedCurves) {
        const int index = m_document->curveIndex(id);
        m_curvesGone.emplace_back(index, m_document->removeCurve(id));
    }
    for (core::CurveObject& c : m_edit.addedCurves)
        c.id = m_document->insertCurve(int(m_document->scene().curves.size()), c);
    if (!m_edit.added.empty())
        m_document->setCurrentPatch(m_edit.added.back().id);
    else if (!m_edit.replaced.empty())
        m_document->setCurrentPatch(m_edit.replaced.front().id);
    else if (!m_edit.addedCurves.empty())
        m_document->setCurrentCurve(m_edit.addedCurves.back().id);
    else if (!m_edit.replacedCurves.empty())
        m_document->setCurrentCurve(m_edit.replacedCurves.front().id);
}

void PatchEditCommand::undo() {
    for (auto it = m_edit.addedCurves.rbegin(); it != m_edit.addedCurves.rend(); ++it)
        m_document->removeCurve(it->id);
    for (auto it = m_curvesGone.rbegin(); it != m_curvesGone.rend(); ++it)
        m_document->insertCurve(it->first, it->second);
    for (const core::CurveObject& c : m_curvesBefore)
        m_document->setCurve(c.id, c.curve);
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
    else if (!m_curvesBefore.empty())
        m_document->setCurrentCurve(m_curvesBefore.front().id);
}

} // namespace editor
