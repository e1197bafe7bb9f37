// The views for real: pixel read-backs of the GL viewport against where the patches project and
// against the ray tracer's coverage, orthographic views, the four-view layout, the box overlay,
// camera controls, lights, and the method comparison.
#include "GuiFixture.h"

#include "patchwork/ui/controllers/ModelingController.h"
#include "patchwork/ui/dialogs/CompareDialog.h"
#include "patchwork/ui/dialogs/PatchOperationDialogs.h"
#include "patchwork/ui/dialogs/PrimitiveDialog.h"
#include "patchwork/ui/dialogs/TransformDialog.h"
#include "patchwork/ui/docks/AnalysisDock.h"
#include "patchwork/ui/docks/ControlPointDock.h"
#include "patchwork/ui/docks/ControlPointModel.h"
#include "patchwork/ui/docks/KnotDock.h"
#include "patchwork/ui/docks/PropertiesDock.h"
#include "patchwork/ui/docks/SceneDock.h"
#include "patchwork/ui/docks/TrimDock.h"
#include "patchwork/ui/tools/CurveTool.h"
#include "patchwork/ui/tools/HoleTool.h"
#include "patchwork/ui/views/Gizmo.h"
#include "patchwork/ui/views/ViewLayout.h"

#include "patchwork/editor/CameraControl.h"

#include "patchwork/core/BezierPatch.h"
#include "patchwork/core/S3dReader.h"
#include "patchwork/io/CadImport.h"
#include "patchwork/io/SceneFile.h"
#include "patchwork/render/Analysis.h"
#include "patchwork/render/ProgressiveRenderer.h"
#include "patchwork/render/Shading.h"
#include "patchwork/render/TileRenderer.h"

#include <QAbstractItemModel>
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>

#include <glm/trigonometric.hpp>

#include <algorithm>
#include <random>

using namespace ui;
using namespace editor;
using namespace gui_tests;

class ViewportTest : public GuiFixture {
    Q_OBJECT

private slots:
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
        QAction* maximize = findAction(*m_window, "Maximize View");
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
};

QTEST_MAIN(ViewportTest)
#include "ViewportTests.moc"
