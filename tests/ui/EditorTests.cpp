// The editor driven for real: QTest mouse events on the GL viewport, pixel read-backs, the
// docks' models, undo/redo, files. Runs under Xvfb (xcb), not offscreen (see ecosystem.md).
#include "patchwork/core/BezierPatch.h"
#include "patchwork/editor/CameraControl.h"
#include "patchwork/ui/dialogs/CompareDialog.h"
#include "patchwork/ui/docks/ControlPointModel.h"
#include "patchwork/ui/docks/KnotDock.h"
#include "patchwork/ui/docks/PropertiesDock.h"
#include "patchwork/ui/docks/SceneDock.h"
#include "patchwork/ui/docks/TrimDock.h"
#include "patchwork/ui/docks/ControlPointDock.h"
#include "patchwork/editor/Document.h"
#include "GuiTestSetup.h"

#include "patchwork/ui/windows/MainWindow.h"
#include "patchwork/editor/Picking.h"
#include "patchwork/ui/windows/RenderWindow.h"
#include "patchwork/ui/views/ViewLayout.h"
#include "patchwork/ui/tools/HoleTool.h"
#include "patchwork/ui/views/Viewport.h"
#include "patchwork/editor/Editor.h"

#include "patchwork/core/BezierPatch.h"
#include "patchwork/core/S3dReader.h"
#include "patchwork/core/Lighting.h"
#include "patchwork/io/ImageFile.h"
#include "patchwork/io/CadImport.h"
#include "patchwork/io/SceneFile.h"

#include <glm/trigonometric.hpp>
#include "patchwork/render/Film.h"
#include "patchwork/render/RenderScene.h"
#include "patchwork/render/Shading.h"
#include "patchwork/render/TileRenderer.h"

#include <QAbstractItemModel>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QTimer>
#include <QApplication>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace ui;
using namespace editor;

namespace {

const QString kScenes = QStringLiteral(PATCHWORK_SCENES_DIR);

QRgb backgroundPixel() {
    auto channel = [](double linear) {
        return int(std::lround(core::linearToSrgb(linear) * 255));
    };
    return qRgb(channel(core::kBackground.x), channel(core::kBackground.y),
                channel(core::kBackground.z));
}

bool isBackground(QRgb p) {
    const QRgb b = backgroundPixel();
    return std::abs(qRed(p) - qRed(b)) <= 2 && std::abs(qGreen(p) - qGreen(b)) <= 2 &&
           std::abs(qBlue(p) - qBlue(b)) <= 2;
}

// Where the cursor ray meets the plane through `anchor` facing the camera.
glm::dvec3 onDragPlane(const core::Camera& c, const QPointF& p, int w, int h,
                       const glm::dvec3& anchor) {
    const core::Ray r = c.ray(p.x(), p.y(), w, h);
    const double t = glm::dot(anchor - r.origin, c.forward()) / glm::dot(r.direction, c.forward());
    return r.origin + t * r.direction;
}

} // namespace

class EditorTest : public QObject {
    Q_OBJECT
public:
    static void initMain() { gui_tests::setUpApplication(); }

private:
    // The ray tracer's coverage against the viewport's silhouette, and the render window
    // showing exactly its film, for the current view.
    void checkCoverageAgainstTheViewport(Viewport* shownView = nullptr) {
        Viewport* v = shownView ? shownView : view();
        v->setShowControlNet(false);
        v->setShowGrid(false);
        v->setShowTitle(false);
        v->setDisplayTessellation(32);
        const QImage frame = v->grabFramebuffer();
        // Ray-trace through the render window, at the viewport's size and camera.
        RenderWindow* rw = m_window->renderWindow();
        QSignalSpy done(rw, &RenderWindow::renderFinished);
        rw->startRender();
        QVERIFY(done.wait(60000));
        const render::Film* film = rw->renderer().film();
        QVERIFY(film);
        QCOMPARE(film->width(), v->width());
        QCOMPARE(film->height(), v->height());
        // Coverage of the ray tracer: a primary ray per pixel centre.
        const render::RenderScene scene(doc()->snapshot(), rw->settings().geometry);
        const core::Camera& cam = v->camera();
        size_t both = 0, either = 0;
        render::RayStats stats;
        for (int y = 0; y < film->height(); ++y)
            for (int x = 0; x < film->width(); ++x) {
                const bool traced =
                    scene
                        .intersect(cam.ray(x + 0.5, y + 0.5, film->width(), film->height()), 0,
                                   std::numeric_limits<double>::infinity(), stats)
                        .has_value();
                const bool shown = !isBackground(frame.pixel(x, y));
                both += traced && shown;
                either += traced || shown;
            }
        const double iou = double(both) / double(either);
        QVERIFY2(iou >= 0.995, qPrintable(QString("IoU %1").arg(iou)));
        // And the render window shows exactly its film (sRGB, 8 bits), pixel for pixel.
        QCOMPARE(rw->image().size(), v->size());
        const std::vector<uint8_t> expected = io::toSrgb8(render::toImage(*film));
        const QImage shown = rw->image().convertToFormat(QImage::Format_RGB888);
        size_t wrong = 0;
        for (int y = 0; y < shown.height(); ++y)
            for (int x = 0; x < shown.width(); ++x) {
                const QRgb p = shown.pixel(x, y);
                const size_t i = (size_t(y) * shown.width() + x) * 3;
                wrong += qRed(p) != expected[i] || qGreen(p) != expected[i + 1] ||
                         qBlue(p) != expected[i + 2];
            }
        QCOMPARE(wrong, size_t(0));
    }

    std::unique_ptr<MainWindow> m_window;
    Document* doc() { return m_window->document(); }
    Editor* edits() { return m_window->editor(); }
    Viewport* view() { return m_window->viewport(); }

    void openDemo(const QString& name = "two-patches.s3d") {
        QVERIFY(m_window->openFile(kScenes + "/" + name, true));
        QTest::qWait(50);
    }
    QPointF windowPosition(const glm::dvec3& p) {
        const auto w = projectToWindow(doc()->viewCamera(), p, view()->width(), view()->height());
        return w ? QPointF(w->x, w->y) : QPointF(-1, -1);
    }

private slots:
    void init() { m_window = gui_tests::showMainWindow(); }
    void cleanup() { gui_tests::closeMainWindow(m_window); }

    // Patches are looked up by id through an index the document rebuilds after inserts and
    // removals: every id must still name its own patch, a removed one none.
    void patchesAreFoundByIdAfterInsertsAndRemovals() {
        openDemo("32-patches.s3d");
        auto check = [&] {
            const auto& patches = doc()->scene().patches;
            for (size_t k = 0; k < patches.size(); ++k) {
                QCOMPARE(doc()->patchIndex(patches[k].id), int(k));
                QCOMPARE(doc()->patch(patches[k].id), &patches[k]);
            }
        };
        check();
        const size_t before = doc()->scene().patches.size();
        QVERIFY(before >= 1);
        editor::Editor* edit = m_window->editor();
        const auto added = edit->duplicatePatch(doc()->scene().patches[0].id);
        QVERIFY(added.ok());
        QCOMPARE(doc()->scene().patches.size(), before + 1);
        QVERIFY(doc()->patch(*added) != nullptr);
        QCOMPARE(doc()->patch(*added)->id, *added);
        check();
        const core::ObjectId gone = doc()->scene().patches[0].id;
        QVERIFY(edit->removePatch(gone).ok());
        QCOMPARE(doc()->scene().patches.size(), before);
        QCOMPARE(doc()->patchIndex(gone), -1);
        QVERIFY(doc()->patch(gone) == nullptr);
        check();
        edit->undo(); // the removed patch comes back where it was
        QCOMPARE(doc()->patchIndex(gone), 0);
        check();
    }

    void pickingReturnsThePointUnderTheCursor() {
        openDemo();
        const auto& patch = doc()->scene().patches[1];
        const QPointF p = windowPosition(patch.surface.point(3, 2));
        const auto hit = pickControlPoint(*doc(), view()->camera(), {p.x() + 2, p.y() - 1}, view()->width(),
                                          view()->height(), 7.0);
        QVERIFY(hit.has_value());
        QCOMPARE(hit->patch, patch.id);
        QCOMPARE(hit->i, 3);
        QCOMPARE(hit->j, 2);
        // A click there selects it.
        QTest::mouseClick(view(), Qt::LeftButton, Qt::NoModifier, p.toPoint());
        QCOMPARE(doc()->selectedPoints().size(), size_t(1));
        QCOMPARE(doc()->selectedPoints()[0], (ControlPointRef{patch.id, 3, 2}));
        QCOMPARE(doc()->currentPatch(), patch.id);
    }

    void dragMovesThePointByTheWorldDeltaAndUndoRestoresIt() {
        openDemo();
        const auto& patch = doc()->scene().patches[0];
        const core::ObjectId id = patch.id;
        const glm::dvec3 before = patch.surface.point(2, 1);
        const QPoint start = windowPosition(before).toPoint();
        const QPoint end = start + QPoint(40, -25);
        const int undoBefore = doc()->historyCount();
        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, start);
        const QImage frameBefore = view()->grabFramebuffer(); // the point selected, not moved
        for (int k = 1; k <= 5; ++k)
            QTest::mouseMove(view(), start + (end - start) * k / 5);
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, end);
        // Expected: the grabbed point follows the cursor in the plane facing the camera.
        const core::Camera& cam = doc()->viewCamera();
        const glm::dvec3 expected =
            before + onDragPlane(cam, end, view()->width(), view()->height(), before) -
            onDragPlane(cam, start, view()->width(), view()->height(), before);
        const glm::dvec3 after = doc()->patch(id)->surface.point(2, 1);
        QVERIFY2(glm::length(after - expected) < 1e-9,
                 qPrintable(QString("moved to %1 %2 %3").arg(after.x).arg(after.y).arg(after.z)));
        QCOMPARE(doc()->historyCount(), undoBefore + 1); // the whole drag: one step
        QVERIFY(doc()->isModified());
        // The viewport redraws the moved surface: its pixels differ from before the drag, and
        // undo brings back the very same picture.
        const QImage frameMoved = view()->grabFramebuffer();
        QVERIFY(frameMoved != frameBefore);
        doc()->undo();
        QCOMPARE(doc()->patch(id)->surface.point(2, 1), before); // exactly
        QCOMPARE(view()->grabFramebuffer(), frameBefore);
        doc()->redo();
        QCOMPARE(doc()->patch(id)->surface.point(2, 1), after);
        QCOMPARE(view()->grabFramebuffer(), frameMoved);
    }

    void axisConstraintKeepsTheOtherCoordinates() {
        openDemo();
        const auto& patch = doc()->scene().patches[0];
        const core::ObjectId id = patch.id;
        const glm::dvec3 before = patch.surface.point(4, 2);
        const QPoint start = windowPosition(before).toPoint();
        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, start);
        QTest::keyPress(view(), Qt::Key_Z);
        QTest::mouseMove(view(), start + QPoint(10, -30));
        QTest::mouseMove(view(), start + QPoint(20, -60));
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, start + QPoint(20, -60));
        QTest::keyRelease(view(), Qt::Key_Z);
        const glm::dvec3 after = doc()->patch(id)->surface.point(4, 2);
        QCOMPARE(after.x, before.x);
        QCOMPARE(after.y, before.y);
        QVERIFY(after.z > before.z + 0.05);
    }

    void badKnotEditIsRefusedAndChangesNothing() {
        openDemo();
        const auto& patch = doc()->scene().patches[0];
        const core::BSplineSurface before = patch.surface;
        QTableView* table = m_window->knotDock()->table(core::ParamDir::U);
        QAbstractItemModel* model = table->model();
        QSignalSpy refused(doc(), &Document::editRefused);
        const int steps = doc()->historyCount();
        // Knot 4 of u is 0.25; 0.9 would make the vector decrease.
        QVERIFY(!model->setData(model->index(4, 1), "0.9", Qt::EditRole));
        QVERIFY(!model->setData(model->index(5, 1), "abc", Qt::EditRole));
        QCOMPARE(refused.count(), 2);
        QVERIFY(refused.first().first().toString().contains("decreases"));
        QVERIFY(doc()->patch(patch.id)->surface == before);
        QCOMPARE(doc()->historyCount(), steps);
        // A valid edit goes through as one step.
        QVERIFY(model->setData(model->index(4, 1), "0.3", Qt::EditRole));
        QCOMPARE(doc()->patch(patch.id)->surface.knots(core::ParamDir::U)[4], 0.3);
        QCOMPARE(doc()->historyCount(), steps + 1);
    }

    void typingTextIntoACoordinateIsRefused() {
        openDemo();
        const auto& patch = doc()->scene().patches[0];
        const core::BSplineSurface before = patch.surface;
        auto* model = m_window->controlPointDock()->model();
        QSignalSpy refused(doc(), &Document::editRefused);
        QVERIFY(!model->setData(model->index(3, ControlPointModel::X), "one", Qt::EditRole));
        QVERIFY(!model->setData(model->index(3, ControlPointModel::W), "-1", Qt::EditRole));
        QCOMPARE(refused.count(), 2);
        QVERIFY(doc()->patch(patch.id)->surface == before);
        QVERIFY(model->setData(model->index(3, ControlPointModel::Z), "0.75", Qt::EditRole));
        QCOMPARE(doc()->patch(patch.id)->surface.point(3, 0).z, 0.75);
        doc()->undo();
        QVERIFY(doc()->patch(patch.id)->surface == before);
    }

    void knotInsertionAndDegreeRaiseFromTheDocksLeaveTheSurfaceUnchanged() {
        openDemo();
        const auto& patch = doc()->scene().patches[1];
        const core::ObjectId id = patch.id;
        doc()->setCurrentPatch(id);
        const core::BSplineSurface before = patch.surface;
        KnotDock* knots = m_window->knotDock();
        knots->insertValue(core::ParamDir::V)->setValue(0.4);
        QTest::mouseClick(knots->insertButton(core::ParamDir::V), Qt::LeftButton);
        m_window->propertiesDock()->raiseDegree(core::ParamDir::U);
        const core::BSplineSurface& after = doc()->patch(id)->surface;
        QCOMPARE(after.count(core::ParamDir::V), before.count(core::ParamDir::V) + 1);
        QCOMPARE(after.degree(core::ParamDir::U), before.degree(core::ParamDir::U) + 1);
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> unit(0, 1);
        for (int k = 0; k < 100; ++k) {
            const double u = unit(rng), v = unit(rng);
            const double d = glm::length(core::evaluateDeBoor(before, u, v).position -
                                         core::evaluateDeBoor(after, u, v).position);
            QVERIFY2(d < 1e-12, qPrintable(QString::number(d)));
        }
        QCOMPARE(doc()->undoText(), QString("Raise degree u to 4"));
        doc()->undo();
        doc()->undo();
        QVERIFY(doc()->patch(id)->surface == before);
    }

    void aDegreeTheNetCannotCarryIsRefused() {
        openDemo(); // the wall has 7 x 5 control points
        const auto& patch = doc()->scene().patches[1];
        doc()->setCurrentPatch(patch.id);
        const core::BSplineSurface before = patch.surface;
        QSignalSpy refused(doc(), &Document::editRefused);
        m_window->propertiesDock()->setDegrees(3, 5); // 5 points along v carry degree 4 at most
        QCOMPARE(refused.count(), 1);
        QVERIFY(refused.first().first().toString().contains("cannot carry degree 5"));
        m_window->propertiesDock()->setDegrees(8, 2);
        QCOMPARE(refused.count(), 2);
        QVERIFY(doc()->patch(patch.id)->surface == before);
        m_window->propertiesDock()->setDegrees(2, 4);
        QCOMPARE(doc()->patch(patch.id)->surface.degree(core::ParamDir::V), 4);
        QCOMPARE(doc()->undoText(), QString("Set degrees to 2 x 4"));
    }

    void openSaveReopenGivesTheSameScene() {
        openDemo("rational-sphere.s3d");
        QTemporaryDir dir;
        const QString path = dir.filePath("saved.s3d");
        QVERIFY(m_window->saveTo(path));
        QVERIFY(!doc()->isModified());
        QVERIFY(m_window->windowTitle().startsWith("saved.s3d"));
        const core::Scene original =
            core::readS3dFile((kScenes + "/rational-sphere.s3d").toStdString()).scene;
        const core::Scene saved = core::readS3dFile(path.toStdString()).scene;
        QVERIFY(saved.patches == original.patches);
        QVERIFY(saved.lights == original.lights);
        QVERIFY(saved.camera.has_value());
        QVERIFY(*saved.camera == doc()->viewCamera()); // the view the user had is saved
        // Reopen in a fresh window: same scene.
        MainWindow other;
        QVERIFY(other.openFile(path, true));
        QVERIFY(other.document()->scene() == saved);
    }

    void aBadFileIsReportedAndLosesNothing() {
        openDemo();
        const core::Scene before = doc()->scene();
        QTemporaryDir dir;
        QFile bad(dir.filePath("bad.s3d"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("T 3 3 0\nk 0 0 0 0 0 1 1 1 1\nk 1 0 0 0.5 0.2 1 1 1 1\n");
        bad.close();
        QVERIFY(!m_window->openFile(bad.fileName(), true));
        QVERIFY(m_window->lastError().contains("bad.s3d:3:"));
        QVERIFY(doc()->scene() == before);
    }

    void viewportShowsThePatchWhereItProjectsAndBackgroundElsewhere() {
        openDemo("rational-sphere.s3d");
        view()->setShowControlNet(false);
        view()->setShowGrid(false);
        view()->setShowTitle(false);
        view()->setDisplayTessellation(32);
        const QImage frame = view()->grabFramebuffer();
        QCOMPARE(frame.size(), view()->size() * view()->devicePixelRatio());
        const core::Camera& cam = doc()->viewCamera();
        const int W = view()->width(), H = view()->height();
        // Where the sphere projects (points facing the camera): its colour, not background.
        int onPatch = 0, inside = 0;
        const auto& sphere = doc()->scene().patches[0].surface;
        for (int a = 1; a < 40; ++a)
            for (int b = 1; b < 40; ++b) {
                const auto sp = core::evaluateDeBoor(sphere, a / 40.0, b / 40.0);
                // Keep to points clearly facing the eye: at the silhouette the display
                // triangles' chords lie a fraction of a pixel inside the exact outline.
                if (glm::dot(sp.position, glm::normalize(cam.eye - sp.position)) <= 0.3)
                    continue;
                const QPointF w = windowPosition(sp.position);
                ++inside;
                onPatch += !isBackground(frame.pixel(int(w.x()), int(w.y())));
            }
        QVERIFY(inside > 200);
        QCOMPARE(onPatch, inside);
        // Elsewhere (rays that miss the unit sphere by a margin): background.
        int misses = 0, background = 0;
        for (int y = 0; y < H; y += 7)
            for (int x = 0; x < W; x += 7) {
                const core::Ray r = cam.ray(x + 0.5, y + 0.5, W, H);
                const double b = glm::dot(r.origin, r.direction);
                const double distance2 = glm::dot(r.origin, r.origin) - b * b;
                if (distance2 < 1.05 * 1.05)
                    continue;
                ++misses;
                background += isBackground(frame.pixel(x, y));
            }
        QVERIFY(misses > 1000);
        QCOMPARE(background, misses);
    }

    void rayTracedCoverageMatchesTheViewportSilhouette() {
        openDemo();
        checkCoverageAgainstTheViewport();
    }

    void anOrthographicViewIsRayTracedOrthographically() {
        openDemo();
        const core::Camera perspective = doc()->viewCamera();
        QAction* ortho = nullptr; // View > Orthographic, key 5
        for (QAction* a : m_window->findChildren<QAction*>())
            if (a->text().remove('&') == "Orthographic")
                ortho = a;
        QVERIFY(ortho);
        QCOMPARE(ortho->shortcut(), QKeySequence(Qt::Key_5));
        ortho->trigger();
        QVERIFY(doc()->viewCamera().orthographic());
        const double distance = glm::length(perspective.target - perspective.eye);
        QCOMPARE(doc()->viewCamera().orthographicHeight,
                 2 * distance * std::tan(glm::radians(perspective.fovyDegrees) / 2));
        checkCoverageAgainstTheViewport();
        // Saved, the camera is `C 0 1 h` and opens orthographic again.
        QTemporaryDir dir;
        QVERIFY(m_window->saveTo(dir.filePath("ortho.s3d")));
        QVERIFY(m_window->openFile(dir.filePath("ortho.s3d"), true));
        QVERIFY(doc()->viewCamera().orthographic());
        QVERIFY(ortho->isChecked()); // the menu follows the opened camera
        ortho->trigger();
        QVERIFY(!doc()->viewCamera().orthographic());
        QVERIFY(std::abs(doc()->viewCamera().fovyDegrees - perspective.fovyDegrees) < 1e-9);
    }

    QAction* actionNamed(const QString& text) { return gui_tests::findAction(*m_window, text); }

    void fourViewsEachWithItsCameraOneMaximisedAndBack() {
        openDemo("32-patches.s3d");
        ViewLayout* layout = m_window->views();
        Viewport* top = layout->view(StandardView::Top);
        Viewport* front = layout->view(StandardView::Front);
        Viewport* right = layout->view(StandardView::Right);
        QCOMPARE(layout->activeView(), view()); // perspective first
        for (Viewport* v : layout->views())
            QVERIFY(v->isVisible() && v->width() > 200 && v->height() > 150);
        // Each orthographic view looks along its axis: screen right and up are world axes.
        auto screenAxes = [](const core::Camera& c) { return std::pair{c.right(), c.trueUp()}; };
        QVERIFY(top->camera().orthographic() && front->camera().orthographic() &&
                right->camera().orthographic());
        QCOMPARE(screenAxes(top->camera()), std::pair(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)));
        QCOMPARE(screenAxes(front->camera()), std::pair(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1)));
        QCOMPARE(screenAxes(right->camera()), std::pair(glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)));
        // ... and shows the whole scene: every control point projects inside it.
        for (const auto& p : doc()->scene().patches)
            for (const glm::dvec3& q : p.surface.points()) {
                const auto w = projectToWindow(top->camera(), q, top->width(), top->height());
                QVERIFY(w && w->x > 0 && w->x < top->width() && w->y > 0 && w->y < top->height());
            }
        // A middle drag pans an orthographic view (no orbit): it still looks straight down, and
        // a point under the cursor moves with it by the drag, pixel for pixel.
        const glm::dvec3 corner = doc()->scene().patches[0].surface.point(0, 0);
        const auto before = *projectToWindow(top->camera(), corner, top->width(), top->height());
        const QPoint from(top->width() / 2, top->height() / 2);
        QTest::mousePress(top, Qt::MiddleButton, {}, from);
        QMouseEvent move(QEvent::MouseMove, QPointF(from + QPoint(40, -25)),
                         top->mapToGlobal(QPointF(from + QPoint(40, -25))), Qt::NoButton,
                         Qt::MiddleButton, Qt::NoModifier);
        QApplication::sendEvent(top, &move);
        QTest::mouseRelease(top, Qt::MiddleButton, {}, from + QPoint(40, -25));
        QCOMPARE(top->camera().forward(), glm::dvec3(0, 0, -1));
        const auto after = *projectToWindow(top->camera(), corner, top->width(), top->height());
        QVERIFY(std::abs(after.x - before.x - 40) < 1e-6 && std::abs(after.y - before.y + 25) < 1e-6);
        QCOMPARE(layout->activeView(), top); // pressed: now active
        // The perspective view's camera did not move (each view has its own).
        const core::Camera perspective = doc()->viewCamera();
        QCOMPARE(view()->camera(), perspective);
        // Space maximises the active view and brings the four back.
        QAction* maximize = actionNamed("Maximize View");
        QVERIFY(maximize);
        QCOMPARE(maximize->shortcut(), QKeySequence(Qt::Key_Space));
        maximize->trigger();
        QTest::qWait(50);
        QVERIFY(layout->isMaximized() && top->isVisible());
        QVERIFY(!front->isVisible() && !right->isVisible() && !view()->isVisible());
        QVERIFY(top->width() > layout->width() - 4 && top->height() > layout->height() - 4);
        // The render window traces the active (orthographic, maximised) view as it shows it.
        checkCoverageAgainstTheViewport(top);
        maximize->trigger();
        QTest::qWait(50);
        QVERIFY(!layout->isMaximized());
        for (Viewport* v : layout->views())
            QVERIFY(v->isVisible() && v->width() < layout->width() / 2 + 2);
        // Opening a scene frames the orthographic views on it again.
        openDemo("rational-sphere.s3d");
        const core::Bounds b = doc()->scene().bounds();
        for (Viewport* v : {top, front, right}) {
            const auto c = projectToWindow(v->camera(), b.center(), v->width(), v->height());
            QVERIFY(c && std::abs(c->x - v->width() / 2.0) < 1 && std::abs(c->y - v->height() / 2.0) < 1);
        }
    }

    void boxOverlayShowsTheRayTracersBoxesAndFollowsTheSettings() {
        openDemo();
        view()->setShowBoxes(true);
        const render::RenderScene scene(doc()->snapshot(), render::GeometrySettings{});
        QCOMPARE(view()->boxCount(), scene.boxCount()); // the same boxes as the ray tracer
        const QImage with = view()->grabFramebuffer();
        view()->setShowBoxes(false);
        const QImage without = view()->grabFramebuffer();
        QVERIFY(with != without);
        // Other flatness or depth (as set from the render window) rebuild the boxes.
        const size_t before = view()->boxCount();
        view()->setSubdivision({0.95, 6});
        QVERIFY(view()->boxCount() > before);
        view()->setSubdivision({0.8, 1});
        // At depth 1 the boxes are the patches' Bezier pieces, one per knot span pair.
        size_t spans = 0;
        for (const auto& patch : doc()->snapshot()->patches)
            spans += core::bezierPatches(patch.surface).size();
        QVERIFY(spans > 2);
        QCOMPARE(view()->boxCount(), spans);
        // The render window's controls drive the same settings.
        RenderWindow* rw = m_window->renderWindow();
        rw->findChild<QDoubleSpinBox*>("flatness")->setValue(0.9);
        rw->findChild<QSpinBox*>("depth")->setValue(5);
        QCOMPARE(view()->subdivision().flatness, 0.9);
        QCOMPARE(view()->subdivision().maxDepth, 5);
    }

    void compareMethodsRunsInTheBackgroundAndFillsTheTable() {
        openDemo("rational-sphere.s3d");
        QTemporaryDir dir;
        CompareDialog dialog(doc()->snapshot(), doc()->viewCamera(), 48, 36, m_window.get());
        dialog.show();
        QSignalSpy finished(&dialog, &CompareDialog::comparisonFinished);
        dialog.start(dir.path());
        QVERIFY(dialog.isRunning()); // returned at once: the GUI thread is free
        QVERIFY(finished.wait(120000));
        QCOMPARE(finished.first().first().toBool(), true);
        QCOMPARE(dialog.table()->rowCount(), 9); // eight variants and the reference
        QVERIFY(QFileInfo(dir.filePath("report.html")).size() > 1000);
    }

    void cameraControlsKeepWhatTheyPromise() {
        const core::Camera c{{1, -6, 3}, {0.5, 0.2, 0.1}, {0, 0, 1}, 40};
        // Orbit: same distance to the target, target unchanged.
        const core::Camera o = orbit(c, 0.7, -0.3);
        QCOMPARE(o.target, c.target);
        QVERIFY(std::abs(glm::length(o.eye - o.target) - glm::length(c.eye - c.target)) < 1e-12);
        // Orbit never flips over the pole.
        const core::Camera top = orbit(c, 0, -10);
        QVERIFY(glm::length(glm::cross(top.forward(), top.up)) > 1e-3);
        // Pan: view direction unchanged.
        const core::Camera p = pan(c, 30, -12, 600);
        QVERIFY(glm::length(p.forward() - c.forward()) < 1e-12);
        // Zoom towards a point: it stays where it was on the screen.
        const glm::dvec3 focus(0.9, 0.4, 0.6);
        const core::Camera z = zoomToward(c, focus, 0.6);
        const auto before = projectToWindow(c, focus, 800, 600);
        const auto after = projectToWindow(z, focus, 800, 600);
        QVERIFY(before && after);
        QVERIFY(glm::length(*before - *after) < 1e-9);
        QVERIFY(glm::length(z.eye - focus) < glm::length(c.eye - focus));
        // Frame: the box's corners are all in view.
        core::Bounds b;
        b.add({-1, -1, 0});
        b.add({2, 3, 1});
        const core::Camera f = frame(c, b, 4.0 / 3.0);
        for (int k = 0; k < 8; ++k) {
            const glm::dvec3 corner(k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y,
                                    k & 4 ? b.hi.z : b.lo.z);
            const auto w = projectToWindow(f, corner, 800, 600);
            QVERIFY(w && w->x >= 0 && w->x <= 800 && w->y >= 0 && w->y <= 600);
        }
    }

    void autosaveAndRecoveryAfterACrashLoseNothing() {
        // Left by editor_tests runs that were killed (a crash too): not this test's.
        for (const auto& entry : m_window->files()->recovery().orphans())
            editor::Recovery::discard(entry);
        openDemo();
        const QString original = doc()->filePath();
        QVERIFY(!m_window->files()->autosave()); // nothing unsaved: nothing written
        QVERIFY(!QFile::exists(m_window->files()->recovery().ownPath()));
        const auto& patch = doc()->scene().patches[0];
        const glm::dvec3 p = patch.surface.point(1, 1);
        QVERIFY(edits()->moveControlPoints({{patch.id, 1, 1}}, {p}, {p + glm::dvec3(0, 0, 0.3)}).ok());
        const core::Scene edited = doc()->scene();
        QVERIFY(m_window->files()->autosave());
        const QString own = m_window->files()->recovery().ownPath();
        QVERIFY(QFile::exists(own));
        // A crash: the process is gone, its files stay (here: renamed to a pid that cannot run).
        const QString dead = QFileInfo(own).dir().filePath("recovery-999999999.s3d");
        QFile::remove(dead);
        QFile::remove(dead.chopped(4) + ".path");
        QVERIFY(QFile::rename(own, dead));
        QVERIFY(QFile::rename(own.chopped(4) + ".path", dead.chopped(4) + ".path"));
        m_window.reset();
        m_window = std::make_unique<MainWindow>();
        QCOMPARE(m_window->files()->recovery().orphans().size(), size_t(1));
        QVERIFY(m_window->offerRecovery(MainWindow::RecoveryAnswer::Restore));
        QVERIFY(doc()->isModified()); // restored work is unsaved until the user saves it
        QCOMPARE(doc()->filePath(), original);
        QVERIFY(doc()->scene().patches == edited.patches);
        QVERIFY(!QFile::exists(dead));
        QVERIFY(m_window->files()->recovery().orphans().empty());
        // Saving (here to a copy) makes it clean and removes the recovery file.
        QTemporaryDir dir;
        QVERIFY(m_window->saveTo(dir.filePath("saved.s3d")));
        QVERIFY(!doc()->isModified());
        QVERIFY(!QFile::exists(m_window->files()->recovery().ownPath()));
    }

    void viewportLightsEveryLightOfTheScene() {
        // Twelve lights: eleven dim ones far behind the patch, the twelfth bright, in front.
        // A viewport that drops lights past the eighth shows the patch ambient-only, darker
        // than the ray tracer; here the pixel at the patch centre must match its render.
        core::Scene scene;
        core::SurfaceData d;
        d.knots[0] = d.knots[1] = core::clampedUniformKnots(3, 4);
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i)
                d.points.push_back({i / 1.5 - 1.0, 0.0, j / 1.5 - 1.0});
        scene.addPatch(core::BSplineSurface(d), core::Material{});
        scene.camera = core::Camera{{0, -4, 0}, {0, 0, 0}, {0, 0, 1}, 40};
        for (int k = 0; k < 11; ++k)
            scene.lights.push_back({{0, 50.0, double(k)}, glm::dvec3(0.01)});
        scene.lights.push_back({{0, -4, 0}, glm::dvec3(0.5)});
        doc()->reset(scene);
        doc()->setCurrentPatch(0); // no highlight tint on the patch
        view()->setShowGrid(false); // the axes cross the centre pixel in some window sizes
        view()->setShowControlNet(false);
        QTest::qWait(50);
        view()->update();
        QTest::qWait(50);
        const QImage frame = view()->grabFramebuffer();
        const QRgb centre = frame.pixel(frame.width() / 2, frame.height() / 2);
        // The ray tracer's colour of the same point: diffuse 0.8 lit head-on by a grey light
        // (plus ambient and the highlight), far brighter than ambient alone (0.08 linear).
        const render::RenderScene traced(doc()->snapshot(), render::GeometrySettings{});
        render::RenderJob job{doc()->viewCamera(), frame.width(), frame.height(), {}};
        const core::Ray ray = job.camera.ray(frame.width() / 2 + 0.5, frame.height() / 2 + 0.5,
                                             frame.width(), frame.height());
        render::RayStats stats;
        const auto hit = traced.intersect(ray, 0, 1e30, stats);
        QVERIFY(hit.has_value());
        const core::Lighting lighting = core::effectiveLighting(doc()->scene(), job.camera);
        QCOMPARE(int(lighting.lights.size()), 12);
        const render::ShadingContext context{traced, lighting, 0, false};
        const glm::dvec3 expected = render::shade(context, ray, hit, stats);
        const int expectedGreen = int(std::lround(core::linearToSrgb(expected.y) * 255));
        QVERIFY2(std::abs(qGreen(centre) - expectedGreen) <= 6,
                 qPrintable(QString("viewport %1, ray tracer %2").arg(qGreen(centre)).arg(expectedGreen)));
        const int ambientOnly = int(std::lround(core::linearToSrgb(0.1 * 0.8) * 255));
        QVERIFY(qGreen(centre) > ambientOnly + 60);
    }

    void newPatchDeleteAndUndo() {
        openDemo();
        const size_t n = doc()->scene().patches.size();
        const auto added = edits()->addPatch(core::BSplineSurface{}, "Extra");
        QVERIFY(added.ok());
        QCOMPARE(doc()->scene().patches.size(), n + 1);
        const core::ObjectId id = *added;
        QCOMPARE(doc()->scene().patches.back().id, id);
        doc()->setCurrentPatch(id);
        m_window->deleteSelection();
        QCOMPARE(doc()->scene().patches.size(), n);
        doc()->undo();
        QCOMPARE(doc()->scene().patches.size(), n + 1);
        QCOMPARE(doc()->scene().patches.back().name, std::string("Extra"));
        doc()->undo();
        QCOMPARE(doc()->scene().patches.size(), n);
    }

    void trimmedPatchesAreShownTrimmedAndTheirLoopsEditedWithUndo() {
        openDemo("trimmed-plate.s3d"); // plate (-2..2)^2 at z = 1: (x, y) = (-2 + 4u, -2 + 4v)
        const core::ObjectId plate = doc()->scene().patches[0].id;
        doc()->setVisible(doc()->scene().patches[1].id, false); // the floor: see through holes
        doc()->setCurrentPatch(plate);
        view()->setShowControlNet(false);
        view()->setShowGrid(false);
        view()->setShowTitle(false);
        view()->setShowTrimCurves(false);
        view()->setDisplayTessellation(16);
        auto shown = [&](double u, double v) {
            const QImage frame = view()->grabFramebuffer();
            const QPointF w = windowPosition({-2 + 4 * u, -2 + 4 * v, 1});
            return !isBackground(frame.pixel(int(w.x()), int(w.y())));
        };
        QVERIFY(shown(0.25, 0.12));   // plain plate
        QVERIFY(!shown(0.25, 0.5));   // the round hole's centre
        QVERIFY(!shown(0.66, 0.4));   // the square hole beside the island
        QVERIFY(shown(0.75, 0.5));    // the island
        // The ray tracer covers what the viewport shows (the trimmed display mesh).
        {
            const QImage frame = view()->grabFramebuffer();
            const render::RenderScene scene(doc()->snapshot(), render::GeometrySettings{});
            const core::Camera& cam = doc()->viewCamera();
            const int W = view()->width(), H = view()->height();
            size_t both = 0, either = 0;
            render::RayStats stats;
            for (int y = 0; y < H; ++y)
                for (int x = 0; x < W; ++x) {
                    const bool traced = scene.intersect(cam.ray(x + 0.5, y + 0.5, W, H), 0,
                                                        std::numeric_limits<double>::infinity(),
                                                        stats).has_value();
                    const bool visible = !isBackground(frame.pixel(x, y));
                    both += traced && visible;
                    either += traced || visible;
                }
            const double iou = double(both) / double(either);
            QVERIFY2(iou >= 0.995, qPrintable(QString("IoU %1").arg(iou)));
        }
        // The dock lists the four loops; a round hole added is one undo step.
        QListWidget* list = m_window->trimDock()->loopList();
        QCOMPARE(list->count(), 4);
        QVERIFY(list->item(0)->text().contains("Hole"));
        QVERIFY(list->item(3)->text().contains("Outer"));
        const int steps = doc()->historyCount();
        QVERIFY(edits()->addCircularHole(plate, {0.5, 0.15}, 0.05).ok());
        QCOMPARE(list->count(), 5);
        QCOMPARE(doc()->historyCount(), steps + 1);
        QVERIFY(!shown(0.5, 0.15));
        doc()->undo();
        QCOMPARE(list->count(), 4);
        QVERIFY(shown(0.5, 0.15));
        // Deleting the round hole fills it; undo cuts it again.
        list->setCurrentRow(0);
        m_window->trimDock()->deleteSelectedLoop();
        QCOMPARE(doc()->scene().patches[0].trims.size(), size_t(3));
        QVERIFY(shown(0.25, 0.5));
        doc()->undo();
        QVERIFY(!shown(0.25, 0.5));
        // Refused, nothing changed: a hole across the round one, a hole outside the domain, a
        // knot edit that would shrink the domain under the loops.
        const auto before = doc()->scene().patches[0];
        const int atRefusals = doc()->historyCount();
        QVERIFY(!edits()->addCircularHole(plate, {0.5, 0.5}, 0.1).ok());
        QVERIFY(!edits()->addRectangularHole(plate, {0.9, 0.9}, {1.2, 1.1}).ok());
        QVERIFY(!edits()->setKnot(plate, core::ParamDir::U, 3, 0.8).ok());
        QVERIFY(doc()->scene().patches[0] == before);
        QCOMPARE(doc()->historyCount(), atRefusals);
        // Control-point drags keep the loops in (u, v).
        QVERIFY(edits()->setControlPoint({plate, 1, 1}, {2, 2, 2}).ok());
        QVERIFY(doc()->scene().patches[0].trims == before.trims);
        doc()->undo();
        // A round hole drawn by dragging on the plate from its centre out: one undo step.
        view()->setTool(std::make_unique<ui::HoleTool>(*view(), ui::HoleTool::Shape::Round));
        const int loopsBefore = int(doc()->scene().patches[0].trims.size());
        const QPointF from = windowPosition({-2 + 4 * 0.5, -2 + 4 * 0.15, 1});
        const QPointF to = windowPosition({-2 + 4 * 0.56, -2 + 4 * 0.15, 1});
        QTest::mousePress(view(), Qt::LeftButton, {}, from.toPoint());
        QTest::mouseMove(view(), ((from + to) / 2).toPoint());
        QTest::mouseMove(view(), to.toPoint());
        QTest::mouseRelease(view(), Qt::LeftButton, {}, to.toPoint());
        QCOMPARE(int(doc()->scene().patches[0].trims.size()), loopsBefore + 1);
        QVERIFY(!view()->tool()); // one hole per use
        const core::TrimCurve& drawn = doc()->scene().patches[0].trims.back().curves[0];
        const glm::dvec2 rightmost = drawn.evaluate(0); // the circle starts at centre + (r, 0)
        // Pixel-rounded cursor positions: the drawn circle is within a pixel's worth in (u, v).
        const double pixelUv = 1.5 / std::abs(to.x() - from.x()) * 0.06;
        QVERIFY2(std::abs(rightmost.y - 0.15) < pixelUv, qPrintable(QString::number(rightmost.y)));
        QVERIFY2(std::abs(rightmost.x - 0.56) < 2 * pixelUv, qPrintable(QString::number(rightmost.x)));
        QVERIFY(!shown(0.5, 0.15));
        doc()->undo();
        QVERIFY(shown(0.5, 0.15));
        // Esc leaves the tool without cutting anything.
        view()->setTool(std::make_unique<ui::HoleTool>(*view(), ui::HoleTool::Shape::Rectangle));
        QTest::keyClick(view(), Qt::Key_Escape);
        QVERIFY(!view()->tool());
        // Saved and opened again: the same loops.
        QTemporaryDir dir;
        const QString path = dir.filePath("trimmed.s3d");
        QVERIFY(edits()->addRectangularHole(plate, {0.05, 0.05}, {0.15, 0.15}).ok());
        const auto edited = doc()->scene().patches[0].trims;
        QVERIFY(m_window->saveTo(path));
        QVERIFY(m_window->openFile(path, true));
        QVERIFY(doc()->scene().patches[0].trims == edited);
    }

    void stepAndIgesFilesOpenAsUntitledScenesAndBadOnesChangeNothing() {
        if (!io::hasOpenCascade())
            QSKIP("built without Open CASCADE");
        for (const char* name : {"bracket.step", "bracket.igs"}) {
            QVERIFY(m_window->openFile(kScenes + "/" + name, true));
            QCOMPARE(doc()->scene().patches.size(), size_t(28));
            QVERIFY(doc()->filePath().isEmpty()); // saved as s3d, never over the STEP file
            QVERIFY(doc()->isModified());
            view()->frameAll();
            QTest::qWait(50);
            const QImage frame = view()->grabFramebuffer();
            QVERIFY(!isBackground(frame.pixel(frame.width() / 2, frame.height() / 2)));
        }
        // An unreadable STEP file: refused, naming it; the bracket stays.
        QTemporaryDir dir;
        const QString broken = dir.filePath("broken.stp");
        {
            QFile f(broken);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("ISO-10303-21;\nnot really\n");
        }
        QVERIFY(!m_window->openFile(broken, true));
        QCOMPARE(doc()->scene().patches.size(), size_t(28));
        // Saving over a STEP name is refused; as s3d it reads back with every trim.
        QTimer::singleShot(300, [] { // the error dialog
            if (QWidget* w = QApplication::activeModalWidget())
                w->close();
        });
        QVERIFY(!m_window->saveTo(dir.filePath("out.step")));
        QVERIFY(!QFileInfo::exists(dir.filePath("out.step")));
        const auto before = doc()->scene().patches;
        QVERIFY(m_window->saveTo(dir.filePath("bracket.s3d")));
        QVERIFY(m_window->openFile(dir.filePath("bracket.s3d"), true));
        QCOMPARE(doc()->scene().patches.size(), before.size());
        for (size_t i = 0; i < before.size(); ++i)
            QVERIFY(doc()->scene().patches[i].trims == before[i].trims);
        // File > Import adds a file's patches to the open scene as one undo step.
        openDemo();
        const QString path = doc()->filePath();
        const size_t own = doc()->scene().patches.size();
        QVERIFY(m_window->files()->importFile(kScenes + "/bracket.igs", true));
        QCOMPARE(doc()->scene().patches.size(), own + 28);
        QCOMPARE(doc()->filePath(), path);
        QVERIFY(doc()->isModified());
        doc()->undo();
        QCOMPARE(doc()->scene().patches.size(), own);
        doc()->redo();
        QCOMPARE(doc()->scene().patches.size(), own + 28);
        QVERIFY(std::any_of(doc()->scene().patches.begin() + long(own), doc()->scene().patches.end(),
                            [](const core::PatchObject& p) { return !p.trims.empty(); }));
    }

    void exportSceneWritesStepAndIgesInTheImportedUnitAndLeavesTheDocument() {
        if (!io::hasOpenCascade())
            QSKIP("built without Open CASCADE");
        QTemporaryDir dir;
        // An inch model opened and exported: the export says inches and keeps every face.
        QVERIFY(m_window->openFile(kScenes + "/bracket.step", true));
        const QString inches = dir.filePath("inches.step");
        io::SceneWriteOptions inch;
        inch.lengthUnit = "INCH";
        io::writeSceneFile(doc()->scene(), inches.toStdString(), inch);
        QVERIFY(m_window->openFile(inches, true));
        const auto before = doc()->scene().patches;
        const QString out = dir.filePath("out.igs");
        QVERIFY(m_window->files()->exportSceneTo(out, true));
        QVERIFY(doc()->isModified()); // still the untitled imported scene, not the export
        QVERIFY(doc()->filePath().isEmpty());
        QCOMPARE(doc()->scene().patches.size(), before.size());
        const io::LoadedScene back = io::readSceneFile(out.toStdString());
        QCOMPARE(back.lengthUnit, std::string("INCH"));
        QCOMPARE(back.scene.patches.size(), before.size());
        // Refused: a format export does not write, an unwritable place; nothing is left.
        QVERIFY(!m_window->files()->exportSceneTo(dir.filePath("out.dwg"), true));
        QVERIFY(m_window->files()->lastError().contains("out.dwg"));
        QVERIFY(!m_window->files()->exportSceneTo("/nonexistent/dir/out.step", true));
        QVERIFY(m_window->files()->lastError().contains("/nonexistent/dir/out.step"));
        // The demo scene (an s3d) exports in millimetres.
        openDemo();
        QVERIFY(m_window->files()->exportSceneTo(dir.filePath("demo.step"), true));
        QCOMPARE(io::readSceneFile(dir.filePath("demo.step").toStdString()).lengthUnit,
                 std::string("MM"));
    }
};

QTEST_MAIN(EditorTest)
#include "EditorTests.moc"
