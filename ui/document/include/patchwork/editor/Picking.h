#pragma once
// Screen-space picking of control points and surfaces; pure, shared by the viewport and tests.
#include "patchwork/editor/Document.h"

#include "patchwork/core/Tessellator.h"

#include <glm/vec2.hpp>

#include <map>
#include <optional>

namespace editor {

// Window position (x right, y down, pixels) of a world point, or nullopt behind the eye.
std::optional<glm::dvec2> projectToWindow(const core::Camera& camera, const glm::dvec3& p,
                                          int width, int height);

// The visible control point nearest to `cursor` within `radius` pixels, seen through `camera`
// (each view of the workspace has its own); among coincident ones the nearest the eye.
std::optional<ControlPointRef> pickControlPoint(const Document& document,
                                                const core::Camera& camera,
                                                const glm::dvec2& cursor, int width, int height,
                                                double radius);

// All visible control points of visible patches inside a window rectangle.
std::vector<ControlPointRef> pointsInRectangle(const Document& document,
                                               const core::Camera& camera, const glm::dvec2& a,
                                               const glm::dvec2& b, int width, int height);

// What a dragged point snaps to: a control point or a patch corner within `radius` pixels of
// the cursor (the nearest on screen), other than the points `skip` names.
struct SnapTarget {
    glm::dvec3 position;
    QString what; // "point (2, 1) of Tile 0,0", "corner of Tile 0,0"
};
std::optional<SnapTarget> pickSnapTarget(const Document& document, const core::Camera& camera,
                                         const glm::dvec2& cursor, int width, int height,
                                         double radius,
                                         const std::vector<ControlPointRef>& skip);

struct SurfacePick {
    core::ObjectId patch;
    double t, u, v;
};

// Nearest display triangle along the ray, over the given tessellations (by patch id).
std::optional<SurfacePick> pickSurface(const std::map<core::ObjectId, core::TriangleMesh>& meshes,
                                       const core::Ray& ray);
// The same over one patch's tessellation.
std::optional<SurfacePick> pickSurface(core::ObjectId patch, const core::TriangleMesh& mesh,
                                       const core::Ray& ray);

} // namespace editor
