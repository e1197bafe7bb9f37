// Trimmed patches in the editor: shown trimmed, their loops listed, holes drawn in the view and
// loops deleted, each one undo step.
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

class TrimEditingTest : public GuiFixture {
    Q_OBJECT

private slots:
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
};

QTEST_MAIN(TrimEditingTest)
#include "TrimEditingTests.moc"
