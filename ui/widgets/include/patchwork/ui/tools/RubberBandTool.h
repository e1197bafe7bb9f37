#pragma once
// A left drag on empty space selects the control points inside the rectangle (Shift adds them
// to the selection; without Shift the press clears it).
#include "patchwork/ui/tools/ViewportTool.h"

class QRubberBand;

namespace ui {

class RubberBandTool : public ViewportTool {
public:
    using ViewportTool::ViewportTool;
    bool press(const ToolInput& input) override;
    void move(const ToolInput& input) override;
    void release(const ToolInput& input) override;
    void cancel() override;
    bool active() const { return m_active; }

private:
    QRubberBand* band();
    QRubberBand* m_band = nullptr; // a child of the view: it goes with it
    QPointF m_press;
    bool m_active = false;
};

} // namespace ui
