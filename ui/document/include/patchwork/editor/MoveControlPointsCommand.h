#pragma once
#include "patchwork/editor/Document.h"

#include <QUndoCommand>

namespace editor {

// Moves control points (of one or several patches) to new positions. Successive moves of one
// drag (same dragId) merge, so a whole drag is one undo step.
class MoveControlPointsCommand : public QUndoCommand {
public:
    static constexpr int kId = 1001;
    MoveControlPointsCommand(Document* document, std::vector<ControlPointRef> points,
                             std::vector<glm::dvec3> before, std::vector<glm::dvec3> after,
                             int dragId = -1);
    void undo() override { apply(m_before); }
    void redo() override { apply(m_after); }
    int id() const override { return kId; }
    int dragId() const { return m_dragId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const std::vector<glm::dvec3>& positions);

    Document* m_document;
    std::vector<ControlPointRef> m_points;
    std::vector<glm::dvec3> m_before, m_after;
    int m_dragId;
};

} // namespace editor
