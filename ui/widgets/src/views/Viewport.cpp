#include "patchwork/ui/views/Viewport.h"

#include "views/ViewportRenderer.h"

#include "patchwork/editor/CameraControl.h"
#include "patchwork/editor/Editor.h"
#include "patchwork/ui/views/Overlays.h"

#include "patchwork/core/Lighting.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace ui {

Viewport::Viewport(editor::Editor* editor, QWidget* parent)
    : Viewport(editor, std::make_shared<DisplayMeshCache>(), editor::StandardView::Perspective,
               parent) {}

Viewport::Viewport(editor::Editor* editor, std::shared_ptr<DisplayMeshCache> cache,
                   editor::StandardView kind, QWidget* parent)
    : QOpenGLWidget(parent), m_editor(editor), m_document(editor->document()),
      m_sharedCache(std::move(cache)), m_cache(*m_sharedCache), m_kind(kind) {
    setObjectName(QString::fromLatin1(editor::viewName(kind)));
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(320, 240);
    auto everything = [this] {
        markAllDirty();
        if (m_gl)
            m_gl->forgetMeshes();
    };
    connect(m_document, &editor::Document::sceneReset, this, everything);
    connect(m_document, &editor::Document::renderSizeChanged, this, qOverload<>(&Viewport::update));
    // A new scene: the orthographic views look at all of it.
    connect(m_document, &editor::Document::sceneReset, this, [this] {
        if (m_kind != editor::StandardView::Perspective)
            m_framed = false, frameAll();
    });
    connect(m_document, &editor::Document::structureChanged, this, everything);
    connect(m_document, &editor::Document::patchChanged, this, [this](core::ObjectId id) {
        m_cache.invalidate(id);
        update();
    });
    connect(m_document, &editor::Document::materialChanged, this, qOverload<>(&Viewport::update));
    connect(m_document, &editor::Document::curveChanged, this, qOverload<>(&Viewport::update));
    connect(m_document, &editor::Document::selectionChanged, this, qOverload<>(&Viewport::update));
    connect(m_document, &editor::Document::viewCameraChanged, this, [this] {
        if (m_kind == editor::StandardView::Perspective) {
            update();
            emit cameraChanged();
        }
    });
    if (m_kind != editor::StandardView::Perspective)
        m_ownCamera = editor::standardView(m_kind, m_document->scene().bounds(), 4.0 / 3.0);
}

const core::Camera& Viewport::camera() const {
    return m_kind == editor::StandardView::Perspective ? m_document->viewCamera() : m_ownCamera;
}

void Viewport::setCamera(const core::Camera& camera) {
    if (m_kind == editor::StandardView::Perspective) {
        m_document->setViewCamera(camera);
        return;
    }
    m_ownCamera = editor::keepInFront(camera, m_document->scene().bounds());
    update();
    emit cameraChanged();
}

void Viewport::setActive(bool active) {
    if (m_active == active)
        return;
    m_active = active;
    update();
}

void Viewport::focusInEvent(QFocusEvent* event) {
    emit activated();
    QOpenGLWidget::focusInEvent(event);
}

Viewport::~Viewport() {
    // The base class destroys the context after this body: the slot must not run then.
    disconnect(m_contextConnection);
    makeCurrent();
    releaseGl();
    doneCurrent();
}

void Viewport::releaseGl() {
    m_gl.reset();
}

void Viewport::markAllDirty() {
    m_cache.invalidateAll();
    update();
}

size_t Viewport::boxCount() {
    size_t n = 0;
    for (const auto& p : m_document->scene().patches)
        if (m_document->isVisible(p.id))
            n += m_cache.boxes(p).size();
    return n;
}

double Viewport::aspect() const {
    return double(std::max(1, width())) / std::max(1, height());
}

const std::map<core::ObjectId, core::TriangleMesh>& Viewport::displayMeshes() {
    return m_cache.meshes(*m_document);
}

core::Ray Viewport::cursorRay(const QPointF& p) const {
    return camera().ray(p.x(), p.y(), std::max(1, width()), std::max(1, height()));
}

void Viewport::initializeGL() {
    initializeOpenGLFunctions();
    QOpenGLFunctions_3_3_Core& functions = *this; // the base is protected: convert here
    m_gl = std::make_unique<ViewportRenderer>(functions);
    QString problem;
    if (!m_gl->initialize(problem)) {
        qWarning("viewport: %s", qPrintable(problem));
        emit statusMessage(tr("The viewport cannot draw: %1").arg(problem));
        m_gl.reset();
        return;
    }
    markAllDirty();
    // GL objects belong to this context: free them with it, not later.
    m_contextConnection = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        makeCurrent();
        releaseGl();
        doneCurrent();
    });
}

void Viewport::resizeGL(int, int) {
    if (!m_framed && m_kind != editor::StandardView::Perspective) { // now the aspect is known
        m_framed = true;
        m_ownCamera = editor::standardView(m_kind, m_document->scene().bounds(), aspect());
    }
    update();
}

void Viewport::paintGL() {
    const glm::dvec3 background(core::linearToSrgb(core::kBackground.x),
                                core::linearToSrgb(core::kBackground.y),
                                core::linearToSrgb(core::kBackground.z));
    glClearColor(float(background.x), float(background.y), float(background.z), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!m_gl)
        return;
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_PROGRAM_POINT_SIZE);

    const core::Scene& scene = m_document->scene();
    core::Bounds bounds = scene.bounds();
    if (m_kind != editor::StandardView::Perspective) // edits since the last pan or zoom
        m_ownCamera = editor::keepInFront(m_ownCamera, bounds);
    const core::Camera& camera = this->camera();
    if (bounds.empty())
        bounds.add(glm::dvec3(-1.0)), bounds.add(glm::dvec3(1.0));
    const double radius = std::max(0.5 * glm::length(bounds.extent()), 1e-3);
    const double distance = glm::length(bounds.center() - camera.eye);
    const double zFar = distance + 4.0 * radius;
    const double zNear = std::max(zFar * 1e-4, distance - 2.0 * radius);
    const glm::mat4 viewProjection(camera.projectionMatrix(aspect(), zNear, zFar) *
                                   camera.viewMatrix());

    // --- shaded surfaces, lit exactly as the ray tracer lights them
    const auto& meshes = displayMeshes();
    m_gl->beginSurfaces(viewProjection, camera, core::effectiveLighting(scene, camera));
    m_analysis.update(*m_document, m_cache, meshes);
    if (m_analysis.mode())
        m_gl->setAnalysis(m_analysis.shaderMode(), m_analysis.range(), m_analysis.stripes());
    for (const auto& [id, mesh] : meshes)
        m_gl->drawPatch(id, mesh, m_analysis.uploadVersion(m_cache.version(id)),
                        m_document->patch(id)->material,
                        id == m_document->currentPatch() && !m_analysis.mode(), m_analysis.values(id));
    m_gl->drawMeshes(scene, [this](core::ObjectId id) { return m_document->isVisible(id); });
    m_gl->endSurfaces();

    // --- lines and points, rebuilt every frame into buffers kept from the last one
    OverlayGeometry& overlays = m_overlays;
    buildOverlays(*m_document, m_cache,
                  {m_showGrid, m_showNet, m_showIsolines, m_showBoxes, m_showWireframe,
                   m_showTrimCurves, m_allPatchOverlays, gridPlaneOf(m_kind), m_continuityEdges},
                  bounds, radius, overlays);
    drawTools(viewProjection, overlays.lines);
    paintRenderFrame();
    paintLegendAndTitle(overlays.boxes);
}

void Viewport::drawTools(const glm::mat4& viewProjection, LineList& sceneLines) {
    ToolOverlay tools;
    m_tools.drawOverlay(tools);
    sceneLines.insert(sceneLines.end(), tools.scene.begin(), tools.scene.end());
    m_gl->drawLines(viewProjection, sceneLines, m_overlays.points, m_overlays.selected);
    if (!tools.handles.empty()) { // handles over everything: they are not geometry
        glDisable(GL_DEPTH_TEST);
        m_gl->drawLines(viewProjection, tools.handles, {}, {});
        glEnable(GL_DEPTH_TEST);
    }
}

std::optional<QRectF> Viewport::renderFrame() const {
    const auto size = m_document->scene().renderSize;
    if (!size)
        return std::nullopt;
    const double w = height() * double(size->width) / size->height;
    return QRectF((width() - w) / 2, 0, w, height());
}

void Viewport::paintRenderFrame() {
    const auto frame = renderFrame();
    if (!m_showRenderFrame || !frame)
        return;
    QPainter painter(this);
    QPainterPath outside;
    outside.addRect(rect());
    outside.addRect(*frame); // odd-even: the frame stays clear
    painter.fillPath(outside, QColor(0, 0, 0, 110));
    painter.setPen(QPen(QColor(255, 255, 255, 170), 1, Qt::DashLine));
    painter.drawRect(frame->adjusted(0.5, 0.5, -0.5, -0.5));
    const auto size = *m_document->scene().renderSize;
    painter.drawText(frame->intersected(QRectF(rect())).adjusted(6, 0, -6, -6), Qt::AlignRight | Qt::AlignBottom,
                     tr("%1 x %2%3").arg(size.width).arg(size.height)
                         .arg(frame->width() > width() + 0.5 ? tr(" (wider than this view)") : QString()));
}

void Viewport::paintLegendAndTitle(size_t boxes) {
    const bool legend = m_analysis.curvature();
    if (!m_showTitle && !m_showBoxes && !legend)
        return;
    QPainter painter(this);
    m_analysis.paintLegend(painter, width(), height());
    if (!m_showTitle && !m_showBoxes)
        return;
    painter.setPen(QColor(230, 230, 230));
    const QString title = m_showTitle ? QString::fromLatin1(editor::viewName(m_kind)) : QString();
    painter.drawText(QRect(8, 6, width() - 16, 20), Qt::AlignLeft,
                     title + (m_showBoxes ? tr(" · %n box(es), flatness %1, depth %2", nullptr,
                                               int(boxes))
                                                .arg(subdivision().flatness)
                                                .arg(subdivision().maxDepth)
                                          : QString()));
    if (m_active && m_showTitle) {
        painter.setPen(QPen(QColor(255, 158, 38), 2));
        painter.drawRect(QRectF(1, 1, width() - 2, height() - 2));
    }
}

// ---------------------------------------------------------------- interaction: to the tools

void Viewport::frameAll() {
    setCamera(editor::frame(camera(), m_document->scene().bounds(), aspect()));
}

void Viewport::setOrthographic(bool on) {
    if (m_kind == editor::StandardView::Perspective) // the others are orthographic by nature
        setCamera(editor::withOrthographic(camera(), on));
}

void Viewport::frameSelection() {
    setCamera(editor::frame(camera(), editor::selectionBounds(*m_document), aspect()));
}

void Viewport::setTool(std::unique_ptr<ViewportTool> tool) {
    const bool any = tool != nullptr;
    m_tools.setTool(std::move(tool));
    if (any)
        setFocus(); // its keys (Enter, Esc) come here
    update();
}

ToolInput Viewport::input(const QMouseEvent* event) {
    ToolInput in{event->position(), m_lastPosition, event->button(), event->modifiers()};
    m_lastPosition = event->position();
    return in;
}

void Viewport::mousePressEvent(QMouseEvent* event) {
    emit activated();
    m_lastPosition = event->position();
    m_tools.press(input(event));
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
    m_tools.move(input(event));
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
    m_tools.release(input(event));
}

void Viewport::wheelEvent(QWheelEvent* event) {
    constexpr double kWheelStepDegrees = 120.0; // angleDelta units of one wheel notch
    m_tools.wheel(event->position(), event->angleDelta().y() / kWheelStepDegrees);
}

void Viewport::keyPressEvent(QKeyEvent* event) {
    if (!m_tools.key(event))
        QOpenGLWidget::keyPressEvent(event);
}

void Viewport::keyReleaseEvent(QKeyEvent* event) {
    if (!m_tools.keyRelease(event))
        QOpenGLWidget::keyReleaseEvent(event);
}

} // namespace ui
