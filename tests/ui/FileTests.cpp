// Files through the editor: save and reopen, a bad file losing nothing, autosave and recovery
// after a crash, STEP and IGES opened as untitled scenes and exported in the imported unit.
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

class FileTest : public GuiFixture {
    Q_OBJECT

private slots:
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
            // A CAD model's nets are noise until a face is picked: the views draw the current
            // patch's only, until View > Nets and Trims of All Patches asks for all.
            QVERIFY(!view()->allPatchOverlays());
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

    void importKeepsTheMeshesOfAFileNotOnlyItsPatches() {
        // A CAD face that cannot be an exact patch comes as a mesh: File > Import must not drop it.
        QTemporaryDir dir;
        const QString path = dir.filePath("patch-and-mesh.s3d");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("#@name fallback face\nM 3 1 0\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\nE 0 0 0\n"
                   "#@name plane\nT 1 1 0\nk 0 0 0 1 1\nk 1 0 0 1 1\n"
                   "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nE 0 0 0\n");
        file.close();
        openDemo();
        const core::Scene before = doc()->scene();
        QVERIFY(m_window->files()->importFile(path, true));
        QCOMPARE(doc()->scene().patches.size(), before.patches.size() + 1);
        QCOMPARE(doc()->scene().meshes.size(), before.meshes.size() + 1);
        QCOMPARE(QString::fromStdString(doc()->scene().meshes.back().name), QString("fallback face"));
        QCOMPARE(doc()->scene().meshes.back().mesh.triangleIndices().size(), size_t(3));
        doc()->undo(); // one step takes both away
        QVERIFY(doc()->scene() == before);
        doc()->redo();
        QCOMPARE(doc()->scene().meshes.size(), before.meshes.size() + 1);
        QCOMPARE(doc()->scene().patches.back().name, std::string("plane"));
    }

    void aFileThatCrashesOpenCascadeIsRefusedAndTheDocumentAndItsHistoryStay() {
        if (!io::hasOpenCascade())
            QSKIP("built without Open CASCADE");
        openDemo();
        const auto added = m_window->editor()->duplicatePatch(doc()->scene().patches[0].id);
        QVERIFY(added.ok());
        const core::Scene edited = doc()->scene();
        const QString undo = doc()->undoText();
        const QString path = doc()->filePath();
        // Open CASCADE 7.6 dies of a segmentation fault on it; the helper process dies, not we.
        const QString hostile = kScenes + "/../tests/data/cad/hostile/zero-pole-bspline-surface.stp";
        QVERIFY(!m_window->openFile(hostile, true));
        QVERIFY(m_window->lastError().contains("zero-pole-bspline-surface.stp"));
        QVERIFY(m_window->lastError().contains("crashed"));
        QVERIFY(!m_window->files()->importFile(hostile, true));
        QVERIFY(doc()->scene() == edited);
        QCOMPARE(doc()->undoText(), undo);
        QCOMPARE(doc()->filePath(), path);
        doc()->undo(); // the history is the one it was
        QCOMPARE(doc()->scene().patches.size(), edited.patches.size() - 1);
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

QTEST_MAIN(FileTest)
#include "FileTests.moc"
