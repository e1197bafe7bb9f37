#pragma once
// Orbit, pan, zoom and framing of the pinhole camera; pure functions so they can be tested
// without a window.
#include "patchwork/core/Bounds.h"
#include "patchwork/core/Camera.h"

namespace editor {

class Document;

// Turns the eye around the target: yaw about the up vector, pitch about the right vector
// (radians). Pitch stops short of the poles so the view never flips.
core::Camera orbit(const core::Camera& camera, double yaw, double pitch);

// Moves eye and target in the view plane by a pixel offset, at the target's depth.
core::Camera pan(const core::Camera& camera, double dxPixels, double dyPixels, int viewHeight);

// Moves eye and target towards `focus` (a world point under the cursor) by `factor` of the
// eye's distance to it (factor < 1 zooms in), keeping the point under the cursor.
core::Camera zoomToward(const core::Camera& camera, const glm::dvec3& focus, double factor);

// What "frame selection" shows: the selected points, else the current patch's net, else the
// whole scene; a single point gets room around it.
core::Bounds selectionBounds(const Document& document);

// Keeps the view direction and fits the box's bounding sphere.
core::Camera frame(const core::Camera& camera, const core::Bounds& bounds, double aspect);

// The same view, orthographic or perspective: the plane through the target shows at the same
// size either way (h = 2 |target - eye| tan(fovy / 2)); the eye and target stay.
core::Camera withOrthographic(const core::Camera& camera, bool orthographic);

// The four views of the modelling workspace: perspective (the document's camera, saved with
// the file) and three orthographic ones, each looking along a world axis.
enum class StandardView { Perspective, Top, Front, Right };
const char* viewName(StandardView view);

// The view's camera fitting the box: top looks down -z (y up on screen), front along +y and
// right along -x (z up); perspective: frameBounds from the front-right.
core::Camera standardView(StandardView view, const core::Bounds& bounds, double aspect);

// An orthographic camera with its eye moved along its view line so the whole box lies in
// front of it (two radii from the box's centre plane), the view itself unchanged; pans and
// zooms never lose geometry behind the eye. Perspective cameras come back as they are.
core::Camera keepInFront(const core::Camera& camera, const core::Bounds& bounds);

} // namespace editor
