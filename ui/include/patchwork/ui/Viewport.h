#pragma once
// The modelling view: shaded patches (tessellated through the core evaluator, exact normals),
// control nets, selection, grid and axes, seen through the document's pinhole camera.
#include "patchwork/editor/Document.h"
#include "patchwork/editor/Picking.h"

#include "patchwork/core/Tessellator.h"
#include "patchwork/render/PatchPieces.h"

#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLWidget>

#include <map>
#include <memory>
#include <set>

class QRubberBand;

namespace editor {
class Editor;
}

namespace ui {

class ViewportGl; // GL resources, defined in the .cpp

class Viewport : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
    Q_OBJECT
public:
    explicit Viewport(editor::Editor* editor, QWidget* parent = nullptr);
    ~Viewport() override;

    void setShowControlNet(bool show);
    void setShowGrid(bool show);
    void setShowIsolines(bool show);
    void setDisplayTessellation(int stepsPerSpan); // per knot span, each direction
    // Overlays: the direct method's bounding boxes (coloured by depth), the display mesh.
    void setShowBoxes(bool show);
    void setShowWireframe(bool show);
    void setSubdivision(const render::SubdivisionSettings& settings);
    const render::SubdivisionSettings& subdivision() const { return m_subdivision; }
    size_t boxCount(); // boxes of the visible patches under the current subdivision
    int displayTessellation() const { return m_steps; }
    bool showControlNet() const { return m_showNet; }
    bool showGrid() const { return m_showGrid; }
    bool showIsolines() const { return m_showIsolines; }
    bool showBoxes() const { return m_showBoxes; }

    void frameAll();
    void frameSelection();

    // The display tessellation of every visible patch, brought up to date.
    const std::map<core::ObjectId, core::TriangleMesh>& displayMeshes();
    core::Ray cursorRay(const QPointF& position) const;

signals:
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

private:
    enum class Mode { None, Orbit, Pan, PendingDrag, Drag, RubberBand };

    void releaseGl();
    void markAllDirty();
    void updateHover(const QPointF& position);
    void beginDrag();
    void dragTo(const QPointF& position);
    void endDrag();
    double aspect() const;

    editor::Editor* m_editor;
    editor::Document* m_document;
    std::unique_ptr<ViewportGl> m_gl;
    QMetaObject::Connection m_contextConnection;
    std::map<core::ObjectId, core::TriangleMesh> m_meshes;
    std::set<core::ObjectId> m_dirty;
    bool m_allDirty = true;
    int m_steps = 8;
    bool m_showNet = true, m_showGrid = true, m_showIsolines = false;
    bool m_showBoxes = false, m_showWireframe = false;
    render::SubdivisionSettings m_subdivision;
    std::map<core::ObjectId, std::vector<render::PatchPiece>> m_pieces; // cache for the overlay
    const std::vector<render::PatchPiece>& piecesOf(const core::PatchObject& patch);

    Mode m_mode = Mode::None;
    QPointF m_pressPosition, m_lastPosition;
    QRubberBand* m_rubberBand = nullptr;
    // Drag state: the grabbed point, the plane it moves in, and where the selection started.
    glm::dvec3 m_dragAnchor{0.0};
    std::vector<editor::ControlPointRef> m_dragPoints;
    std::vector<glm::dvec3> m_dragStart;
    int m_dragId = 0;
    bool m_dragPushed = false;
    char m_axisConstraint = 0; // 'x', 'y', 'z' while the key is held
};

} // namespace ui
