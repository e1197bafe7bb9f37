// The modelling workspace driven through its menus and dialogs (answered the way a user does,
// on the modal dialog itself): typed transforms against the affine map computed here, copies,
// mirror keeping normals, split/join/reverse/refine/rebuild against the surface before, exact
// primitives against their equations; each one undo step.
#include "patchwork/ui/docks/AnalysisDock.h"
#include "patchwork/ui/views/Gizmo.h"
#include "GuiTestSetup.h"

#include "patchwork/ui/windows/MainWindow.h"
#include "patchwork/ui/views/ViewLayout.h"
#include "patchwork/ui/tools/CurveTool.h"
#include "patchwork/ui/views/Viewport.h"
#include "patchwork/ui/controllers/ModelingController.h"
#include "patchwork/ui/dialogs/PatchOperationDialogs.h"
#include "patchwork/ui/dialogs/PrimitiveDialog.h"
#include "patchwork/ui/windows/RenderWindow.h"
#include "patchwork/ui/dialogs/TransformDialog.h"

#include "patchwork/editor/Document.h"
#include "patchwork/editor/Editor.h"
#include "patchwork/editor/Picking.h"

#include "patchwork/core/Evaluator.h"
#include "patchwork/core/Lighting.h"
#include "patchwork/render/Analysis.h"
#include "patchwork/render/Film.h"
#include "patchwork/render/ProgressiveRenderer.h"
#include "patchwork/render/RenderScene.h"
#include "patchwork/render/Shading.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QApplication>
#include <QMouseEvent>
#include <QSettings>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QSignalSpy>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <functional>

using namespace ui;
using namespace editor;

namespace {

const QString kScenes = QStringLiteral(PATCHWORK_SCENES_DIR);

glm::dvec3 at(const core::BSplineSurface& s, double u, double v) {
    return core::evaluateDeBoor(s, u, v).position;
}

glm::dvec3 normalAt(const core::BSplineSurface& s, double u, double v) {
    const core::SurfacePoint p = core::evaluateDeBoor(s, u, v);
    return glm::normalize(glm::cross(p.du, p.dv));
}

// Max distance between f(u, v) and g(map(u, v)) over an 11 x 11 grid of f's domain.
template <class Map>
double gap(const core::BSplineSurface& f, const core::BSplineSurface& g, Map map) {
    const auto [u0, u1] = f.domain(core::ParamDir::U);
    const auto [v0, v1] = f.domain(core::ParamDir::V);
    double worst = 0;
    for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j) {
            const double u = u0 + (u1 - u0) * i / 10, v = v0 + (v1 - v0) * j / 10;
            worst = std::max(worst, glm::length(map(at(f, u, v)) - at(g, u, v)));
        }
    return worst;
}

} // namespace

class WorkspaceTest : public QObject {
    Q_OBJECT
public:
    static void initMain() { gui_tests::setUpApplication(); }

private:
    std::unique_ptr<MainWindow> m_window;
    Document* doc() { return m_window->document(); }
    Editor* edits() { return m_window->editor(); }

    void openDemo(const QString& name = "two-patches.s3d") {
        QVERIFY(m_window->openFile(kScenes + "/" + name, true));
    }
    QAction* action(const QString& text) {
        QAction* a = gui_tests::findAction(*m_window, text);
        if (!a)
            qFatal("no action %s", qPrintable(text));
        return a;
    }
    // Triggers the action and answers the modal dialog it opens with `answer` (then OK).
    template <class Dialog>
    void answer(const QString& text, std::function<void(Dialog&)> fill, bool accept = true) {
        bool seen = false;
        QTimer::singleShot(0, this, [&] {
            auto* d = qobject_cast<Dialog*>(QApplication::activeModalWidget());
            QVERIFY(d);
            seen = true;
            fill(*d);
            accept ? d->accept() : d->reject();
        });
        action(text)->trigger();
        QVERIFY(seen);
    }
    const core::PatchObject& current() { return *doc()->patch(doc()->currentPatch()); }

private slots:
    void init() { m_window = gui_tests::showMainWindow(); }
    void cleanup() {
        gui_tests::closeMainWindow(m_window);
        QSettings().remove("snap"); // snapping is remembered: no test leaves it on for others
    }

    // Whole pixels throughout (QTest presses at integer positions): a drag of 37 pixels is 37.
    void drag(Viewport* v, QPointF from, QPointF to) {
        from = QPointF(from.toPoint()), to = QPointF(to.toPoint());
        QTest::mousePress(v, Qt::LeftButton, {}, from.toPoint());
        for (double f : {0.3, 1.0}) { // past the drag threshold, then to the end
            const QPointF p = from + f * (to - from);
            QMouseEvent move(QEvent::MouseMove, p, v->mapToGlobal(p), Qt::NoButton,
                             Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(v, &move);
        }
    }
    void release(Viewport* v, QPointF at) { QTest::mouseRelease(v, Qt::LeftButton, {}, at.toPoint()); }

    void theGizmoDragsAlongAnAxisSnapsAndTakesATypedDistance() {
        openDemo("32-patches.s3d");
        Viewport* top = m_window->views()->view(StandardView::Top);
        const int W = top->width(), H = top->height();
        const core::PatchObject patch = doc()->scene().patches[9];
        const glm::dvec3 start = patch.surface.point(1, 2);
        doc()->setCurrentPatch(patch.id);
        doc()->setSelectedPoints({{patch.id, 1, 2}});
        const auto g = top->gizmo();
        QVERIFY(g);
        QCOMPARE(g->pivot, start);
        const core::Camera camera = top->camera();
        const glm::dvec2 o = *projectToWindow(camera, start, W, H);
        const glm::dvec2 tip = *projectToWindow(camera, start + glm::dvec3(g->length, 0, 0), W, H);
        QVERIFY(std::abs(glm::length(tip - o) - kGizmoPixels) < 1e-6); // its size on screen
        const QPointF grab(QPoint(int(std::lround(o.x + 0.7 * (tip.x - o.x))), int(std::lround(o.y + 0.7 * (tip.y - o.y)))));
        QCOMPARE(pickGizmoAxis(*g, camera, {grab.x(), grab.y()}, W, H), 0);
        // Snapped to the grid: x lands on the grid line nearest 37 pixels further right; y and
        // z do not move at all, though the cursor drifted 9 pixels down too.
        action("Snap to Grid")->setChecked(true);
        const int steps = doc()->historyCount();
        drag(top, grab, grab + QPointF(37, 9));
        release(top, grab + QPointF(37, 9));
        const double perPixel = camera.orthographicHeight / H; // x right, y up, in world units
        const core::Bounds b = doc()->scene().bounds();
        const double step = gridStep(0.5 * glm::length(b.extent()));
        const glm::dvec3 now = doc()->patch(patch.id)->surface.point(1, 2);
        QVERIFY(std::abs(now.x - std::round((start.x + 37 * perPixel) / step) * step) < 1e-12);
        QVERIFY(std::abs(std::remainder(now.x, step)) < 1e-12);
        QCOMPARE(now.y, start.y);
        QCOMPARE(now.z, start.z);
        QCOMPARE(doc()->historyCount(), steps + 1); // one undo step
        doc()->undo();
        QCOMPARE(doc()->patch(patch.id)->surface.point(1, 2), start);
        action("Snap to Grid")->setChecked(false);

        // A typed distance: grab the y arrow, move a little, type 1.5 and Enter: exactly 1.5.
        const glm::dvec2 tipY = *projectToWindow(camera, start + glm::dvec3(0, g->length, 0), W, H);
        const QPointF grabY(o.x + 0.7 * (tipY.x - o.x), o.y + 0.7 * (tipY.y - o.y));
        drag(top, grabY, grabY + QPointF(3, -20));
        QTest::keyClicks(top, "1.5");
        QTest::keyClick(top, Qt::Key_Return);
        release(top, grabY + QPointF(3, -20));
        QCOMPARE(doc()->patch(patch.id)->surface.point(1, 2), start + glm::dvec3(0, 1.5, 0));
        QCOMPARE(doc()->historyCount(), steps + 1);
        doc()->undo();

        // Snapped to a point: dragged near another patch's control point, it lands on it.
        action("Snap to Points")->setChecked(true);
        const glm::dvec3 other = doc()->scene().patches[10].surface.point(2, 1);
        const glm::dvec2 p0 = *projectToWindow(camera, start, W, H);
        const glm::dvec2 p1 = *projectToWindow(camera, other, W, H);
        drag(top, QPointF(p0.x, p0.y), QPointF(p1.x + 2, p1.y - 2));
        release(top, QPointF(p1.x + 2, p1.y - 2));
        QCOMPARE(doc()->patch(patch.id)->surface.point(1, 2), other);
        QVERIFY(doc()->undoText().contains("Move"));
    }

    void typedMoveRotateAndScaleAreOneUndoStepEach() {
        openDemo();
        doc()->setCurrentPatch(doc()->scene().patches[0].id);
        const core::PatchObject before = current();
        const int steps = doc()->historyCount();
        // Rotate 90 degrees about Z through the origin: (x, y, z) -> (-y, x, z), exactly.
        answer<TransformDialog>("Transform…", [](TransformDialog& d) {
            d.setOperation(TransformDialog::Operation::Rotate);
            d.setRotation(2, 90);
            d.setPivot(TransformDialog::Pivot::Origin);
        });
        for (size_t k = 0; k < before.surface.points().size(); ++k) {
            const glm::dvec3 p = before.surface.points()[k], q = current().surface.points()[k];
            QCOMPARE(q, glm::dvec3(-p.y, p.x, p.z)); // bit for bit: quarter turns are exact
        }
        QCOMPARE(doc()->historyCount(), steps + 1);
        QVERIFY(doc()->undoText().startsWith("Rotate 90 degrees about Z"));
        // Scale by (2, 1, 0.5) about a typed point c: p -> c + f (p - c).
        const glm::dvec3 c(1, -2, 0.5);
        const core::PatchObject rotated = current();
        answer<TransformDialog>("Transform…", [&](TransformDialog& d) {
            d.setOperation(TransformDialog::Operation::Scale);
            d.setVector({2, 1, 0.5});
            d.setPivot(TransformDialog::Pivot::Point, c);
        });
        QVERIFY(gap(rotated.surface, current().surface, [&](glm::dvec3 p) {
                    return c + glm::dvec3(2, 1, 0.5) * (p - c);
                }) < 1e-12);
        // Undo twice: the patch as it was, bit for bit.
        doc()->undo();
        doc()->undo();
        QCOMPARE(current().surface, before.surface);
        // Selected control points move alone ("move 1.5 along X").
        doc()->setSelectedPoints({{before.id, 1, 1}, {before.id, 2, 1}});
        answer<TransformDialog>("Transform…", [](TransformDialog& d) {
            d.setOperation(TransformDialog::Operation::Move);
            d.setVector({1.5, 0, 0});
        });
        QCOMPARE(current().surface.point(1, 1), before.surface.point(1, 1) + glm::dvec3(1.5, 0, 0));
        QCOMPARE(current().surface.point(0, 0), before.surface.point(0, 0));
        // A zero scale would flatten the patch: refused, nothing changes.
        const int n = doc()->historyCount();
        answer<TransformDialog>("Transform…", [](TransformDialog& d) {
            d.setOperation(TransformDialog::Operation::Scale);
            d.setVector({1, 0, 1});
        });
        QCOMPARE(doc()->historyCount(), n);
        QVERIFY(m_window->lastError().contains("not invertible"));
    }

    void mirrorACopyKeepsTheOriginalAndTheNormalsOutward() {
        openDemo("rational-sphere.s3d");
        const core::PatchObject sphere = doc()->scene().patches[0];
        doc()->setCurrentPatch(sphere.id);
        const size_t patches = doc()->scene().patches.size();
        answer<TransformDialog>("Transform…", [](TransformDialog& d) {
            d.setOperation(TransformDialog::Operation::Mirror);
            d.setMirrorPlane(0); // x flips
            d.setPivot(TransformDialog::Pivot::Point, {3, 0, 0});
            d.setCopy(true);
        });
        QCOMPARE(doc()->scene().patches.size(), patches + 1);
        QCOMPARE(doc()->scene().patches[0].surface, sphere.surface); // the original stays
        const core::PatchObject& copy = doc()->scene().patches.back();
        // Every point of the copy is the mirror image of a point of the original (x -> 6 - x),
        // and its normal still points away from its centre, like the original's.
        const glm::dvec3 centre(6 - 0.0, 0, 0);
        for (double u : {0.1, 0.4, 0.7})
            for (double v : {0.2, 0.5, 0.8}) {
                const glm::dvec3 p = at(copy.surface, u, v);
                const glm::dvec3 original = at(sphere.surface, 1 - u, v); // u runs back
                QVERIFY(glm::length(p - glm::dvec3(6 - original.x, original.y, original.z)) < 1e-12);
                QVERIFY(glm::dot(normalAt(copy.surface, u, v), p - centre) > 0);
            }
        doc()->undo();
        QCOMPARE(doc()->scene().patches.size(), patches);
    }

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

    void theGizmosRingsRotateAndItsSquaresScaleWithSnapsAndTypedValues() {
        openDemo();
        Viewport* top = m_window->views()->view(StandardView::Top);
        const int W = top->width(), H = top->height();
        const core::PatchObject patch = doc()->scene().patches[0];
        std::vector<ControlPointRef> all;
        for (int j = 0; j < patch.surface.count(core::ParamDir::V); ++j)
            for (int i = 0; i < patch.surface.count(core::ParamDir::U); ++i)
                all.push_back({patch.id, i, j});
        doc()->setSelectedPoints(all);
        const Gizmo g = *top->gizmo();
        const core::Camera camera = top->camera();
        auto screen = [&](glm::dvec3 p) {
            const glm::dvec2 w = *projectToWindow(camera, p, W, H);
            return QPointF(w.x, w.y);
        };
        auto pointsNow = [&] { return doc()->patch(patch.id)->surface.points(); };
        // The z ring, grabbed on +x and dragged round to +y, snapped to 15 degree steps: a
        // quarter turn about the pivot, to rounding.
        action("Snap to Grid")->setChecked(true);
        const QPointF from = screen(g.pivot + glm::dvec3(kRingRadius * g.length, 0, 0));
        QCOMPARE(pickGizmo(g, camera, {from.x(), from.y()}, W, H), (GizmoPick{GizmoPick::Ring, 2}));
        const int steps = doc()->historyCount();
        drag(top, from, screen(g.pivot + glm::dvec3(0.05, kRingRadius * g.length, 0)));
        release(top, screen(g.pivot + glm::dvec3(0.05, kRingRadius * g.length, 0)));
        QCOMPARE(doc()->historyCount(), steps + 1);
        for (size_t k = 0; k < all.size(); ++k) {
            const glm::dvec3 d = patch.surface.points()[k] - g.pivot;
            QVERIFY(glm::length(pointsNow()[k] - (g.pivot + glm::dvec3(-d.y, d.x, d.z))) < 1e-12);
        }
        doc()->undo();
        // The x scale square dragged to twice its distance: x doubles about the pivot.
        const QPointF square = screen(g.pivot + glm::dvec3(kScaleHandleAt * g.length, 0, 0));
        QCOMPARE(pickGizmo(g, camera, {square.x(), square.y()}, W, H), (GizmoPick{GizmoPick::Scale, 0}));
        const QPointF twice = screen(g.pivot + glm::dvec3(2 * kScaleHandleAt * g.length, 0.01, 0));
        drag(top, square, twice);
        release(top, twice);
        for (size_t k = 0; k < all.size(); ++k) {
            const glm::dvec3 p = patch.surface.points()[k], q = pointsNow()[k];
            QVERIFY(std::abs(q.x - (g.pivot.x + 2 * (p.x - g.pivot.x))) < 1e-12);
            QCOMPARE(q.y, p.y);
            QCOMPARE(q.z, p.z);
        }
        doc()->undo();
        action("Snap to Grid")->setChecked(false);
        // A typed angle while holding the ring: exactly 30 degrees.
        drag(top, from, from + QPointF(0, -15));
        QTest::keyClicks(top, "30");
        QTest::keyClick(top, Qt::Key_Return);
        release(top, from + QPointF(0, -15));
        const double c = std::cos(glm::radians(30.0)), s = std::sin(glm::radians(30.0));
        for (size_t k = 0; k < all.size(); ++k) {
            const glm::dvec3 d = patch.surface.points()[k] - g.pivot;
            QVERIFY(glm::length(pointsNow()[k] - (g.pivot + glm::dvec3(c * d.x - s * d.y, s * d.x + c * d.y, d.z))) < 1e-12);
        }
        QCOMPARE(doc()->historyCount(), steps + 1); // the drag and the typed value: one step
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
        const glm::dvec2 middle = *projectToWindow(front->camera(), {0, 0, 0}, W, H);
        const glm::dvec3 background(film.pixel(2, 2)), centre(film.pixel(int(middle.x), int(middle.y)));
        QVERIFY(glm::length(centre - background) > 0.05); // the vase, where the view shows it
        rw->close();
    }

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
};

QTEST_MAIN(WorkspaceTest)
#include "WorkspaceTests.moc"
