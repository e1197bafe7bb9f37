#pragma once
// One modelling view: shaded patches (tessellated through the core evaluator, exact normals),
// control nets, selection, grid and axes. The perspective view looks through the document's
// camera (saved with the file); top, front and right keep an orthographic camera of their own,
// pan and zoom but do not orbit. Views of one window share one display tessellation.
#include "patchwork/editor/CameraControl.h"
#include "patchwork/editor/Document.h"
#include "patchwork/editor/Picking.h"

#include "patchwork/ui/DisplayMeshCache.h"
#include "patchwork/ui/DragController.h"
#include "patchwork/ui/Gizmo.h"
#include "patchwork/ui/Overlays.h"

#include "patchwork/core/Tessellator.h"
#include "patchwork/render/Analysis.h"
#include "patchwork/render/PatchPieces.h"

#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLWidget>

#include <map>
#include <memory>
#include <optional>

class QRubberBand;

namespace editor {
class Editor;
}

namespace ui {

class ViewportRenderer; // GL resources (ui/src)

class Viewport : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
    Q_OBJECT
public:
    explicit Viewport(editor::Editor* editor, QWidget* parent = nullptr);
    Viewport(editor::Editor* editor, std::shared_ptr<DisplayMeshCache> cache,
             editor::StandardView kind, QWidget* parent = nullptr);
    ~Viewport() override;

    editor::StandardView kind() const { return m_kind; }
    // What this view looks through, and moving it (the perspective view moves the document's).
    const core::Camera& camera() const;
    void setCamera(const core::Camera& camera);
    // The active view (the render window traces it) is outlined.
    void setActive(bool active);
    bool isActive() const { return m_active; }

    void setShowControlNet(bool show);
    void setShowGrid(bool show);
    void setShowIsolines(bool show);
    void setDisplayTessellation(int stepsPerSpan); // per knot span, each direction
    // Overlays: the direct method's bounding boxes (coloured by depth), the display mesh.
    void setShowBoxes(bool show);
    void setShowWireframe(bool show);
    void setShowTrimCurves(bool show);
    // Analysis shading (View > Analysis), the ray tracer's colour maps: curvature per vertex of
    // the display tessellation from the exact surface at the vertex, zebra and isophotes per
    // fragment from the interpolated normal. nullopt: lighting.
    void setAnalysis(std::optional<render::AnalysisMode> mode, int stripes = 12);
    std::optional<render::AnalysisMode> analysis() const { return m_analysis; }
    double analysisRange() const { return m_analysisRange; }
    // The continuity overlay: patch edges coloured by class (the Analysis dock fills it).
    void setContinuityEdges(std::vector<ContinuityEdgeMark> edges);
    // The view's name in its corner and the active view's outline (off for clean grabs).
    void setShowTitle(bool show);
    void setSubdivision(const render::SubdivisionSettings& settings);
    const render::SubdivisionSettings& subdivision() const { return m_cache.subdivision(); }
    size_t boxCount(); // boxes of the visible patches under the current subdivision
    int displayTessellation() const { return m_cache.steps(); }
    bool showControlNet() const { return m_showNet; }
    bool showGrid() const { return m_showGrid; }
    bool showIsolines() const { return m_showIsolines; }
    bool showBoxes() const { return m_showBoxes; }
    bool showTrimCurves() const { return m_showTrimCurves; }

    // Snapping of dragged points: to the grid (its spacing as drawn), to other control points
    // and patch corners under the cursor. A cue marks where a drag snapped.
    void setSnapToGrid(bool on) { m_snapGrid = on; }
    void setSnapToPoints(bool on) { m_snapPoints = on; }
    bool snapToGrid() const { return m_snapGrid; }
    bool snapToPoints() const { return m_snapPoints; }
    // The move gizmo at the selected points' centre (none without selected points).
    std::optional<Gizmo> gizmo() const;
    // While dragging: what has been typed for the distance ("1.5"), Enter applies it.
    const QString& typedDistance() const { return m_typed; }

    void frameAll();
    // View > Orthographic (5): the same view with parallel rays, and back.
    void setOrthographic(bool on);
    void frameSelection();

    // Cut a hole by dragging on a patch: a round one from its centre out, or a rectangle from
    // corner to corner, in the patch's (u, v); one undo step; Esc cancels. One hole per use.
    enum class HoleTool { None, Round, Rectangle };
    void setHoleTool(HoleTool tool);
    HoleTool holeTool() const { return m_holeTool; }

    // Draw a curve in space by clicking its control points on the view's construction plane
    // (XY from the top and in perspective, XZ from the front, YZ from the right); Enter makes
    // it (one undo step: degree 3, or less for fewer than four points), Esc cancels.
    void setDrawCurve(bool on);
    bool isDrawingCurve() const { return m_drawCurve; }
    // Where a click lands on the construction plane (snapped as set), or nullopt.
    std::optional<glm::dvec3> onConstructionPlane(const QPointF& position) const;

    // The display tessellation of every visible patch, brought up to date.
    const std::map<core::ObjectId, core::TriangleMesh>& displayMeshes();
    core::Ray cursorRay(const QPointF& position) const;

signals:
    void activated(); // pressed or focused: becomes the active view
    void cameraChanged();
    void hoverInfo(const QString& text);
    void statusMessage(const QString& text);

protected:
    void initializeGL() override;
    void resizeGL(int width, int height) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void focusInEvent(QFocusEvent* event) override;

private:
    enum class Mode { None, Orbit, Pan, PendingDrag, Drag, HandleDrag, RubberBand, DrawHole };

    void releaseGl();
    void markAllDirty();
    void updateHover(const QPointF& position);
    void beginDrag();
    void dragTo(const QPointF& position);
    void endDrag();
    double aspect() const;
    bool beginHole(const QPointF& position);
    void dragHole(const QPointF& position);
    void finishHole();
    std::vector<core::TrimLoop> holePreview() const; // the loop being drawn, on its patch
    std::optional<editor::ControlPointRef> pointUnder(const QPointF& position) const;
    bool typeDistance(QKeyEvent* event); // digits, '.', '-', Backspace, Enter during a drag
    bool curveToolKey(QKeyEvent* event);
    void addCurvePoint(const QPointF& position);
    void finishCurve();
    std::optional<core::NurbsCurve> curvePreview() const;
    QString constructionPlaneName() const;
    void applyTypedDistance();
    void dragHandle(const QPointF& position);
    void applyHandleMap(const glm::dmat4& m, const QString& what);

    editor::Editor* m_editor;
    editor::Document* m_document;
    std::unique_ptr<ViewportRenderer> m_gl;
    QMetaObject::Connection m_contextConnection;
    std::shared_ptr<DisplayMeshCache> m_sharedCache;
    DisplayMeshCache& m_cache;
    editor::StandardView m_kind = editor::StandardView::Perspective;
    core::Camera m_ownCamera; // orthographic views
    bool m_framed = false;    // an orthographic view framed the scene once it knew its size
    bool m_active = false;
    bool m_showNet = true, m_showGrid = true, m_showIsolines = false;
    bool m_showBoxes = false, m_showWireframe = false, m_showTrimCurves = true;
    bool m_showTitle = true;
    std::vector<ContinuityEdgeMark> m_continuityEdges;
    OverlayGeometry m_overlays; // the last frame's lines and points: their buffers are reused
    std::optional<render::AnalysisMode> m_analysis;
    int m_stripes = 12;
    double m_analysisRange = 1.0;
    // Per patch: the mesh version the values were computed for, and the values.
    std::map<core::ObjectId, std::pair<uint64_t, std::vector<float>>> m_analysisValues;
    uint64_t m_analysisEpoch = 1; // bumped when the mode changes: every value list goes stale
    void updateAnalysisValues(const std::map<core::ObjectId, core::TriangleMesh>& meshes);

    Mode m_mode = Mode::None;
    HoleTool m_holeTool = HoleTool::None;
    core::ObjectId m_holePatch = 0;
    glm::dvec2 m_holeFrom{0.0}, m_holeTo{0.0}; // (u, v) under the press and the cursor
    QPointF m_pressPosition, m_lastPosition;
    QRubberBand* m_rubberBand = nullptr;
    DragController m_drag;
    glm::dvec3 m_grabbed{0.0}; // the control point under the press
    bool m_dragPushed = false;
    bool m_snapGrid = false, m_snapPoints = false;
    std::optional<glm::dvec3> m_snapCue; // where the last drag step snapped
    GizmoPick m_gizmoHover;              // the handle under the cursor
    GizmoPick m_handle;                  // a plane, ring or scale handle being dragged
    Gizmo m_handleGizmo;                 // the gizmo as it was when it was grabbed
    core::Ray m_handlePress{};
    std::vector<editor::ControlPointRef> m_handlePoints;
    std::vector<glm::dvec3> m_handleStart;
    int m_handleDragId = 1 << 20;        // merges one handle drag's moves into one step
    bool m_gizmoDrag = false;            // the drag's axis came from the gizmo
    QString m_typed;
    bool m_drawCurve = false;
    std::vector<glm::dvec3> m_curvePoints;    // clicked so far
    std::optional<glm::dvec3> m_curveCursor; // where the next click would land
};

} // namespace ui
