#pragma once
// Camera navigation: middle drag or Alt+left drag orbits (pans in orthographic views, which
// show the world along an axis), right drag or Shift+middle drag pans, the wheel zooms towards
// the surface under the cursor.
#include "patchwork/ui/tools/ViewportTool.h"

namespace ui {

inline constexpr double kOrbitRadiansPerPixel = 0.008;
inline constexpr double kZoomPerWheelStep = 0.85; // < 1: one notch forward zooms in

class NavigationTool : public ViewportTool {
public:
    using ViewportTool::ViewportTool;
    bool press(const ToolInput& input) override;
    void move(const ToolInput& input) override;
    void release(const ToolInput&) override { m_mode = Mode::None; }
    bool wheel(const QPointF& position, double steps) override;

private:
    enum class Mode { None, Orbit, Pan } m_mode = Mode::None;
};

} // namespace ui
