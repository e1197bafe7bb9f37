// The Create and Surface menus: split/join/reverse/refine/rebuild against the surface before,
// exact primitives against their equations, curves drawn in a view and made into surfaces.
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

class SurfaceMenuTest : public GuiFixture {
    Q_OBJECT

private slots:
    void splitJoinReverseRefineAndRebuildFromTheSurfaceMenu() {
        openDemo();
        const core::PatchObject original = doc()->scene().patches[0];
        doc()->setCurrentPatch(original.id);
        const size_t patches = doc()->scene().patches.size();
        answer<SplitDialog>("Split…", [](SplitDialog& d) { d.setSplit(core::ParamDir::U, 0.375); });
        QCOMPARE(doc()->scene().patches.size(), patches + 1);
        const core::PatchObject lower = *doc()->patch(original.id);
        const core::PatchObject upper = doc()->scene().patches.back();
        QCOMPARE(lower.surface.domain(core::ParamDir::U).second, 0.375);
        QCOMPARE(upper.surface.domain(core::ParamDir::U).first, 0.375);
        // Join finds the other half by its edge and gives the original back.
        doc()->setCurrentPatch(original.id);
        QCOMPARE(m_window->modeling()->joinCandidates(), std::vector<core::ObjectId>{upper.id});
        action("Join with Neighbour")->trigger();
        QCOMPARE(doc()->scene().patches.size(), patches);
        QCOMPARE(current().surface.knots(core::ParamDir::U), original.surface.knots(core::ParamDir::U));
        for (size_t k = 0; k < original.surface.points().size(); ++k)
            QVERIFY(glm::length(current().surface.points()[k] - original.surface.points()[k]) < 1e-12);
        doc()->undo(); // join
        doc()->undo(); // split
        QCOMPARE(doc()->scene().patches.size(), patches);
        QCOMPARE(current().surface, original.surface);
        // Reverse u: the same surface at 1 - u, one step, undone exactly.
        action("Reverse U")->trigger();
        QVERIFY(gap(original.surface, current().surface, [](glm::dvec3 p) { return p; }) > 1e-3);
        const auto [lo, hi] = original.surface.domain(core::ParamDir::U);
        QVERIFY(glm::length(at(current().surface, lo + 0.3 * (hi - lo), 0.6) -
                            at(original.surface, lo + 0.7 * (hi - lo), 0.6)) < 1e-12);
        doc()->undo();
        // Refine keeps the surface, with more points.
        answer<RefineDialog>("Refine…", [](RefineDialog&) {});
        QVERIFY(current().surface.count(core::ParamDir::U) > original.surface.count(core::ParamDir::U));
        QVERIFY(gap(original.surface, current().surface, [](glm::dvec3 p) { return p; }) < 1e-12);
        doc()->undo();
        // Rebuild shows its deviation before it is accepted, and that is what it did.
        double shown = -1;
        answer<RebuildDialog>("Rebuild…", [&](RebuildDialog& d) {
            d.setTarget(2, 2, 4, 4);
            shown = d.deviation();
        });
        QVERIFY(shown > 0);
        QCOMPARE(current().surface.degree(core::ParamDir::U), 2);
        QCOMPARE(current().surface.count(core::ParamDir::V), 4);
        double sampled = 0;
        for (int i = 0; i <= 60; ++i)
            for (int j = 0; j <= 60; ++j) {
                const double u = lo + (hi - lo) * i / 60, v = j / 60.0;
                sampled = std::max(sampled, glm::length(at(current().surface, u, v) -
                                                        at(original.surface, u, v)));
            }
        QVERIFY(sampled <= shown);
        QVERIFY(doc()->undoText().startsWith("Rebuild"));
    }

    void primitivesFromTheCreateMenuAreExact() {
        openDemo();
        const size_t patches = doc()->scene().patches.size();
        answer<PrimitiveDialog>("Torus…", [](PrimitiveDialog& d) {
            d.setValues({1, 2, 3}, 0, 2.0, 0.5, 0); // about x
        });
        QCOMPARE(doc()->scene().patches.size(), patches + 1);
        const core::BSplineSurface& torus = current().surface;
        for (double u : {0.05, 0.3, 0.61, 0.9})
            for (double v : {0.1, 0.45, 0.77}) {
                const glm::dvec3 p = at(torus, u, v) - glm::dvec3(1, 2, 3);
                const double ring = std::hypot(p.y, p.z) - 2.0;
                QVERIFY(std::abs(std::hypot(ring, p.x) - 0.5) < 1e-12);
            }
        // Values that make no torus keep OK disabled, and Cancel adds nothing.
        answer<PrimitiveDialog>(
            "Torus…",
            [](PrimitiveDialog& d) {
                d.setValues({0, 0, 0}, 2, 1.0, 1.5, 0);
                QVERIFY(d.problem().contains("minor radius"));
            },
            false);
        QCOMPARE(doc()->scene().patches.size(), patches + 1);
    }

    void curvesAreDrawnInAViewEditedInTheDocksAndMadeIntoSurfaces() {
        openDemo();
        ViewLayout* layout = m_window->views();
        Viewport* top = layout->view(StandardView::Top);
        layout->setActiveView(top);
        const core::Camera camera = top->camera();
        const int W = top->width(), H = top->height();
        // Four clicks on the XY plane where these world points show; Enter makes the curve.
        const std::vector<glm::dvec3> wanted = {{-0.5, -0.4, 0}, {0.1, 0.6, 0}, {0.7, -0.2, 0}, {1.2, 0.5, 0}};
        action("Curve by Points")->trigger();
        QVERIFY(top->toolAs<ui::CurveTool>());
        for (const glm::dvec3& q : wanted) {
            const glm::dvec2 w = *projectToWindow(camera, q, W, H);
            QTest::mouseClick(top, Qt::LeftButton, {}, QPoint(int(std::lround(w.x)), int(std::lround(w.y))));
        }
        const int steps = doc()->historyCount();
        QTest::keyClick(top, Qt::Key_Return);
        QVERIFY(!top->tool());
        QCOMPARE(doc()->historyCount(), steps + 1);
        QCOMPARE(doc()->scene().curves.size(), size_t(1));
        const core::CurveObject drawn = doc()->scene().curves[0];
        QCOMPARE(drawn.curve.degree(), 3);
        const double pixel = camera.orthographicHeight / H; // clicks land within a pixel
        for (size_t k = 0; k < wanted.size(); ++k) {
            QVERIFY(glm::length(drawn.curve.points()[k] - wanted[k]) < pixel);
            QCOMPARE(drawn.curve.points()[k].z, 0.0); // on the plane exactly
        }
        QCOMPARE(doc()->currentCurve(), drawn.id);
        // The docks show it: its control points, and its knots for an exact insertion.
        auto* points = m_window->findChild<QTableView*>("ControlPointTable");
        QVERIFY(points);
        QCOMPARE(points->model()->rowCount(), 4);
        QVERIFY(edits()->insertCurveKnot(drawn.id, 0.3).ok());
        const QString name = QString::fromStdString(drawn.name);
        QCOMPARE(doc()->undoText(), QString("Insert knot 0.3 into %1").arg(name));
        const core::NurbsCurve refined = doc()->curve(drawn.id)->curve;
        QCOMPARE(points->model()->rowCount(), 5);
        for (double t : {0.0, 0.2, 0.55, 0.9, 1.0})
            QVERIFY(glm::length(refined.evaluate(t) - drawn.curve.evaluate(t)) < 1e-12);
        QVERIFY(edits()->setCurveKnot(drawn.id, 4, 0.35).ok()); // the inserted knot, moved
        QCOMPARE(doc()->undoText(), QString("Set knot 4 of %1 to 0.35").arg(name));
        doc()->undo();
        QVERIFY(edits()->setCurveWeight(drawn.id, 1, 2.0).ok());
        QCOMPARE(doc()->undoText(), QString("Set weight of point 1 of %1").arg(name));
        doc()->undo();
        doc()->undo();
        // A second curve above it, and a loft through both from the Surface menu.
        core::CurveData d = drawn.curve.data();
        for (glm::dvec3& q : d.points)
            q += glm::dvec3(0, 0, 1.5);
        const auto second = edits()->addCurve(core::NurbsCurve(d), "Upper");
        QVERIFY(second.ok());
        doc()->setSelectedCurves({drawn.id, *second});
        const size_t patches = doc()->scene().patches.size();
        action("Loft")->trigger();
        QCOMPARE(doc()->scene().patches.size(), patches + 1);
        const core::BSplineSurface& loft = current().surface;
        for (double t : {0.0, 0.3, 0.8, 1.0}) {
            QVERIFY(glm::length(at(loft, t, 0) - drawn.curve.evaluate(t)) < 1e-12);
            QVERIFY(glm::length(at(loft, t, 1) - core::NurbsCurve(d).evaluate(t)) < 1e-12);
        }
        // A sweep of the first along a straight rail, through its dialog.
        const auto rail = edits()->addCurve(
            core::NurbsCurve(core::CurveData{1, {0, 0, 1, 1}, {{-0.5, -0.4, 0}, {-0.5, -0.4, 3}}, {}}), "Rail");
        doc()->setSelectedCurves({drawn.id, *rail});
        answer<CurveToolDialog>("Sweep…", [](CurveToolDialog& dialog) {
            auto p = dialog.parameters();
            p.sections = 6;
            dialog.setParameters(p);
        });
        QCOMPARE(doc()->scene().patches.size(), patches + 2);
        QVERIFY(edits()->lastDeviation() < 1e-9); // a straight rail: an exact extrusion
        QVERIFY(glm::length(at(current().surface, 0.4, 1) - (drawn.curve.evaluate(0.4) + glm::dvec3(0, 0, 3))) < 1e-9);
        // The wrong number of curves is refused with the reason.
        doc()->setSelectedCurves({drawn.id});
        action("Coons Patch")->trigger();
        QVERIFY(m_window->lastError().contains("four") || m_window->lastError().contains("4 curve"));
        QCOMPARE(doc()->scene().patches.size(), patches + 2);
    }

    void aVaseFromAProfileDrawnInTheFrontViewIsSavedAndRayTraced() {
        m_window->files()->newScene();
        ViewLayout* layout = m_window->views();
        Viewport* front = layout->view(StandardView::Front);
        layout->setActiveView(front);
        const core::Camera camera = front->camera();
        const int W = front->width(), H = front->height();
        // A profile in the XZ plane: radius x at height z.
        const std::vector<glm::dvec3> profile = {{0.6, 0, -0.8}, {0.9, 0, -0.3}, {0.4, 0, 0.2}, {0.7, 0, 0.8}};
        action("Curve by Points")->trigger();
        for (const glm::dvec3& q : profile) {
            const glm::dvec2 w = *projectToWindow(camera, q, W, H);
            QTest::mouseClick(front, Qt::LeftButton, {}, QPoint(int(std::lround(w.x)), int(std::lround(w.y))));
        }
        QTest::keyClick(front, Qt::Key_Return);
        QCOMPARE(doc()->scene().curves.size(), size_t(1));
        const core::NurbsCurve drawn = doc()->scene().curves[0].curve;
        for (const glm::dvec3& q : drawn.points())
            QCOMPARE(q.y, 0.0); // on the front view's plane
        doc()->setSelectedCurves({doc()->scene().curves[0].id});
        answer<CurveToolDialog>("Revolve…", [](CurveToolDialog& d) {
            auto p = d.parameters();
            p.axisPoint = glm::dvec3(0.0), p.axis = {0, 0, 1}, p.degrees = 360;
            d.setParameters(p);
        });
        QCOMPARE(doc()->scene().patches.size(), size_t(1));
        // Exact: at every (u, v) the radius about z and the height are the profile's at v.
        const core::BSplineSurface vase = doc()->scene().patches[0].surface;
        for (double u : {0.0, 0.13, 0.5, 0.77})
            for (double v : {0.0, 0.2, 0.45, 0.8, 1.0}) {
                const glm::dvec3 p = at(vase, u, v), c = drawn.evaluate(v);
                QVERIFY(std::abs(std::hypot(p.x, p.y) - c.x) < 1e-12);
                QVERIFY(std::abs(p.z - c.z) < 1e-12);
            }
        // Saved and opened again: the curve and the vase come back as they were.
        QTemporaryDir dir;
        QVERIFY(m_window->saveTo(dir.filePath("vase.s3d")));
        const core::Scene saved = doc()->scene();
        QVERIFY(m_window->openFile(dir.filePath("vase.s3d"), true));
        QVERIFY(doc()->scene() == saved);
        // Ray-traced from the front view, at its size, through its orthographic camera.
        layout->setActiveView(front);
        RenderWindow* rw = m_window->renderWindow();
        QSignalSpy done(rw, &RenderWindow::renderFinished);
        rw->startRender();
        QVERIFY(done.wait(60000));
        QCOMPARE(rw->renderer().film()->width(), front->width());
        const render::Film& film = *rw->renderer().film();
        // Its coverage against the analytic silhouette: seen along y, a surface of revolution
        // about z covers |x| <= r(z) between its end heights, where (r, z) is the profile
        // (z increases along it: bisection finds the v at a height).
        const auto covered = [&](const QPointF& pixel) {
            const glm::dvec3 o = front->camera().ray(pixel.x(), pixel.y(), W, H).origin;
            if (o.z < drawn.evaluate(0).z || o.z > drawn.evaluate(1).z)
                return false;
            double lo = 0, hi = 1;
            for (int i = 0; i < 60; ++i)
                (drawn.evaluate(0.5 * (lo + hi)).z < o.z ? lo : hi) = 0.5 * (lo + hi);
            return std::abs(o.x) <= drawn.evaluate(0.5 * (lo + hi)).x;
        };
        const glm::dvec3 background(film.pixel(0, 0));
        QVERIFY(!covered({0.5, 0.5}));
        int inside = 0, checked = 0;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const QPointF c(x + 0.5, y + 0.5);
                const bool analytic = covered(c);
                bool nearEdge = false; // within 1.5 pixels of the silhouette: a blend of both
                for (const QPointF d : {QPointF(1.5, 0), QPointF(-1.5, 0), QPointF(0, 1.5), QPointF(0, -1.5)})
                    nearEdge |= covered(c + d) != analytic;
                if (nearEdge)
                    continue;
                ++checked;
                inside += analytic;
                const bool shown = glm::length(glm::dvec3(film.pixel(x, y)) - background) > 1e-6;
                if (shown != analytic)
                    QFAIL(qPrintable(QString("pixel %1, %2: %3 in the render, %4 analytically")
                                         .arg(x).arg(y).arg(shown ? "vase" : "background")
                                         .arg(analytic ? "vase" : "background")));
            }
        QVERIFY(inside > checked / 20); // the vase fills a good part of the view
        rw->close();
    }
};

QTEST_MAIN(SurfaceMenuTest)
#include "SurfaceMenuTests.moc"
