#pragma once
// The move gizmo and snapping, without GL or widgets (tested on their own): three axis arrows
// at the selection's centre, a fixed size on screen in every view; which arrow the cursor is
// on; and where a dragged point lands when it snaps to the grid.
#include "patchwork/ui/Overlays.h"

#include "patchwork/core/Camera.h"

#include <glm/vec2.hpp>

namespace ui {

inline constexpr double kGizmoPixels = 80.0;    // arrow length on screen
inline constexpr double kGizmoPickPixels = 6.0; // how near an arrow the cursor grabs it

struct Gizmo {
    glm::dvec3 pivot{0.0};
    double length = 1.0; // world units of one arrow
};

Gizmo gizmoFor(const core::Camera& camera, const glm::dvec3& pivot, int viewHeight);

// The axis (0, 1, 2 for x, y, z) whose arrow passes within `radius` pixels of the cursor (the
// nearest), or -1. An arrow seen nearly end-on (shorter than a quarter on screen) is not offered:
// it could not be dragged along.
int pickGizmoAxis(const Gizmo& gizmo, const core::Camera& camera, const glm::dvec2& cursor,
                  int width, int height, double radius = kGizmoPickPixels);

// The arrows in red, green, blue with heads; the highlighted one (or -1) in yellow.
void addGizmo(LineList& lines, const Gizmo& gizmo, const core::Camera& camera, int highlighted);

// p with the coordinates marked in `which` rounded to multiples of `step` (step > 0).
glm::dvec3 snapToGrid(const glm::dvec3& p, double step, const glm::bvec3& which);

// A small square facing the camera around p: the cue that a drag snapped there.
void addSnapCue(LineList& lines, const glm::dvec3& p, const core::Camera& camera, double size);

} // namespace ui
