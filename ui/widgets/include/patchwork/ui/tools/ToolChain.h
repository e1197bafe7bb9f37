#pragma once
// The order in which a view's tools see its events. Camera navigation first (middle, right and
// Alt drags, the wheel); then a one-use tool when one is in charge (a curve, a hole; the view
// hands it over with setTool); then the gizmo, the point picker and dragger, and the rubber
// band. A tool that takes a press gets the moves and the release; keys go first to the tool
// holding the mouse. A one-use tool that says it is finished is dropped after the event.
#include "patchwork/ui/tools/ViewportTool.h"
#include "patchwork/ui/views/Gizmo.h"

#include <memory>
#include <optional>

namespace ui {

class GizmoTool;
class NavigationTool;
class RubberBandTool;
class SelectTool;

class ToolChain {
public:
    explicit ToolChain(ToolHost& host);
    ~ToolChain();

    // Puts a one-use tool in charge (nullptr: none); the one before is cancelled.
    void setTool(std::unique_ptr<ViewportTool> tool);
    ViewportTool* tool() const { return m_tool.get(); }

    void press(const ToolInput& input);
    void move(const ToolInput& input);
    void release(const ToolInput& input);
    bool key(QKeyEvent* event);
    bool keyRelease(QKeyEvent* event);
    bool wheel(const QPointF& position, double steps);
    void drawOverlay(ToolOverlay& out) const;

    std::optional<Gizmo> gizmo() const;

private:
    void dropFinished();
    ToolHost& m_host;
    std::unique_ptr<NavigationTool> m_navigation;
    std::unique_ptr<ViewportTool> m_tool; // a curve or hole being drawn
    std::unique_ptr<GizmoTool> m_gizmo;
    std::unique_ptr<SelectTool> m_select;
    std::unique_ptr<RubberBandTool> m_rubberBand;
    ViewportTool* m_captured = nullptr; // the tool that took the press, until the release
};

} // namespace ui
