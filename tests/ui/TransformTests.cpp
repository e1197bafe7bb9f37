// Moving, rotating and scaling through the gizmo and Edit > Transform (answered on the modal
// dialog itself): typed values against the affine map computed here, snapping, copies, mirror
// keeping normals; each one undo step.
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

class TransformTest : public GuiFixture {
    Q_OBJECT

private slots:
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
};

QTEST_MAIN(TransformTest)
#include "TransformTests.moc"
