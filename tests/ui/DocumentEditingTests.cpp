// The document edited through the viewport and the docks: picking, dragging with and without an
// axis, knot and degree edits (exact, or refused changing nothing), new and deleted patches,
// each one undo step.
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

class DocumentEditingTest : public GuiFixture {
    Q_OBJECT

private slots:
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
};

QTEST_MAIN(DocumentEditingTest)
#include "DocumentEditingTests.moc"
