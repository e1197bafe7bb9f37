#pragma once
// The move gizmo and snapping, without GL or widgets (tested on their own): three axis arrows
// at the selection's centre, a fixed size on screen in every view; which arrow the cursor is
// on; and where a dragged point lands when it snaps to the grid.
#include "patchwork/ui/views/Overlays.h"

#include "patchwork/core/Camera.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <optional>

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

// Every handle of the gizmo: arrows (move along an axis), squares between two arrows (move in
// that plane), squares past the tips (scale along an axis) and rings (rotate about an axis).
struct GizmoPick {
    enum Kind { None, Axis, Plane, Scale, Ring } kind = None;
    int axis = -1; // the axis moved along or scaled, the plane's or the ring's normal
    bool operator==(const GizmoPick&) const = default;
};
inline constexpr double kPlaneHandleAt = 0.3;    // a plane square's centre, in arrow lengths
inline constexpr double kPlaneHandleSize = 0.08; // its half size
inline constexpr double kScaleHandleAt = 1.2;    // the scale squares, past the tips
inline constexpr double kRingRadius = 1.45;      // the rotation rings, around everything

// The handle under the cursor (the nearest within kGizmoPickPixels), or None. Arrows and rings
// seen nearly end-on or edge-on are not offered: they could not be dragged.
GizmoPick pickGizmo(const Gizmo& gizmo, const core::Camera& camera, const glm::dvec2& cursor,
                    int width, int height);

// The handles in red, green, blue by axis; the highlighted one in yellow.
void addGizmo(LineList& lines, const Gizmo& gizmo, const core::Camera& camera,
              GizmoPick highlighted);

// What dragging a plane square, scale square or ring from the press ray to `ray` does: the map
// to apply to the points as they were at the press. `snap` > 0: plane moves land the pivot on
// the grid of that spacing, rings turn in steps of 15 degrees, scales in steps of 0.1. The
// amount (degrees, factor or distance) comes back in `amount` for the status bar.
std::optional<glm::dmat4> handleDrag(const GizmoPick& handle, const Gizmo& gizmo,
                                     const core::Ray& press, const core::Ray& ray, double snap,
                                     double* amount = nullptr);
// The same map for a typed amount: degrees for a ring, a factor for a scale square.
glm::dmat4 typedHandleMap(const GizmoPick& handle, const Gizmo& gizmo, double amount);

// p with the coordinates marked in `which` rounded to multiples of `step` (step > 0).
glm::dvec3 snapToGrid(const glm::dvec3& p, double step, const glm::bvec3& which);

// A small square facing the camera around p: the cue that a drag snapped there.
void addSnapCue(LineList& lines, const glm::dvec3& p, const core::Camera& camera, double size);

} // namespace ui
