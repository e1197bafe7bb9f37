#pragma once
// Curve by points: click control points on the view's construction plane (XY from the top and
// in perspective, XZ from the front, YZ from the right), snapped to the grid and to points as
// the view says; Enter makes the curve (one undo step: degree 3, or less for fewer than four
// points), Backspace takes back the last point, Esc cancels. One curve per use.
#include "patchwork/ui/tools/ViewportTool.h"

#include "patchwork/core/NurbsCurve.h"

#include <optional>
#include <vector>

namespace ui {

// Where a click lands on the view's construction plane (snapped as the view says), or nullopt
// (looking along the plane, or the plane behind the eye).
std::optional<glm::dvec3> onConstructionPlane(ToolHost& host, const QPointF& position);
QString constructionPlaneName(editor::StandardView kind);

class CurveTool : public ViewportTool {
public:
    explicit CurveTool(ToolHost& host);
    bool press(const ToolInput& input) override;
    bool hover(const ToolInput& input) override;
    bool key(QKeyEvent* event) override;
    void cancel() override;
    void drawOverlay(ToolOverlay& out) const override;
    bool finished() const override { return m_finished; }
    // The curve the points so far make, or nullopt below two points.
    std::optional<core::NurbsCurve> preview() const;
    const std::vector<glm::dvec3>& points() const { return m_points; }

private:
    void finish();
    std::vector<glm::dvec3> m_points;   // clicked so far
    std::optional<glm::dvec3> m_cursor; // where the next click would land
    bool m_finished = false;
};

} // namespace ui
