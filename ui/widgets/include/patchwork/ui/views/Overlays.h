#pragma once
// What the viewport draws as lines and points, built without GL (tested on their own): the
// ground grid and axes, polylines, knot isolines, control nets, the tessellation wireframe
// and the direct method's bounding boxes.
#include "patchwork/core/Bounds.h"
#include "patchwork/core/Scene.h"
#include "patchwork/core/Tessellator.h"
#include "patchwork/render/PatchPieces.h"

#include <glm/vec3.hpp>

#include <vector>

namespace editor {
class Document;
enum class StandardView;
}

namespace ui {

class DisplayMeshCache;

struct ColoredVertex {
    float x, y, z, r, g, b;
};
using LineList = std::vector<ColoredVertex>; // two vertices a segment (GL_LINES)

namespace colours {
inline constexpr glm::vec3 kNet{0.55f, 0.57f, 0.62f};
inline constexpr glm::vec3 kCurrentNet{1.0f, 0.62f, 0.15f};
inline constexpr glm::vec3 kSelectedPoint{1.0f, 0.95f, 0.3f};
inline constexpr glm::vec3 kIsoline{0.12f, 0.12f, 0.14f};
inline constexpr glm::vec3 kGrid{0.16f, 0.17f, 0.19f};
inline constexpr glm::vec3 kTrimCurve{0.1f, 0.85f, 0.95f};
inline constexpr glm::vec3 kCurve{0.85f, 0.85f, 0.9f};
inline constexpr glm::vec3 kSelectedCurve{1.0f, 0.88f, 0.35f};
} // namespace colours

inline constexpr int kIsolineSamples = 64; // segments per knot isoline
inline constexpr int kMaxDepthColours = 5; // boxes at this depth and deeper share the last

void addPoint(std::vector<ColoredVertex>& out, const glm::dvec3& p, const glm::vec3& colour);
void addSegment(LineList& out, const glm::dvec3& a, const glm::dvec3& b, const glm::vec3& colour);

// The grid's spacing for a scene of this radius: a power of ten (what grid snapping uses).
double gridStep(double radius);
// The spacing of the grid the views draw around a scene of these bounds (an empty scene as
// the cube [-1, 1]^3): what snapping to the grid uses, so points land on lines the user sees.
double sceneGridStep(core::Bounds bounds);
// Where a view's grid lies: perpendicular to world axis `normalAxis` (2: the ground), at 0 or
// just behind the scene as the view sees it (side -1: below its lowest point, +1: beyond its
// highest), so no grid line cuts a surface.
struct GridPlane {
    int normalAxis = 2;
    int side = -1;
};
// Each standard view's grid lies in the plane it looks at, behind the scene.
GridPlane gridPlaneOf(editor::StandardView view);
// A grid in that plane around `bounds`, spaced gridStep(radius), and the x, y, z axes in red,
// green, blue.
void addGrid(LineList& lines, const core::Bounds& bounds, double radius, GridPlane plane = {});
// The curves of the surface at every interior and end knot, in both directions.
void addKnotIsolines(LineList& lines, const core::BSplineSurface& surface);
// Net lines between neighbouring control points, and the points themselves.
void addControlNet(LineList& lines, std::vector<ColoredVertex>& points,
                   const core::BSplineSurface& surface, const glm::vec3& colour);
void addWireframe(LineList& lines, const core::TriangleMesh& mesh);
// A patch edge (core::edgeName numbering) as kIsolineSamples + 1 points on the surface, which
// DisplayMeshCache keeps per patch for the continuity overlay; and segments along a polyline.
std::vector<glm::vec3> patchEdgePolyline(const core::BSplineSurface& surface, int edge);
void addPolyline(LineList& lines, const std::vector<glm::vec3>& points, const glm::vec3& colour);
// The colour of a continuity class (-1 none, 0 G0, 1 G1, 2 G2), as CAD systems draw them.
glm::vec3 continuityColour(int continuity);

// A curve in space, kIsolineSamples segments per knot span, and its control polygon and points.
void addCurve(LineList& lines, std::vector<ColoredVertex>& points, const core::NurbsCurve& curve,
              bool controlPolygon, bool selected);
// The patch's trim curves on the surface, kIsolineSamples segments per knot span (at least 4 a
// span, kIsolineSamples a curve, for curves of many spans).
void addTrimCurves(LineList& lines, const core::PatchObject& patch, const glm::vec3& colour);
// The twelve edges of each piece's box, coloured by depth (green shallow, red deep).
void addBoxes(LineList& lines, const render::PatchPieces& pieces);
glm::vec3 depthColour(int depth);

// A patch edge drawn in the continuity overlay (Analysis dock); `highlighted` drawn white.
struct ContinuityEdgeMark {
    core::ObjectId patch;
    int edge;
    int continuity;
    bool highlighted = false;
};

struct OverlayOptions {
    bool grid = true, controlNet = true, isolines = false, boxes = false, wireframe = false;
    bool trimCurves = true;
    // Nets and trim curves of every patch, or of the current one only (an imported assembly's
    // thousands of faces: their nets are noise until one is picked).
    bool allPatches = true;
    GridPlane gridPlane;
    std::vector<ContinuityEdgeMark> continuityEdges;
};

struct OverlayGeometry {
    LineList lines;
    std::vector<ColoredVertex> points;   // control points
    std::vector<ColoredVertex> selected; // selected control points, drawn larger
    size_t boxes = 0;                    // boxes drawn
};

// Everything the viewport draws over the shaded surfaces for the document as it is now,
// written into `out` (emptied first; its buffers keep their capacity, so a view repainting a
// large model every frame does not allocate and copy them again).
void buildOverlays(const editor::Document& document, DisplayMeshCache& cache,
                   const OverlayOptions& options, const core::Bounds& bounds, double radius,
                   OverlayGeometry& out);

} // namespace ui
