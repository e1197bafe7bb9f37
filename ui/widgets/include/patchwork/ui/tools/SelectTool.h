#pragma once
// Picking and dragging control points: a click picks the point under the cursor (Shift adds or
// removes it) or, off the points, makes the patch under it the current one; a drag from a
// selected point moves the selection (PointDrag). Hovering names what is under the cursor.
#include "patchwork/ui/tools/PointDrag.h"

#include "patchwork/editor/Picking.h"

namespace ui {

class SelectTool : public ViewportTool {
public:
    explicit SelectTool(ToolHost& host) : ViewportTool(host), m_drag(host) {}
    bool press(const ToolInput& input) override;
    void move(const ToolInput& input) override { m_drag.move(input.position); }
    void release(const ToolInput&) override { m_drag.release(); }
    bool hover(const ToolInput& input) override;
    bool key(QKeyEvent* event) override { return m_drag.key(event); }
    bool keyRelease(QKeyEvent* event) override { return m_drag.keyRelease(event); }
    void drawOverlay(ToolOverlay& out) const override { m_drag.drawOverlay(out); }

private:
    std::optional<editor::ControlPointRef> pointUnder(const QPointF& position) const;
    PointDrag m_drag;
};

} // namespace ui
