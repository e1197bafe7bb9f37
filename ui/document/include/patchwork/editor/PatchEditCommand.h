#pragma once
// Any change to whole patches (and curves in space) as one undo step: some replaced in place (surface and trims, by
// id), some removed, some added at the end. Split, join, reverse, swap, refine, rebuild and
// transforms of whole patches (with or without copies) are all this.
#include "patchwork/editor/Document.h"

#include <QUndoCommand>

namespace editor {

struct PatchEdit {
    std::vector<core::PatchObject> replaced; // new contents of existing patches (same ids)
    std::vector<core::ObjectId> removed;
    std::vector<core::PatchObject> added; // ids assigned on the first redo, kept after
    // Curves in space the same way.
    std::vector<core::CurveObject> replacedCurves;
    std::vector<core::ObjectId> removedCurves;
    std::vector<core::CurveObject> addedCurves;
};

class PatchEditCommand : public QUndoCommand {
public:
    PatchEditCommand(Document* document, PatchEdit edit, const QString& text);
    void undo() override;
    void redo() override;
    const std::vector<core::PatchObject>& added() const { return m_edit.added; }
    const std::vector<core::CurveObject>& addedCurves() const { return m_edit.addedCurves; }

private:
    Document* m_document;
    PatchEdit m_edit;
    std::vector<core::PatchObject> m_before;                 // the replaced ones as they were
    std::vector<std::pair<int, core::PatchObject>> m_gone;   // removed, with their indices
    std::vector<core::CurveObject> m_curvesBefore;
    std::vector<std::pair<int, core::CurveObject>> m_curvesGone;
};

} // namespace editor
