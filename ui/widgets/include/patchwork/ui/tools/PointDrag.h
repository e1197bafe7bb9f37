#pragma once
// Dragging control points, as the select tool and the gizmo's arrows both do it: armed at a
// press, a drag once the cursor has moved a few pixels, in the plane facing the camera or along
// a held axis (X, Y, Z), snapped to the grid and to points as the view says, a typed distance
// applied with Enter, Esc putting everything back. One drag is one undo step.
#include "patchwork/ui/tools/TypedNumber.h"
#include "patchwork/ui/tools/ViewportTool.h"
#include "patchwork/ui/views/DragController.h"

#include <optional>

namespace ui {

inline constexpr int kDragThresholdPixels = 3; // a press moves this far before it is a drag
inline constexpr double kPickRadiusPixels = 7.0; // how near the cursor a control point is hit

class PointDrag {
public:
    explicit PointDrag(ToolHost& host) : m_host(host) {}

    // The selected points, grabbed at `grabbed` by a press at `press`.
    void arm(const QPointF& press, const glm::dvec3& grabbed);
    bool dragging() const { return m_state == State::Dragging; }
    void move(const QPointF& position);
    void release(); // the drag is over: the next one is a new undo step
    // Typed distance, Enter, Esc while dragging; X, Y, Z hold an axis at any time.
    bool key(QKeyEvent* event);
    bool keyRelease(QKeyEvent* event);
    void setAxis(char axis) { m_drag.setAxis(axis); }
    char axis() const { return m_drag.axis(); }
    void drawOverlay(ToolOverlay& out) const; // where the last step snapped

private:
    enum class State { Idle, Pending, Dragging };
    void begin();
    void dragTo(const QPointF& position);
    void applyTypedDistance();
    void finish();

    ToolHost& m_host;
    DragController m_drag;
    State m_state = State::Idle;
    QPointF m_press, m_last;
    glm::dvec3 m_grabbed{0.0};
    bool m_pushed = false;             // a step is on the undo stack: Esc takes it back
    std::optional<glm::dvec3> m_snapCue;
    TypedNumber m_typed;
};

// 'x', 'y', 'z' for the keys X, Y, Z, else 0.
char axisOfKey(int key);

} // namespace ui
