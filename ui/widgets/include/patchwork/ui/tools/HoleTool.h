#pragma once
// Cutting a hole by dragging on a patch: a round one from its centre out, or a rectangle from
// corner to corner, in the patch's (u, v); one undo step at the release; Esc cancels. One hole
// per use.
#include "patchwork/ui/tools/ViewportTool.h"

#include "patchwork/core/Trim.h"

#include <vector>

namespace ui {

class HoleTool : public ViewportTool {
public:
    enum class Shape { Round, Rectangle };
    HoleTool(ToolHost& host, Shape shape);
    bool press(const ToolInput& input) override;
    void move(const ToolInput& input) override;
    void release(const ToolInput& input) override;
    bool key(QKeyEvent* event) override;
    void cancel() override;
    void drawOverlay(ToolOverlay& out) const override;
    bool finished() const override { return m_finished; }
    // The loop being drawn, on its patch (none before a press).
    std::vector<core::TrimLoop> preview() const;

private:
    void dragTo(const QPointF& position);
    Shape m_shape;
    bool m_drawing = false, m_finished = false;
    core::ObjectId m_patch = 0;
    glm::dvec2 m_from{0.0}, m_to{0.0}; // (u, v) under the press and the cursor
};

} // namespace ui
