#pragma once
// One modelling view: shaded patches (tessellated through the core evaluator, exact normals),
// control nets, selection, grid and axes. The perspective view looks through the document's
// camera (saved with the file); top, front and right keep an orthographic camera of their own,
// pan and zoom but do not orbit. Views of one window share one display tessellation.
#include "patchwork/editor/CameraControl.h"
#include "patchwork/editor/Document.h"
#include "patchwork/editor/Picking.h"

#include "patchwork/ui/tools/ToolChain.h"
#include "patchwork/ui/tools/ViewportTool.h"
#include "patchwork/ui/views/AnalysisShading.h"
#include "patchwork/ui/views/DisplayMeshCache.h"
#include "patchwork/ui/views/Gizmo.h"
#include "patchwork/ui/views/Overlays.h"

#include "patchwork/core/Tessellator.h"
#include "patchwork/render/Analysis.h"
#include "patchwork/render/PatchPieces.h"

#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLWidget>

#include <map>
#include <memory>
#include <optional>

namespace editor {
class Editor;
}

namespace ui {

class ViewportRenderer; // GL resources (ui/src)

// The view is its tools' host (tools/ViewportTool.h): they see it only through that.
class Viewport : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core, public ToolHost {
    Q_OBJECT
public:
    explicit Viewport(editor::Editor* editor, QWidget* parent = nullptr);
    Viewport(editor::Editor* editor, std::shared_ptr<DisplayMeshCache> cache,
             editor::StandardView kind, QWidget* parent = nullptr);
    ~Viewport() override;

    editor::StandardView kind() const override { return m_kind; }
    // What this view looks through, and moving it (the perspective view moves the document's).
    const core::Camera& camera() const override;
    void setCamera(const core::Camera& camera) override;
    // The active view (the render window traces it) is outlined.
    void setActive(bool active);
    bool isActive() const { return m_active; }

    void setShowControlNet(bool show) { m_showNet = show, update(); }
    void setShowGrid(bool show) { m_showGrid = show, update(); }
    void setShowIsolines(bool show) { m_showIsolines = show, update(); }
    void setDisplayTessellation(int stepsPerSpan) { m_cache.setSteps(stepsPerSpan), update(); } // per span
    // Overlays: the direct method's bounding boxes (coloured by depth), the display mesh.
    void setShowBoxes(bool show) { m_showBoxes = show, update(); }
    void setShowWireframe(bool show) { m_showWireframe = show, update(); }
    void setShowTrimCurves(bool show) { m_showTrimCurves = show, update(); }
    void setAllPatchOverlays(bool all) { m_allPatchOverlays = all, update(); }
    // Analysis shading (View > Analysis), the ray tracer's colour maps: curvature per vertex of
    // the display tessellation from the exact surface at the vertex, zebra and isophotes per
    // fragment from the interpolated normal. nullopt: lighting.
    void setAnalysis(std::optional<render::AnalysisMode> mode, int stripes = 12) {
        m_analysis.set(mode, stripes), update();
    }
    std::optional<render::AnalysisMode> analysis() const { return m_analysis.mode(); }
    double analysisRange() const { return m_analysis.range(); }
    // The continuity overlay: patch edges coloured by class (the Analysis dock fills it).
    void setContinuityEdges(std::vector<ContinuityEdgeMark> edges) { m_continuityEdges = std::move(edges), update(); }
    // The view's name in its corner and the active view's outline (off for clean grabs).
    void setShowTitle(bool show) { m_showTitle = show, update(); }
    // View > Render Frame: what a render at the scene's render size covers of this view (the
    // camera's vertical field of view spans the height; the aspect sets the width), the rest
    // dimmed. Its rectangle in widget pixels, nullopt without a render size.
    void setShowRenderFrame(bool show) { m_showRenderFrame = show, update(); }
    std::optional<QRectF> renderFrame() const;
    void setSubdivision(const render::SubdivisionSettings& settings) { m_cache.setSubdivision(settings), update(); }
    const render::SubdivisionSettings& subdivision() const { return m_cache.subdivision(); }
    size_t boxCount(); // boxes of the visible patches under the current subdivision
    int displayTessellation() const { return m_cache.steps(); }
    bool showControlNet() const { return m_showNet; }
    bool showGrid() const { return m_showGrid; }
    bool showIsolines() const { return m_showIsolines; }
    bool showBoxes() const { return m_showBoxes; }
    bool showTrimCurves() const { return m_showTrimCurves; }
    bool allPatchOverlays() const { return m_allPatchOverlays; }

    // Snapping of dragged points: to the grid (its spacing as drawn), to other control points
    // and patch corners under the cursor. A cue marks where a drag snapped.
    void setSnapToGrid(bool on) { m_snapGrid = on; }
    void setSnapToPoints(bool on) { m_snapPoints = on; }
    bool snapToGrid() const override { return m_snapGrid; }
    bool snapToPoints() const override { return m_snapPoints; }
    // The move gizmo at the selected points' centre (none without selected points).
    std::optional<Gizmo> gizmo() const { return m_tools.gizmo(); }

    void frameAll();
    // View > Orthographic (5): the same view with parallel rays, and back.
    void setOrthographic(bool on);
    void frameSelection();

    // A one-use tool in charge of the left button (tools/CurveTool.h, tools/HoleTool.h; made
    // with this view as its host), until it is finished or Esc; nullptr: back to selecting.
    void setTool(std::unique_ptr<ViewportTool> tool);
    ViewportTool* tool() const { return m_tools.tool(); }
    template <class Tool> Tool* toolAs() const { return dynamic_cast<Tool*>(tool()); }

    // The display tessellation of every visible patch, brought up to date.
    const std::map<core::ObjectId, core::TriangleMesh>& displayMeshes() override;
    core::Ray cursorRay(const QPointF& position) const override;

    // ToolHost
    editor::Editor& toolEditor() override { return *m_editor; }
    editor::Document& toolDocument() override { return *m_document; }
    QSize viewSize() const override { return {std::max(1, width()), std::max(1, height())}; }
    QWidget* toolWidget() override { return this; }
    void setToolCursor(Qt::CursorShape shape) override { setCursor(shape); }
    void showStatus(const QString& text) override { emit statusMessage(text); }
    void showHover(const QString& text) override { emit hoverInfo(text); }
    void redraw() override { update(); }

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
    void releaseGl();
    void markAllDirty();
    double aspect() const;
    ToolInput input(const QMouseEvent* event);
    void drawTools(const glm::mat4& viewProjection, LineList& sceneLines);
    void paintLegendAndTitle(size_t boxes);
    void paintRenderFrame();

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
    bool m_allPatchOverlays = true; // OverlayOptions::allPatches
    bool m_showTitle = true;
    bool m_showRenderFrame = true;
    std::vector<ContinuityEdgeMark> m_continuityEdges;
    OverlayGeometry m_overlays; // the last frame's lines and points: their buffers are reused
    AnalysisShading m_analysis;

    bool m_snapGrid = false, m_snapPoints = false;
    QPointF m_lastPosition;
    ToolChain m_tools{*this};
};

} // namespace ui
