#pragma once
// The geometry of dragging control points: the grabbed point moves in the plane through it
// that faces the camera, optionally held to one world axis. No widgets: the viewport feeds
// it rays and turns its answers into Editor moves.
#include "patchwork/core/Camera.h"
#include "patchwork/editor/Document.h"

#include <optional>
#include <vector>

namespace ui {

// A new drag's id, unique in the process: the undo stack merges a drag's moves by id, so two
// drags (in two views, or by two tools) must never share one.
int newDragId();

class DragController {
public:
    // Starts a drag of `points` (at `start`) grabbed at `anchor`, pressed along `pressRay`.
    void begin(std::vector<editor::ControlPointRef> points, std::vector<glm::dvec3> start,
               const glm::dvec3& anchor, const core::Ray& pressRay);
    // The drag is over: the next one (a new id from begin) is a new undo step.
    void end();
    bool active() const { return m_active; }
    int id() const { return m_id; }

    // 'x', 'y', 'z' or 0 (free in the view plane).
    void setAxis(char axis) { m_axis = axis; }
    char axis() const { return m_axis; }

    // Snap the grabbed point to multiples of `step` (0: off) in the coordinates it moves in:
    // the held axis, else the axes not along the view direction.
    void setGridSnap(double step) { m_gridStep = step; }
    double gridSnap() const { return m_gridStep; }
    const glm::dvec3& anchor() const { return m_anchor; }

    // How far the selection moves when the cursor is along `ray`; nullopt when the ray runs
    // parallel to the drag plane.
    std::optional<glm::dvec3> delta(const core::Camera& camera, const core::Ray& ray) const;
    // Where the grabbed point goes for that ray (grid-snapped exactly when snapping is on).
    std::optional<glm::dvec3> destination(const core::Camera& camera, const core::Ray& ray) const;
    std::vector<glm::dvec3> positions(const glm::dvec3& delta) const;
    // The same with the grabbed point exactly at `destination` (a snap target, a grid point):
    // start + (destination - anchor) would miss it by a rounding.
    std::vector<glm::dvec3> positionsWithAnchorAt(const glm::dvec3& destination) const;
    const std::vector<editor::ControlPointRef>& points() const { return m_points; }
    const std::vector<glm::dvec3>& start() const { return m_start; }

private:
    bool m_active = false;
    int m_id = 0;
    char m_axis = 0;
    double m_gridStep = 0;
    glm::dvec3 m_anchor{0.0};
    core::Ray m_pressRay{};
    std::vector<editor::ControlPointRef> m_points;
    std::vector<glm::dvec3> m_start;
};

} // namespace ui
