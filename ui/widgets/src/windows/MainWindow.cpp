#include "patchwork/ui/windows/MainWindow.h"

#include "patchwork/ui/tools/HoleTool.h"

#include "common/WidgetHelpers.h"

#include "patchwork/ui/docks/AnalysisDock.h"
#include "patchwork/ui/dialogs/CompareDialog.h"
#include "patchwork/ui/docks/ControlPointDock.h"
#include "patchwork/ui/controllers/FileController.h"
#include "patchwork/ui/docks/HistoryDock.h"
#include "patchwork/ui/docks/KnotDock.h"
#include "patchwork/ui/controllers/ModelingController.h"
#include "patchwork/ui/docks/PropertiesDock.h"
#include "patchwork/ui/docks/TrimDock.h"
#include "patchwork/io/SceneFile.h"
#include "patchwork/ui/docks/SceneDock.h"
#include "patchwork/editor/Document.h"
#include "patchwork/ui/dialogs/ExportMeshDialog.h"
#include "patchwork/ui/dialogs/NewPatchDialog.h"
#include "patchwork/ui/windows/RenderWindow.h"
#include "patchwork/ui/views/ViewLayout.h"
#include "patchwork/ui/views/Viewport.h"
#include "patchwork/editor/Editor.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>

#include <glm/geometric.hpp>

namespace ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName("MainWindow");
    m_document = new editor::Document(this);
    m_editor = new editor::Editor(m_document, this);
    m_views = new ViewLayout(m_editor, this);
    setCentralWidget(m_views);
    setAcceptDrops(true);

    m_sceneDock = new SceneDock(m_editor, this);
    m_pointDock = new ControlPointDock(m_editor, this);
    m_knotDock = new KnotDock(m_editor, this);
    m_propertiesDock = new PropertiesDock(m_editor, this);
    m_trimDock = new TrimDock(m_editor, this);
    auto* history = new HistoryDock(m_document, this);
    m_analysisDock = new AnalysisDock(m_editor, this);
    connect(m_analysisDock, &AnalysisDock::edgesChanged, this,
            [this](const std::vector<ContinuityEdgeMark>& marks) {
                m_views->forEachView([&](Viewport& v) {
                    v.setContinuityEdges(m_analysisDock->isVisible() ? marks : std::vector<ContinuityEdgeMark>{});
                });
            });
    addDockWidget(Qt::LeftDockWidgetArea, m_sceneDock);
    addDockWidget(Qt::LeftDockWidgetArea, m_propertiesDock);
    addDockWidget(Qt::LeftDockWidgetArea, m_trimDock);
    tabifyDockWidget(m_propertiesDock, m_trimDock);
    connect(m_trimDock, &TrimDock::drawHoleRequested, this, [this](bool round) {
        Viewport* view = m_views->activeView();
        view->setTool(std::make_unique<HoleTool>(*view, round ? HoleTool::Shape::Round
                                                              : HoleTool::Shape::Rectangle));
    });
    m_propertiesDock->raise();
    addDockWidget(Qt::RightDockWidgetArea, m_pointDock);
    addDockWidget(Qt::RightDockWidgetArea, m_knotDock);
    addDockWidget(Qt::RightDockWidgetArea, history);
    tabifyDockWidget(m_pointDock, m_knotDock);
    tabifyDockWidget(m_knotDock, history);
    tabifyDockWidget(history, m_analysisDock);
    // The edges are coloured while the dock shows; measured as it opens.
    connect(m_analysisDock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible)
            m_analysisDock->measureNow();
        else
            m_views->forEachView([](Viewport& v) { v.setContinuityEdges({}); });
    });
    m_pointDock->raise();
    // Most of the window for the viewport; docks at useful widths.
    resizeDocks({m_sceneDock, m_pointDock}, {230, 330}, Qt::Horizontal);

    m_hoverLabel = new QLabel(this);
    m_selectionLabel = new QLabel(this);
    statusBar()->addWidget(m_hoverLabel, 1);
    statusBar()->addPermanentWidget(m_selectionLabel);
    m_views->forEachView([this](Viewport& v) {
        connect(&v, &Viewport::hoverInfo, m_hoverLabel, &QLabel::setText);
        connect(&v, &Viewport::statusMessage, this, [this](const QString& t) { showMessage(t); });
    });
    connect(m_document, &editor::Document::editRefused, this, [this](const QString& reason) {
        m_lastError = reason;
        showMessage(reason, 8000);
    });
    auto updateSelection = [this] {
        const auto* p = m_document->patch(m_document->currentPatch());
        const auto* c = p ? nullptr : m_document->curve(m_document->currentCurve());
        const size_t n = m_document->selectedPoints().size();
        m_selectionLabel->setText(p || c ? tr("%1 · %n point(s) selected", nullptr, int(n))
                                               .arg(QString::fromStdString(p ? p->name : c->name))
                                         : tr("nothing selected"));
    };
    connect(m_document, &editor::Document::selectionChanged, this, updateSelection);
    connect(m_document, &editor::Document::structureChanged, this, updateSelection);
    connect(m_document, &editor::Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_document, &editor::Document::filePathChanged, this, &MainWindow::updateTitle);

    m_files = new FileController(m_editor, this);
    connect(m_files, &FileController::message, this, &MainWindow::showMessage);
    m_modeling = new ModelingController(m_editor, m_views, this);
    connect(m_modeling, &ModelingController::message, this, &MainWindow::showMessage);
    createActions();
    updateTitle();
    updateSelection();


    QSettings settings;
    resize(1280, 800);
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
}

Viewport* MainWindow::viewport() const {
    return m_views->view(editor::StandardView::Perspective);
}

MainWindow::~MainWindow() {
    // The document (a child) outlives our members; its last signals must not reach them.
    m_document->disconnect(this);
    m_document->disconnect(m_files);
    // Closing hides the docks after this body: the Analysis dock's visibilityChanged must not
    // reach the views then (UBSan caught it calling into a half-destroyed window).
    m_analysisDock->disconnect(this);
}

void MainWindow::createActions() {
    auto* file = menuBar()->addMenu(tr("&File"));
    auto add = [this](QMenu* menu, const QString& text, const QKeySequence& key, const QString& tip,
                      auto slot) { return addMenuAction(menu, this, text, key, tip, slot); };
    add(file, tr("&New"), QKeySequence::New, tr("Start an empty scene"),
        [this] { m_files->newScene(); });
    add(file, tr("&Open…"), QKeySequence::Open, tr("Open a scene: s3d, STEP, IGES or OBJ"),
        [this] { m_files->open(); });
    add(file, tr("&Import…"), QKeySequence(Qt::CTRL | Qt::Key_I),
        tr("Add the patches of an s3d, STEP, IGES or OBJ file to this scene (one undo step)"),
        [this] { m_files->import(); });
    m_files->setRecentMenu(file->addMenu(tr("Open &Recent")));
    add(file, tr("&Save"), QKeySequence::Save, tr("Save the scene with the current view"),
        [this] { m_files->save(); });
    add(file, tr("Save &As…"), QKeySequence::SaveAs, tr("Save the scene under a new name"),
        [this] { m_files->saveAs(); });
    file->addSeparator();
    add(file, tr("Expor&t Scene…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E),
        tr("Write the patches as STEP, IGES or OBJ free-form"), [this] { m_files->exportScene(); });
    add(file, tr("&Export Mesh…"), QKeySequence(Qt::CTRL | Qt::Key_E),
        tr("Write the tessellated surfaces as OBJ, PLY, STL or OFF"), &MainWindow::exportMesh);
    file->addSeparator();
    add(file, tr("&Quit"), QKeySequence::Quit, tr("Close Patchwork"), &QWidget::close);

    auto* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_document->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setToolTip(tr("Undo the last edit"));
    QAction* redo = m_document->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence::Redo});
    redo->setToolTip(tr("Redo the edit undone last"));
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    add(edit, tr("&Delete"), QKeySequence::Delete, tr("Delete the current patch or curve"),
        &MainWindow::deleteSelection);
    add(edit, tr("Select All Points"), QKeySequence::SelectAll,
        tr("Select every control point of the current patch"), [this] {
            const auto* p = m_document->patch(m_document->currentPatch());
            if (!p)
                return;
            std::vector<editor::ControlPointRef> all;
            for (int j = 0; j < p->surface.count(core::ParamDir::V); ++j)
                for (int i = 0; i < p->surface.count(core::ParamDir::U); ++i)
                    all.push_back({p->id, i, j});
            m_document->setSelectedPoints(all);
        });

    auto* create = menuBar()->addMenu(tr("&Create"));
    add(create, tr("New &Patch…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N),
        tr("Add a flat patch at the view centre"), &MainWindow::newPatch);
    m_modeling->populate(edit, create, menuBar()->addMenu(tr("&Surface")));

    createViewMenu();

    auto* renderMenu = menuBar()->addMenu(tr("&Render"));
    add(renderMenu, tr("&Render…"), QKeySequence(Qt::Key_F12),
        tr("Ray-trace the active view from its camera"), &MainWindow::showRenderWindow);
    add(renderMenu, tr("&Compare Methods…"), QKeySequence(Qt::SHIFT | Qt::Key_F12),
        tr("Render with every method and evaluator and compare them with a reference"),
        &MainWindow::compareMethods);

    auto* help = menuBar()->addMenu(tr("&Help"));
    add(help, tr("&Controls"), QKeySequence::HelpContents, tr("Mouse and keyboard controls"),
        [this] {
            QMessageBox::information(
                this, tr("Controls"),
                tr("<b>Views</b><br>Top, front and right (orthographic) beside perspective; "
                   "the outlined one is active (F2-F5 pick one), Space maximises it and back<br>"
                   "Left click: select a control point or patch (Shift adds)<br>"
                   "Left drag on a point: move the selection in the view plane; hold X, Y or Z to "
                   "move along that axis, or drag a gizmo arrow; type a distance and Enter to move "
                   "exactly that far; Esc cancels<br>G: snap to the grid, P: snap to points and "
                   "corners<br>Left drag on empty space: rubber-band selection<br>Middle drag or "
                   "Alt+left drag: orbit (perspective), pan (orthographic)<br>Right drag or "
                   "Shift+middle drag: pan<br>Wheel: zoom towards the cursor<br>C: draw a curve "
                   "by clicking its control points, Enter makes it<br>Ctrl+T: transform by typed "
                   "values, Ctrl+D: duplicate, Ctrl+J: join with a neighbour<br>F: frame "
                   "selection, Home: frame all, F12: render the active view"));
        });
}

RenderWindow* MainWindow::renderWindow() {
    if (!m_renderWindow)
        m_renderWindow = new RenderWindow(m_editor, m_views, this);
    return m_renderWindow;
}

void MainWindow::showRenderWindow() {
    RenderWindow* w = renderWindow();
    w->show();
    w->raise();
    w->startRender();
}

void MainWindow::exportMesh() {
    const core::Bounds b = m_document->scene().bounds();
    ExportMeshDialog dialog(m_document->patch(m_document->currentPatch()) != nullptr,
                            b.empty() ? 1.0 : glm::length(b.extent()), this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    QString path = QFileDialog::getSaveFileName(
        this, tr("Export Mesh"), QSettings().value("files/lastExportDir").toString(),
        tr("Wavefront OBJ (*.obj);;Binary PLY (*.ply);;STL (*.stl);;OFF (*.off)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += ".obj";
    try {
        QApplication::setOverrideCursor(Qt::WaitCursor);
        const io::ExportReport r = io::exportMesh(
            m_document->scene(), dialog.options(m_document->patchIndex(m_document->currentPatch())),
            path.toStdString());
        QApplication::restoreOverrideCursor();
        QSettings().setValue("files/lastExportDir", QFileInfo(path).absolutePath());
        showMessage(tr("Exported %1: %2 triangles, deviation at most %3")
                        .arg(path)
                        .arg(r.triangles)
                        .arg(r.maxDeviation, 0, 'g', 3),
                    10000);
    } catch (const core::Error& e) {
        QApplication::restoreOverrideCursor();
        m_lastError = QString::fromStdString(e.what());
        QMessageBox::critical(this, tr("Cannot export mesh"), m_lastError);
    }
}

void MainWindow::compareMethods() {
    const Viewport* active = m_views->activeView();
    auto* dialog = new CompareDialog(m_document->snapshot(), active->camera(), active->width(),
                                     active->height(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
}

void MainWindow::showMessage(const QString& text, int timeout) {
    statusBar()->showMessage(text, timeout);
}

void MainWindow::updateTitle() {
    setWindowTitle(QStringLiteral("%1[*] — Patchwork").arg(m_document->displayName()));
    setWindowModified(m_document->isModified());
}

void MainWindow::newPatch() {
    NewPatchDialog dialog(this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    (void)m_editor->addPatch(dialog.surface(m_views->activeView()->camera().target),
                             QStringLiteral("Patch %1").arg(m_document->scene().patches.size() + 1));
}

void MainWindow::deleteSelection() {
    if (!m_document->currentPatch() && m_document->currentCurve())
        (void)m_editor->removeCurve(m_document->currentCurve());
    else
        (void)m_editor->removePatch(m_document->currentPatch());
}

bool MainWindow::openFile(const QString& path, bool quiet) {
    return m_files->openFile(path, quiet);
}

bool MainWindow::saveTo(const QString& path) {
    return m_files->saveTo(path);
}

QString MainWindow::lastError() const {
    return m_lastError.isEmpty() ? m_files->lastError() : m_lastError;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!m_files->maybeSave()) {
        event->ignore();
        return;
    }
    m_files->closing();
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    if (m_renderWindow)
        m_renderWindow->close();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile() && io::isSceneFile(url.toLocalFile().toStdString())) {
            event->acceptProposedAction();
            return;
        }
}

void MainWindow::dropEvent(QDropEvent* event) {
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile() && io::isSceneFile(url.toLocalFile().toStdString())) {
            if (m_files->maybeSave())
                m_files->openFile(url.toLocalFile());
            event->acceptProposedAction();
            return;
        }
}

} // namespace ui
