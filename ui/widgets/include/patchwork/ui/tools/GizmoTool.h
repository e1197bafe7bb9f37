#pragma once
// The gizmo at the selected points: an arrow drags them along its axis (a PointDrag: snapping
// and a typed distance as any drag), a plane square moves them in its plane, a ring rotates and
// a scale square scales them about the pivot; during a handle drag a typed value (degrees, a
// factor) and Enter applies exactly that, Esc puts them back. One drag is one undo step.
#include "patchwork/ui/tools/PointDrag.h"
#include "patchwork/ui/views/Gizmo.h"

#include <optional>
#include <vector>

namespace ui {

// The gizmo at the selected points' centre (on the point itself when there is one), or none.
std::optional<Gizmo> selectionGizmo(const editor::Document& document, const core::Camera& camera,
                                    int viewHeight);

class GizmoTool : public ViewportTool {
public:
    explicit GizmoTool(ToolHost& host) : ViewportTool(host), m_arrow(host) {}
    bool press(const ToolInput& input) override;
    void move(const ToolInput& input) override;
    void release(const ToolInput& input) override;
    bool hover(const ToolInput& input) override; // highlights the handle; never takes the move
    bool key(QKeyEvent* event) override;
    bool keyRelease(QKeyEvent* event) override;
    void drawOverlay(ToolOverlay& out) const override;
    std::optional<Gizmo> gizmo() const;

private:
    void dragHandle(const QPointF& position);
    void applyHandleMap(const glm::dmat4& m, const QString& what);
    void applyTypedValue();
    void endHandleDrag();

    PointDrag m_arrow;        // an arrow being dragged
    bool m_arrowDrag = false;
    GizmoPick m_hover;        // the handle under the cursor
    GizmoPick m_handle;       // a plane, ring or scale handle being dragged
    Gizmo m_handleGizmo;      // the gizmo as it was when it was grabbed
    core::Ray m_handlePress{};
    std::vector<editor::ControlPointRef> m_handlePoints;
    std::vector<glm::dvec3> m_handleStart;
    int m_handleDragId = 0;
    TypedNumber m_typed;
};

} // namespace ui
