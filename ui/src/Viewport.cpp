#include "patchwork/ui/Viewport.h"

#include "ViewportRenderer.h"

#include "patchwork/editor/CameraControl.h"
#include "patchwork/editor/Editor.h"
#include "patchwork/ui/Overlays.h"

#include "patchwork/core/Curvature.h"
#include "patchwork/core/Lighting.h"
#include "patchwork/modeling/Transform.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QLinearGradient>
#include <QPainter>
#include <QRubberBand>
#include <QWheelEvent>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace ui {

namespace {

constexpr double kPickRadiusPixels = 7.0;  // how near the cursor a control point is hit
constexpr double kOrbitRadiansPerPixel = 0.008;
constexpr double kZoomPerWheelStep = 0.85; // < 1: one notch forward zooms in
constexpr int kDragThresholdPixels = 3;    // a press moves this far before it is a drag
constexpr double kWheelStepDegrees = 120.0; // angleDelta units of one wheel notch

// Each view's grid lies in the plane it looks at, behind the scene.
GridPlane gridPlane(editor::StandardView kind) {
    switch (kind) {
    case editor::StandardView::Front:
        return {1, +1};
    case editor::StandardView::Right:
        return {0, -1};
    default:
        return {2, -1};
    }
}

} // namespace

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
    m_rubberBand = new QRubberBand(QRubberBand::Rectangle, this);
    auto everything = [this] {
        markAllDirty();
        if (m_gl)
            m_gl->forgetMeshes();
    };
    connect(m_document, &editor::Document::sceneReset, this, everything);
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

void Viewport::setShowControlNet(bool show) {
    m_showNet = show;
    update();
}
void Viewport::setShowGrid(bool show) {
    m_showGrid = show;
    update();
}
void Viewport::setShowIsolines(bool show) {
    m_showIsolines = show;
    update();
}
void Viewport::setDisplayTessellation(int steps) {
    m_cache.setSteps(steps);
    update();
}
void Viewport::setShowBoxes(bool show) {
    m_showBoxes = show;
    update();
}
void Viewport::setShowTrimCurves(bool show) {
    m_showTrimCurves = show;
    update();
}
void Viewport::setAnalysis(std::optional<render::AnalysisMode> mode, int stripes) {
    m_analysis = mode;
    m_stripes = std::max(1, stripes);
    ++m_analysisEpoch;
    m_analysisValues.clear();
    update();
}

void Viewport::updateAnalysisValues(const std::map<core::ObjectId, core::TriangleMesh>& meshes) {
    if (!m_analysis || !render::isCurvature(*m_analysis))
        return;
    bool changed = false;
    for (const auto& [id, mesh] : meshes) {
        auto& entry = m_analysisValues[id];
        if (entry.first == m_cache.version(id) && entry.second.size() == mesh.positions.size())
            continue;
        const auto* p = m_document->patch(id);
        entry.first = m_cache.version(id);
        entry.second.resize(mesh.positions.size());
        for (size_t k = 0; k < mesh.positions.size(); ++k) { // exact, at the vertex's (u, v)
            const core::Curvature c = core::curvature(
                core::evaluateDerivativesDeBoor(p->surface, mesh.uvs[k].x, mesh.uvs[k].y));
            entry.second[k] = float(render::curvatureValue(*m_analysis, c));
        }
        changed = true;
    }
    if (!changed)
        return;
    // The 98th percentile of |value| over every visible vertex, as the ray tracer ranges them.
    std::vector<float> values;
    for (const auto& [id, entry] : m_analysisValues)
        if (meshes.count(id))
            values.insert(values.end(), entry.second.begin(), entry.second.end());
    m_analysisRange = render::percentileRange(values);
}

void Viewport::setContinuityEdges(std::vector<ContinuityEdgeMark> edges) {
    m_continuityEdges = std::move(edges);
    update();
}
void Viewport::setShowTitle(bool show) {
    m_showTitle = show;
    update();
}
void Viewport::setShowWireframe(bool show) {
    m_showWireframe = show;
    update();
}
void Viewport::setSubdivision(const render::SubdivisionSettings& settings) {
    m_cache.setSubdivision(settings);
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
    updateAnalysisValues(meshes);
    if (m_analysis)
        m_gl->setAnalysis(render::isCurvature(*m_analysis)           ? 1
                          : *m_analysis == render::AnalysisMode::Zebra ? 2
                          : *m_analysis == render::AnalysisMode::Isophote ? 3
                                                                         : 4,
                          m_analysisRange, m_stripes);
    static const std::vector<float> kNoValues;
    for (const auto& [id, mesh] : meshes) {
        const auto values = m_analysisValues.find(id);
        const bool curvature = m_analysis && render::isCurvature(*m_analysis);
        // The version uploaded: the mesh's, and with values the analysis epoch too.
        const uint64_t version = curvature ? (m_cache.version(id) << 16) ^ m_analysisEpoch : m_cache.version(id);
        m_gl->drawPatch(id, mesh, version, m_document->patch(id)->material,
                        id == m_document->currentPatch() && !m_analysis,
                        curvature && values != m_analysisValues.end() ? values->second.second : kNoValues);
    }
    m_gl->drawMeshes(scene, [this](core::ObjectId id) { return m_document->isVisible(id); });
    m_gl->endSurfaces();

    // --- lines and points, rebuilt every frame into buffers kept from the last one
    OverlayGeometry& overlays = m_overlays;
    buildOverlays(*m_document, m_cache,
                  {m_showGrid, m_showNet, m_showIsolines, m_showBoxes, m_showWireframe,
                   m_showTrimCurves, gridPlane(m_kind), m_continuityEdges},
                  bounds, radius, overlays);
    if (m_mode == Mode::DrawHole)
        if (const auto* p = m_document->patch(m_holePatch)) {
            core::PatchObject preview = *p;
            preview.trims = holePreview();
            addTrimCurves(overlays.lines, preview, colours::kSelectedPoint);
        }
    m_gl->drawLines(viewProjection, overlays.lines, overlays.points, overlays.selected);
    // The gizmo and the snap cue over everything: they are handles, not geometry.
    LineList handles;
    if (m_mode == Mode::HandleDrag)
        addGizmo(handles, m_handleGizmo, camera, m_handle);
    else if (const auto g = gizmo())
        addGizmo(handles, *g, camera,
                 m_mode == Mode::Drag && m_gizmoDrag ? GizmoPick{GizmoPick::Axis, m_drag.axis() - 'x'}
                                                     : m_gizmoHover);
    if (m_drawCurve) { // the points so far, the curve they make, and where the next one goes
        std::vector<glm::dvec3> preview = m_curvePoints;
        if (m_curveCursor)
            preview.push_back(*m_curveCursor);
        for (size_t k = 0; k + 1 < preview.size(); ++k)
            addSegment(handles, preview[k], preview[k + 1], colours::kNet);
        if (const auto c = curvePreview()) {
            std::vector<ColoredVertex> unused;
            addCurve(handles, unused, *c, false, true);
        }
        const double size = 3.0 * camera.worldPerPixel(glm::length(camera.target - camera.eye), height());
        for (const glm::dvec3& q : m_curvePoints)
            addSnapCue(handles, q, camera, size);
    }
    if (m_snapCue && m_mode == Mode::Drag)
        addSnapCue(handles, *m_snapCue, camera,
                   4.0 * camera.worldPerPixel(glm::dot(*m_snapCue - camera.eye, camera.forward()),
                                              height()));
    if (!handles.empty()) {
        glDisable(GL_DEPTH_TEST);
        m_gl->drawLines(viewProjection, handles, {}, {});
        glEnable(GL_DEPTH_TEST);
    }

    const bool legend = m_analysis && render::isCurvature(*m_analysis);
    if (!m_showTitle && !m_showBoxes && !legend)
        return;
    QPainter painter(this);
    if (legend) { // the colour map in real units, bottom left
        const QRect bar(10, height() - 28, 160, 10);
        QLinearGradient gradient(bar.topLeft(), bar.topRight());
        for (double t : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
            const glm::dvec3 c = render::divergingColour(t);
            gradient.setColorAt(0.5 * (t + 1), QColor::fromRgbF(core::linearToSrgb(c.x), core::linearToSrgb(c.y),
                                                                core::linearToSrgb(c.z)));
        }
        painter.fillRect(bar, gradient);
        painter.setPen(QColor(230, 230, 230));
        painter.drawText(QRect(10, height() - 46, width() - 20, 16), Qt::AlignLeft,
                         tr("%1 curvature  -%2 · 0 · +%2 (1/length%3)")
                             .arg(QString::fromUtf8(render::toString(*m_analysis)))
                             .arg(m_analysisRange, 0, 'g', 3)
                             .arg(*m_analysis == render::AnalysisMode::Gaussian ? QStringLiteral("²") : QString()));
    }
    if (!m_showTitle && !m_showBoxes)
        return;
    painter.setPen(QColor(230, 230, 230));
    const QString title = m_showTitle ? QString::fromLatin1(editor::viewName(m_kind)) : QString();
    painter.drawText(QRect(8, 6, width() - 16, 20), Qt::AlignLeft,
                     title + (m_showBoxes ? tr(" · %n box(es), flatness %1, depth %2", nullptr,
                                               int(overlays.boxes))
                                                .arg(subdivision().flatness)
                                                .arg(subdivision().maxDepth)
                                          : QString()));
    if (m_active && m_showTitle) {
        painter.setPen(QPen(QColor(255, 158, 38), 2));
        painter.drawRect(QRectF(1, 1, width() - 2, height() - 2));
    }
}

std::optional<Gizmo> Viewport::gizmo() const {
    const auto& selected = m_document->selectedPoints();
    if (selected.empty())
        return std::nullopt;
    // One point: the gizmo sits on it exactly, so snaps put that very point on the target.
    const auto one = selected.size() == 1 ? m_document->pointPosition(selected[0]) : std::nullopt;
    const glm::dvec3 pivot = one ? *one : editor::selectionBounds(*m_document).center();
    return gizmoFor(camera(), pivot, height());
}

std::optional<editor::ControlPointRef> Viewport::pointUnder(const QPointF& position) const {
    return editor::pickControlPoint(*m_document, camera(), {position.x(), position.y()}, width(),
                                    height(),
                                    kPickRadiusPixels);
}

// ---------------------------------------------------------------- interaction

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

void Viewport::mousePressEvent(QMouseEvent* event) {
    emit activated();
    m_pressPosition = m_lastPosition = event->position();
    const bool alt = event->modifiers() & Qt::AltModifier;
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && alt)) {
        // Orthographic views show the world along an axis: they pan instead of orbiting.
        m_mode = shift || m_kind != editor::StandardView::Perspective ? Mode::Pan : Mode::Orbit;
        return;
    }
    if (event->button() == Qt::RightButton) {
        m_mode = Mode::Pan;
        return;
    }
    if (event->button() != Qt::LeftButton)
        return;
    if (m_holeTool != HoleTool::None) {
        if (beginHole(event->position()))
            m_mode = Mode::DrawHole;
        return;
    }
    if (m_drawCurve) {
        addCurvePoint(event->position());
        return;
    }
    if (const auto g = gizmo()) {
        const GizmoPick pick =
            pickGizmo(*g, camera(), {event->position().x(), event->position().y()}, width(), height());
        if (pick.kind == GizmoPick::Axis) { // an arrow: drag the selection along its axis
            m_drag.setAxis(char('x' + pick.axis));
            m_gizmoDrag = true;
            m_grabbed = g->pivot;
            m_mode = Mode::PendingDrag;
            return;
        }
        if (pick.kind != GizmoPick::None) { // a plane square, a scale square or a ring
            m_handle = pick;
            m_handleGizmo = *g;
            m_handlePress = cursorRay(event->position());
            m_handlePoints = m_document->selectedPoints();
            m_handleStart.clear();
            for (const auto& ref : m_handlePoints)
                m_handleStart.push_back(*m_document->pointPosition(ref));
            ++m_handleDragId;
            m_typed.clear();
            m_mode = Mode::HandleDrag;
            return;
        }
    }
    if (const auto hit = pointUnder(event->position())) {
        auto selection = m_document->selectedPoints();
        const auto found = std::find(selection.begin(), selection.end(), *hit);
        if (shift) {
            if (found != selection.end())
                selection.erase(found);
            else
                selection.push_back(*hit);
        } else if (found == selection.end()) {
            selection = {*hit};
        }
        m_document->setSelectedPoints(selection); // makes its patch or curve the current one
        m_grabbed = *m_document->pointPosition(*hit);
        m_mode = std::find(selection.begin(), selection.end(), *hit) != selection.end()
                     ? Mode::PendingDrag
                     : Mode::None;
        return;
    }
    if (const auto pick = editor::pickSurface(displayMeshes(), cursorRay(event->position()))) {
        m_document->setCurrentPatch(pick->patch);
        if (!shift)
            m_document->setSelectedPoints({});
        m_mode = Mode::None;
        return;
    }
    if (!shift)
        m_document->setSelectedPoints({});
    m_mode = Mode::RubberBand;
    m_rubberBand->setGeometry(QRect(event->position().toPoint(), QSize()));
    m_rubberBand->show();
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
    const QPointF p = event->position();
    const QPointF delta = p - m_lastPosition;
    m_lastPosition = p;
    switch (m_mode) {
    case Mode::Orbit:
        setCamera(editor::orbit(camera(), -kOrbitRadiansPerPixel * delta.x(),
                                -kOrbitRadiansPerPixel * delta.y()));
        return;
    case Mode::Pan:
        setCamera(editor::pan(camera(), delta.x(), delta.y(), height()));
        return;
    case Mode::PendingDrag:
        if ((p - m_pressPosition).manhattanLength() < kDragThresholdPixels)
            return;
        beginDrag();
        [[fallthrough]];
    case Mode::Drag:
        dragTo(p);
        return;
    case Mode::HandleDrag:
        dragHandle(p);
        return;
    case Mode::RubberBand:
        m_rubberBand->setGeometry(QRect(m_pressPosition.toPoint(), p.toPoint()).normalized());
        return;
    case Mode::DrawHole:
        dragHole(p);
        return;
    case Mode::None: {
        if (m_drawCurve) {
            m_curveCursor = onConstructionPlane(p);
            update();
            return;
        }
        const auto g = gizmo();
        const GizmoPick hover = g ? pickGizmo(*g, camera(), {p.x(), p.y()}, width(), height()) : GizmoPick{};
        if (!(hover == m_gizmoHover))
            m_gizmoHover = hover, update();
        updateHover(p);
        return;
    }
    }
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
    if (m_mode == Mode::Drag || m_mode == Mode::PendingDrag)
        endDrag();
    if (m_mode == Mode::HandleDrag) {
        m_handle = {};
        m_typed.clear();
        update();
    }
    if (m_mode == Mode::DrawHole) {
        dragHole(event->position());
        finishHole();
    }
    if (m_mode == Mode::RubberBand) {
        m_rubberBand->hide();
        const glm::dvec2 a(m_pressPosition.x(), m_pressPosition.y());
        const glm::dvec2 b(event->position().x(), event->position().y());
        auto selection = (event->modifiers() & Qt::ShiftModifier) ? m_document->selectedPoints()
                                                                  : std::vector<editor::ControlPointRef>{};
        for (const auto& ref : editor::pointsInRectangle(*m_document, camera(), a, b, width(),
                                                               height()))
            if (std::find(selection.begin(), selection.end(), ref) == selection.end())
                selection.push_back(ref);
        m_document->setSelectedPoints(selection);
    }
    m_mode = Mode::None;
}

void Viewport::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / kWheelStepDegrees;
    if (steps == 0)
        return;
    const core::Camera& camera = this->camera();
    const core::Ray ray = cursorRay(event->position());
    glm::dvec3 focus = ray.origin + ray.direction * glm::length(camera.target - camera.eye);
    if (const auto pick = editor::pickSurface(displayMeshes(), ray))
        focus = ray.origin + ray.direction * pick->t;
    setCamera(editor::zoomToward(camera, focus, std::pow(kZoomPerWheelStep, steps)));
}

namespace {

char axisOfKey(int key) {
    switch (key) {
    case Qt::Key_X:
        return 'x';
    case Qt::Key_Y:
        return 'y';
    case Qt::Key_Z:
        return 'z';
    default:
        return 0;
    }
}

} // namespace

void Viewport::keyPressEvent(QKeyEvent* event) {
    if ((m_mode == Mode::Drag || m_mode == Mode::HandleDrag) && typeDistance(event))
        return;
    if (m_mode == Mode::HandleDrag && event->key() == Qt::Key_Escape) { // back where they were
        m_editor->cancelDrag(m_handleDragId);
        m_mode = Mode::None;
        m_handle = {};
        emit statusMessage(tr("Transform cancelled"));
        update();
        return;
    }
    if (m_drawCurve && curveToolKey(event))
        return;
    if (event->isAutoRepeat())
        return QOpenGLWidget::keyPressEvent(event);
    if (const char axis = axisOfKey(event->key())) {
        m_drag.setAxis(axis);
    } else if (event->key() == Qt::Key_Escape) {
        if (m_holeTool != HoleTool::None) {
            setHoleTool(HoleTool::None);
            if (m_mode == Mode::DrawHole)
                m_mode = Mode::None;
            emit statusMessage(tr("Hole cancelled"));
            update();
        }
        if (m_mode == Mode::Drag) { // put everything back where it was
            if (m_dragPushed)
                m_editor->cancelDrag(m_drag.id());
            m_mode = Mode::None;
            endDrag();
            emit statusMessage(tr("Drag cancelled"));
        }
    } else {
        return QOpenGLWidget::keyPressEvent(event);
    }
    if (m_mode == Mode::Drag)
        dragTo(m_lastPosition);
}

void Viewport::keyReleaseEvent(QKeyEvent* event) {
    const char axis = axisOfKey(event->key());
    if (event->isAutoRepeat() || !axis || axis != m_drag.axis())
        return QOpenGLWidget::keyReleaseEvent(event);
    m_drag.setAxis(0);
    if (m_mode == Mode::Drag)
        dragTo(m_lastPosition);
}

void Viewport::beginDrag() {
    m_mode = Mode::Drag;
    m_typed.clear();
    m_snapCue.reset();
    // The grid as drawn now: the spacing does not change under the drag as the scene grows.
    const core::Bounds b = m_document->scene().bounds();
    m_drag.setGridSnap(m_snapGrid && !b.empty() ? sceneGridStep(b) : 0.0);
    std::vector<glm::dvec3> start;
    for (const auto& ref : m_document->selectedPoints())
        start.push_back(*m_document->pointPosition(ref));
    m_drag.begin(m_document->selectedPoints(), std::move(start), m_grabbed,
                 cursorRay(m_pressPosition));
    m_dragPushed = false;
}

void Viewport::dragTo(const QPointF& position) {
    auto to = m_drag.destination(camera(), cursorRay(position));
    if (!to)
        return;
    QString snapped = m_drag.gridSnap() > 0 ? tr("grid") : QString();
    if (m_snapPoints)
        if (const auto target = editor::pickSnapTarget(*m_document, camera(), {position.x(), position.y()},
                                                       width(), height(), kPickRadiusPixels,
                                                       m_drag.points())) {
            to = target->position;
            if (const char a = m_drag.axis()) { // held to an axis: only that coordinate moves
                const int k = a - 'x';
                glm::dvec3 held = m_drag.anchor();
                held[k] = target->position[k];
                to = held;
            }
            snapped = target->what;
        }
    if (snapped.isEmpty())
        m_snapCue.reset();
    else
        m_snapCue = *to;
    const auto delta = std::optional(*to - m_drag.anchor());
    if (!m_editor->moveControlPoints(m_drag.points(), m_drag.start(),
                                     m_drag.positionsWithAnchorAt(*to), m_drag.id()))
        return;
    m_dragPushed = true;
    const char axis = m_drag.axis();
    emit statusMessage(tr("Moving %n point(s) by (%1, %2, %3)%4%5 · type a distance, Enter", nullptr,
                          int(m_drag.points().size()))
                           .arg(delta->x, 0, 'g', 6)
                           .arg(delta->y, 0, 'g', 6)
                           .arg(delta->z, 0, 'g', 6)
                           .arg(axis ? tr(" along %1").arg(QChar(axis).toUpper()) : QString())
                           .arg(snapped.isEmpty() ? QString() : tr(", snapped to %1").arg(snapped)));
}

void Viewport::endDrag() {
    m_drag.end(); // the next drag is a new undo step
    m_dragPushed = false;
    m_snapCue.reset();
    m_typed.clear();
    if (m_gizmoDrag) {
        m_gizmoDrag = false;
        m_drag.setAxis(0);
    }
    update();
}

bool Viewport::typeDistance(QKeyEvent* event) {
    const QString text = event->text();
    if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) {
        if (m_typed.isEmpty())
            return false;
        applyTypedDistance();
        return true;
    }
    if (event->key() == Qt::Key_Backspace) {
        m_typed.chop(1);
    } else if (text.size() == 1 && (text[0].isDigit() || text == "." || text == "-" || text == "e")) {
        m_typed += text;
    } else {
        return false;
    }
    emit statusMessage(tr("Distance: %1 (Enter moves exactly that far, Esc cancels)").arg(m_typed));
    return true;
}

void Viewport::dragHandle(const QPointF& position) {
    double amount = 0;
    const auto m = handleDrag(m_handle, m_handleGizmo, m_handlePress, cursorRay(position),
                              m_snapGrid ? (m_handle.kind == GizmoPick::Plane
                                                ? sceneGridStep(m_document->scene().bounds())
                                                : 1.0)
                                         : 0.0,
                              &amount);
    if (!m)
        return;
    const char axis = "XYZ"[m_handle.axis];
    applyHandleMap(*m, m_handle.kind == GizmoPick::Ring    ? tr("Rotating %1 degrees about %2").arg(amount, 0, 'g', 6).arg(axis)
                       : m_handle.kind == GizmoPick::Scale ? tr("Scaling %1 times along %2").arg(amount, 0, 'g', 6).arg(axis)
                                                           : tr("Moving %1 in the plane across %2").arg(amount, 0, 'g', 6).arg(axis));
}

void Viewport::applyHandleMap(const glm::dmat4& m, const QString& what) {
    std::vector<glm::dvec3> to;
    for (const glm::dvec3& p : m_handleStart)
        to.push_back(modeling::apply(m, p));
    if (m_editor->moveControlPoints(m_handlePoints, m_handleStart, to, m_handleDragId))
        emit statusMessage(what + tr(" · type a value, Enter"));
}

void Viewport::applyTypedDistance() {
    bool ok = false;
    const double distance = m_typed.toDouble(&ok);
    if (m_mode == Mode::HandleDrag) { // degrees for a ring, a factor for a scale square
        if (!ok || m_handle.kind == GizmoPick::Plane || (m_handle.kind == GizmoPick::Scale && distance == 0)) {
            emit statusMessage(tr("Not a usable value here: %1").arg(m_typed));
            m_typed.clear();
            return;
        }
        applyHandleMap(typedHandleMap(m_handle, m_handleGizmo, distance),
                       m_handle.kind == GizmoPick::Ring ? tr("Rotated %1 degrees").arg(distance)
                                                        : tr("Scaled %1 times").arg(distance));
        m_mode = Mode::None;
        m_handle = {};
        m_typed.clear();
        update();
        return;
    }
    const char axis = m_drag.axis();
    if (!ok || !axis) {
        emit statusMessage(ok ? tr("A typed distance needs an axis: hold X, Y or Z, or drag a "
                                   "gizmo arrow")
                              : tr("Not a number: %1").arg(m_typed));
        m_typed.clear();
        return;
    }
    const glm::dvec3 delta = distance * glm::dvec3(axis == 'x', axis == 'y', axis == 'z');
    if (m_editor->moveControlPoints(m_drag.points(), m_drag.start(), m_drag.positions(delta),
                                    m_drag.id()))
        emit statusMessage(tr("Moved %n point(s) %1 along %2", nullptr, int(m_drag.points().size()))
                               .arg(distance)
                               .arg(QChar(axis).toUpper()));
    m_mode = Mode::None; // the drag is over; releasing the button changes nothing more
    endDrag();
}

void Viewport::updateHover(const QPointF& position) {
    if (const auto hit = pointUnder(position)) {
        const glm::dvec3 q = *m_document->pointPosition(*hit);
        const auto* p = m_document->patch(hit->patch);
        const auto* c = m_document->curve(hit->patch);
        emit hoverInfo(tr("%1 · control point %2 at (%3, %4, %5)")
                           .arg(QString::fromStdString(p ? p->name : c->name))
                           .arg(p ? QStringLiteral("(%1, %2)").arg(hit->i).arg(hit->j)
                                  : QString::number(hit->i))
                           .arg(q.x, 0, 'g', 5)
                           .arg(q.y, 0, 'g', 5)
                           .arg(q.z, 0, 'g', 5));
        return;
    }
    if (const auto pick = editor::pickSurface(displayMeshes(), cursorRay(position))) {
        emit hoverInfo(tr("%1 · (u, v) = (%2, %3)")
                           .arg(QString::fromStdString(m_document->patch(pick->patch)->name))
                           .arg(pick->u, 0, 'f', 4)
                           .arg(pick->v, 0, 'f', 4));
        return;
    }
    emit hoverInfo(QString());
}

} // namespace ui
