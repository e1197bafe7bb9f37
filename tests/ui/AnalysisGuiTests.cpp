// Surface analysis in the editor: the Analysis dock's continuity list and match edge, analysis
// shading in a view and in the render window against the ray tracer's exact maps.
#include "EdgeForms.h"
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

class AnalysisGuiTest : public GuiFixture {
    Q_OBJECT

private slots:
    void anOrthographicViewShadesAsTheRayTracerDoes() {
        // Highlights in an orthographic view come from one view direction, as the ray tracer's
        // parallel rays see them; from the eye point they would sit elsewhere on the sphere.
        openDemo("rational-sphere.s3d");
        QCOMPARE(doc()->scene().patches.size(), size_t(1)); // the sphere alone
        Viewport* front = m_window->views()->view(StandardView::Front);
        m_window->views()->setActiveView(front);
        m_window->views()->setMaximized(true);
        QTest::qWait(50);
        front->setShowGrid(false);
        front->setShowControlNet(false);
        front->setShowTitle(false);
        front->setDisplayTessellation(32);
        doc()->setCurrentPatch(0); // no highlight tint
        const QImage frame = front->grabFramebuffer();
        const core::Camera camera = front->camera();
        const render::RenderScene traced(doc()->snapshot(), render::GeometrySettings{});
        const core::Lighting lighting = core::effectiveLighting(doc()->scene(), camera);
        const render::ShadingContext context{traced, lighting, 0, false};
        int compared = 0, worst = 0;
        for (int y = 0; y < frame.height(); y += 9)
            for (int x = 0; x < frame.width(); x += 9) {
                const core::Ray ray = camera.ray(x + 0.5, y + 0.5, frame.width(), frame.height());
                render::RayStats stats;
                const auto hit = traced.intersect(ray, 0, 1e30, stats);
                if (!hit || glm::dot(hit->normal, -ray.direction) < 0.3) // away from the rim
                    continue;
                const glm::dvec3 c = render::shade(context, ray, hit, stats);
                const int expected = int(std::lround(core::linearToSrgb(c.y) * 255));
                worst = std::max(worst, std::abs(qGreen(frame.pixel(x, y)) - expected));
                ++compared;
            }
        QVERIFY(compared > 300);
        QVERIFY2(worst <= 8, qPrintable(QString("largest difference %1 of 255").arg(worst)));
    }

    void theAnalysisDockListsTheEdgesHighlightsOneAndMatchesIt() {
        openDemo("32-patches.s3d");
        AnalysisDock* dock = m_window->analysisDock();
        dock->show();
        dock->raise();
        // Measured off the UI thread: measureNow returns at once, the list follows when done.
        // A second start overtakes the first: one list comes, the newer one.
        QSignalSpy measured(dock, &AnalysisDock::measured);
        dock->measureNow();
        dock->measureNow();
        auto* summary = dock->findChild<QLabel*>("AnalysisSummary");
        QVERIFY(summary);
        QVERIFY2(summary->text().startsWith("Measuring the edges of 32 patches"), qPrintable(summary->text()));
        QVERIFY(measured.wait(20000));
        QTest::qWait(100);
        QCOMPARE(measured.count(), 1);
        QCOMPARE(dock->table()->rowCount(), 52); // 8 x 4 tiles: 7 x 4 + 8 x 3 shared edges
        QCOMPARE(int(dock->edges().size()), 52);
        for (const auto& e : dock->edges())
            QCOMPARE(e.continuity, 0); // every one a crease (the tiles' nets do not line up)
        // Selecting a row makes its patch current and draws its edge white in the views.
        Viewport* top = m_window->views()->view(StandardView::Top);
        top->setShowControlNet(false);
        top->setShowGrid(false);
        top->setShowTitle(false);
        const auto e = dock->edges()[0];
        dock->table()->selectRow(0);
        QCOMPARE(doc()->currentPatch(), doc()->scene().patches[e.a].id);
        QTest::qWait(50);
        const QImage frame = top->grabFramebuffer();
        const core::BSplineSurface& s = doc()->scene().patches[e.a].surface;
        const auto [u0, u1] = s.domain(core::ParamDir::U);
        const auto [v0, v1] = s.domain(core::ParamDir::V);
        int white = 0, samples = 0;
        for (double t = 0.1; t < 0.95; t += 0.1, ++samples) { // along the edge, in the top view
            const double u = e.edgeA == 0 ? u0 : e.edgeA == 1 ? u1 : u0 + t * (u1 - u0);
            const double v = e.edgeA == 2 ? v0 : e.edgeA == 3 ? v1 : v0 + t * (v1 - v0);
            const glm::dvec2 w = *projectToWindow(top->camera(), at(s, u, v), top->width(), top->height());
            bool found = false; // within a pixel of the projected edge
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const QRgb c = frame.pixel(int(w.x) + dx, int(w.y) + dy);
                    found = found || (qRed(c) > 240 && qGreen(c) > 240 && qBlue(c) > 240);
                }
            white += found;
        }
        QVERIFY2(white >= samples - 1, qPrintable(QString("%1 of %2").arg(white).arg(samples)));
        // Match it to G2: measured G2 afterwards, one undo step.
        const int steps = doc()->historyCount();
        measured.clear();
        dock->matchSelected(2);
        QCOMPARE(doc()->historyCount(), steps + 1);
        QVERIFY(measured.wait(20000));
        bool matched = false;
        for (const auto& after : dock->edges())
            if (after.a == e.a && after.b == e.b && after.edgeA == e.edgeA)
                matched = after.continuity == 2;
        QVERIFY(matched);
        // And judged from outside the analyser: the two nets' tangent planes and normal
        // curvatures across the edge by the test's own finite differences.
        {
            const core::BSplineSurface& moved = doc()->scene().patches[e.a].surface;
            const core::BSplineSurface& other = doc()->scene().patches[e.b].surface;
            const auto [w0, w1] = moved.domain(e.edgeA < 2 ? core::ParamDir::V : core::ParamDir::U);
            for (double f : {0.13, 0.41, 0.77}) {
                const test_support::JoinMeasure j =
                    test_support::measureJoin(moved, e.edgeA, w0 + f * (w1 - w0), other, e.edgeB);
                QVERIFY2(j.gap < 1e-9 && j.angle < 1e-6 && j.curvature < 1e-4,
                         qPrintable(QString("gap %1, angle %2, curvature %3").arg(j.gap).arg(j.angle).arg(j.curvature)));
            }
        }
        // A run still going when the dock goes behind another's tab (where isVisible() still
        // holds) is given up: it lists nothing and colours nothing. Shown again, the dock
        // measures and colours the edges.
        QSignalSpy coloured(dock, &AnalysisDock::edgesChanged);
        QVERIFY(coloured.isValid());
        const size_t listed = dock->edges().size();
        measured.clear();
        dock->measureNow();
        auto* points = m_window->findChild<QDockWidget*>("ControlPointDock");
        QVERIFY(points);
        points->raise(); // its tab over the Analysis dock's
        QVERIFY(dock->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(!dock->measuring(), 20000);
        QTest::qWait(100); // what the worker's end would deliver
        QVERIFY(measured.isEmpty());
        for (const auto& emitted : coloured)
            QVERIFY(emitted.at(0).value<std::vector<ContinuityEdgeMark>>().empty());
        coloured.clear();
        dock->raise();
        QVERIFY(measured.wait(20000));
        QCOMPARE(dock->edges().size(), listed);
        QVERIFY(!coloured.isEmpty());
        QCOMPARE(coloured.last().at(0).value<std::vector<ContinuityEdgeMark>>().size(),
                 2 * listed); // both sides of every edge
    }

    void analysisShadingInAViewIsTheRayTracersMap() {
        openDemo("rational-sphere.s3d");
        QCOMPARE(doc()->scene().patches.size(), size_t(1)); // the sphere alone
        doc()->setCurrentPatch(0);
        Viewport* front = m_window->views()->view(StandardView::Front);
        m_window->views()->setActiveView(front);
        m_window->views()->setMaximized(true);
        front->setShowGrid(false);
        front->setShowControlNet(false);
        front->setShowTitle(false);
        front->setDisplayTessellation(32);
        QTest::qWait(50);
        const render::RenderScene traced(doc()->snapshot(), render::GeometrySettings{});
        const render::RenderJob job{front->camera(), front->width(), front->height(), {}};
        // Zebra from the menu: the stripes the ray tracer computes from the exact surface,
        // pixel for pixel, except within a band of stripe edges (the view's normals are the
        // tessellation's).
        action("Zebra Stripes")->trigger();
        QVERIFY(front->analysis() == render::AnalysisMode::Zebra);
        QImage frame = front->grabFramebuffer();
        render::AnalysisSettings zebra;
        zebra.mode = render::AnalysisMode::Zebra;
        const render::AnalysisImage exact = render::renderAnalysis(traced, job, zebra);
        size_t compared = 0, same = 0;
        for (int y = 0; y < job.height; y += 3)
            for (int x = 0; x < job.width; x += 3) {
                const float angle = exact.values[size_t(y) * job.width + x];
                if (!std::isfinite(angle))
                    continue;
                const double phase = angle / 3.14159265358979323846 * zebra.stripes;
                if (std::abs(phase - std::round(phase)) < 0.15)
                    continue; // near a stripe's edge
                const bool light = exact.image.linear[3 * (size_t(y) * job.width + x)] > 0.5f;
                same += light == (qGreen(frame.pixel(x, y)) > 128);
                ++compared;
            }
        QVERIFY(compared > 2000);
        QVERIFY2(double(same) / compared > 0.99, qPrintable(QString("%1 of %2 agree").arg(same).arg(compared)));
        // Gaussian curvature: the unit sphere's K = 1 everywhere is the top of the range: red.
        action("Gaussian Curvature")->trigger();
        frame = front->grabFramebuffer();
        QVERIFY(std::abs(front->analysisRange() - 1.0) < 1e-9);
        const glm::dvec2 centre = *projectToWindow(front->camera(), {0, -0.99, 0}, job.width, job.height);
        const QRgb c = frame.pixel(int(centre.x), int(centre.y));
        const glm::dvec3 red = render::divergingColour(1.0);
        QVERIFY(std::abs(qRed(c) - int(std::lround(core::linearToSrgb(red.x) * 255))) <= 2);
        QVERIFY(std::abs(qGreen(c) - int(std::lround(core::linearToSrgb(red.y) * 255))) <= 2);
        action("Off (lighting)")->trigger();
        QVERIFY(!front->analysis());
    }

    void theRenderWindowShadesAnalysisFromTheExactSurface() {
        // The unit sphere's H = -1 at every hit (normals outward): with the range by percentile
        // (1), every pixel on the sphere is the map's full blue, the background untouched.
        openDemo("rational-sphere.s3d");
        Viewport* front = m_window->views()->view(StandardView::Front);
        m_window->views()->setActiveView(front);
        RenderWindow* rw = m_window->renderWindow();
        rw->show();
        rw->shadingBox()->setCurrentIndex(rw->shadingBox()->findText("Mean curvature"));
        QVERIFY(rw->analysis() && rw->analysis()->mode == render::AnalysisMode::Mean);
        QSignalSpy done(rw, &RenderWindow::renderFinished);
        rw->startRender();
        QVERIFY(rw->isRendering());
        QVERIFY(done.wait(60000));
        QVERIFY(!rw->isRendering());
        QVERIFY(std::abs(rw->analysisRange() - 1.0) < 1e-6);
        const QImage image = rw->image();
        QCOMPARE(image.width(), front->width());
        const glm::dvec3 blue = render::divergingColour(-1.0);
        const glm::dvec2 centre = *projectToWindow(front->camera(), {0, -0.99, 0}, image.width(), image.height());
        const QRgb c = image.pixel(int(centre.x), int(centre.y));
        QVERIFY(std::abs(qRed(c) - int(std::lround(core::linearToSrgb(blue.x) * 255))) <= 1);
        QVERIFY(std::abs(qGreen(c) - int(std::lround(core::linearToSrgb(blue.y) * 255))) <= 1);
        QVERIFY(std::abs(qBlue(c) - int(std::lround(core::linearToSrgb(blue.z) * 255))) <= 1);
        const QRgb corner = image.pixel(1, 1);
        QCOMPARE(qRed(corner), int(std::lround(core::linearToSrgb(core::kBackground.x) * 255)));
        QVERIFY(rw->findChild<QLabel*>("legend")->isVisible()); // the legend in real units
        // Zebra: the window shows the stripes the analysis renderer computes, pixel for pixel.
        rw->shadingBox()->setCurrentIndex(rw->shadingBox()->findText("Zebra stripes"));
        rw->startRender();
        rw->stopRender(); // a stopped render delivers nothing
        rw->startRender();
        QVERIFY(done.wait(60000));
        QCOMPARE(done.count(), 2);
        const render::RenderScene traced(doc()->snapshot(), render::GeometrySettings{});
        render::RenderJob job{front->camera(), front->width(), front->height(), rw->settings()};
        render::AnalysisSettings zebra;
        zebra.mode = render::AnalysisMode::Zebra;
        const render::AnalysisImage exact = render::renderAnalysis(traced, job, zebra);
        const QImage stripes = rw->image();
        for (int y = 0; y < job.height; y += 7)
            for (int x = 0; x < job.width; x += 7) {
                const int want = int(std::lround(core::linearToSrgb(exact.image.linear[3 * (size_t(y) * job.width + x)]) * 255));
                QCOMPARE(qRed(stripes.pixel(x, y)), want);
            }
        QVERIFY(!rw->findChild<QLabel*>("legend")->isVisible());
        rw->shadingBox()->setCurrentIndex(0);
        rw->close();
    }

    void theRenderWindowsCurvatureMapOfATorusIsItsClosedForm() {
        // rational-torus.s3d: major radius 1.6, tube 0.55, about z through the origin, normals
        // outward. K = cos(theta) / (a rho) with cos(theta) = (rho - R) / a varies from the
        // outer equator to the hole, so a map evaluated at the wrong (u, v) shows up here.
        const double R = 1.6, a = 0.55;
        openDemo("rational-torus.s3d");
        Viewport* view = m_window->views()->view(StandardView::Perspective);
        m_window->views()->setActiveView(view);
        RenderWindow* rw = m_window->renderWindow();
        rw->show();
        rw->shadingBox()->setCurrentIndex(rw->shadingBox()->findText("Gaussian curvature"));
        QSignalSpy done(rw, &RenderWindow::renderFinished);
        rw->startRender();
        QVERIFY(done.wait(60000));
        const QImage image = rw->image();
        const int W = image.width(), H = image.height();
        const render::RenderScene traced(doc()->snapshot(), render::GeometrySettings{});
        const core::Camera camera = view->camera();
        render::RayStats stats;
        std::vector<std::optional<double>> truth(size_t(W) * H);
        std::vector<float> magnitudes;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x)
                if (const auto hit = traced.intersect(camera.ray(x + 0.5, y + 0.5, W, H), 0, INFINITY, stats)) {
                    const glm::dvec3 p = hit->position;
                    const double rho = std::hypot(p.x, p.y), k = (rho - R) / a / (a * rho);
                    truth[size_t(y) * W + x] = k;
                    magnitudes.push_back(float(std::abs(k)));
                }
        QVERIFY(magnitudes.size() > size_t(W * H / 10));
        // The range: the 98th percentile of |K| over the image, from the closed form.
        std::sort(magnitudes.begin(), magnitudes.end());
        const double range = magnitudes[size_t(0.98 * double(magnitudes.size() - 1))];
        QVERIFY2(std::abs(rw->analysisRange() / range - 1) < 1e-3,
                 qPrintable(QString("range %1, closed form %2").arg(rw->analysisRange()).arg(range)));
        size_t compared = 0;
        double lowest = INFINITY, highest = -INFINITY;
        for (int y = 1; y + 1 < H; ++y)
            for (int x = 1; x + 1 < W; ++x) {
                const auto& k = truth[size_t(y) * W + x];
                bool edge = false; // the silhouette: the window's pixel may blend both
                for (const auto& [dx, dy] : {std::pair(1, 0), std::pair(-1, 0), std::pair(0, 1), std::pair(0, -1)})
                    edge |= truth[size_t(y + dy) * W + x + dx].has_value() != k.has_value();
                if (!k || edge)
                    continue;
                const glm::dvec3 want = render::divergingColour(*k / rw->analysisRange());
                const QRgb got = image.pixel(x, y);
                const int channels[3] = {qRed(got), qGreen(got), qBlue(got)};
                for (int c = 0; c < 3; ++c)
                    if (std::abs(channels[c] - int(std::lround(core::linearToSrgb(want[c]) * 255))) > 2)
                        QFAIL(qPrintable(QString("pixel %1, %2: K = %3 should be (%4) not (%5, %6, %7)")
                                             .arg(x).arg(y).arg(*k).arg(core::linearToSrgb(want[c]) * 255)
                                             .arg(channels[0]).arg(channels[1]).arg(channels[2])));
                lowest = std::min(lowest, *k);
                highest = std::max(highest, *k);
                ++compared;
            }
        QVERIFY(compared > size_t(W * H / 10));
        QVERIFY(lowest < 0 && highest > 0); // the hole's saddle and the outer rim both seen
        rw->shadingBox()->setCurrentIndex(0);
        rw->close();
    }
};

QTEST_MAIN(AnalysisGuiTest)
#include "AnalysisGuiTests.moc"
