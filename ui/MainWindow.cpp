#include "MainWindow.h"

#include "ui/CompareDialog.h"
#include "ui/Docks.h"
#include "ui/Document.h"
#include "ui/ExportMeshDialog.h"
#include "ui/NewPatchDialog.h"
#include "ui/RenderWindow.h"
#include "ui/Viewport.h"
#include "ui/commands/SetSurfaceCommand.h"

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
#include <QUndoView>

#include <glm/geometric.hpp>

namespace ui {

namespace {
constexpr int kMaxRecentFiles = 8;
const char* kFileFilter = QT_TRANSLATE_NOOP("MainWindow", "s3d scenes (*.s3d);;All files (*)");
} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName("MainWindow");
    m_document = new Document(this);
    m_viewport = new Viewport(m_document, this);
    setCentralWidget(m_viewport);
    setAcceptDrops(true);

    m_sceneDock = new SceneDock(m_document, this);
    m_pointDock = new ControlPointDock(m_document, this);
    m_knotDock = new KnotDock(m_document, this);
    m_propertiesDock = new PropertiesDock(m_document, this);
    auto* history = new QDockWidget(tr("History"), this);
    history->setObjectName("HistoryDock");
    history->setWidget(new QUndoView(m_document->undoStack(), history));
    addDockWidget(Qt::LeftDockWidgetArea, m_sceneDock);
    addDockWidget(Qt::LeftDockWidgetArea, m_propertiesDock);
    addDockWidget(Qt::RightDockWidgetArea, m_pointDock);
    addDockWidget(Qt::RightDockWidgetArea, m_knotDock);
    addDockWidget(Qt::RightDockWidgetArea, history);
    tabifyDockWidget(m_pointDock, m_knotDock);
    tabifyDockWidget(m_knotDock, history);
    m_pointDock->raise();
    // Most of the window for the viewport; docks at useful widths.
    resizeDocks({m_sceneDock, m_pointDock}, {230, 330}, Qt::Horizontal);

    m_hoverLabel = new QLabel(this);
    m_selectionLabel = new QLabel(this);
    statusBar()->addWidget(m_hoverLabel, 1);
    statusBar()->addPermanentWidget(m_selectionLabel);
    connect(m_viewport, &Viewport::hoverInfo, m_hoverLabel, &QLabel::setText);
    connect(m_viewport, &Viewport::statusMessage, this,
            [this](const QString& t) { showMessage(t); });
    connect(m_document, &Document::editRefused, this, [this](const QString& reason) {
        m_lastError = reason;
        showMessage(reason, 8000);
    });
    auto updateSelection = [this] {
        const auto* p = m_document->patch(m_document->currentPatch());
        const size_t n = m_document->selectedPoints().size();
        m_selectionLabel->setText(p ? tr("%1 · %n point(s) selected", nullptr, int(n))
                                          .arg(QString::fromStdString(p->name))
                                    : tr("nothing selected"));
    };
    connect(m_document, &Document::selectionChanged, this, updateSelection);
    connect(m_document, &Document::structureChanged, this, updateSelection);
    connect(m_document, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_document, &Document::filePathChanged, this, &MainWindow::updateTitle);

    createActions();
    updateTitle();
    updateSelection();

    m_recovery = std::make_unique<Recovery>();
    m_autosaveTimer.setInterval(60 * 1000);
    connect(&m_autosaveTimer, &QTimer::timeout, this, &MainWindow::autosave);
    m_autosaveTimer.start();
    // Saved, new or reopened: nothing left to recover.
    connect(m_document, &Document::modifiedChanged, this, [this](bool modified) {
        if (!modified)
            m_recovery->removeOwn();
    });

    QSettings settings;
    resize(1280, 800);
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
}

MainWindow::~MainWindow() {
    // The document (a child) outlives our members; its last signals must not reach them.
    m_document->disconnect(this);
}

void MainWindow::createActions() {
    auto* file = menuBar()->addMenu(tr("&File"));
    auto add = [this](QMenu* menu, const QString& text, const QKeySequence& key, const QString& tip,
                      auto slot) {
        QAction* a = menu->addAction(text);
        a->setShortcut(key);
        a->setToolTip(tip);
        a->setStatusTip(tip);
        connect(a, &QAction::triggered, this, slot);
        return a;
    };
    add(file, tr("&New"), QKeySequence::New, tr("Start an empty scene"), &MainWindow::newScene);
    add(file, tr("&Open…"), QKeySequence::Open, tr("Open an s3d scene"), &MainWindow::open);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    rebuildRecentMenu();
    add(file, tr("&Save"), QKeySequence::Save, tr("Save the scene with the current view"),
        &MainWindow::save);
    add(file, tr("Save &As…"), QKeySequence::SaveAs, tr("Save the scene under a new name"),
        &MainWindow::saveAs);
    file->addSeparator();
    add(file, tr("&Export Mesh…"), QKeySequence(Qt::CTRL | Qt::Key_E),
        tr("Write the tessellated surfaces as OBJ, PLY, STL or OFF"), &MainWindow::exportMesh);
    file->addSeparator();
    add(file, tr("&Quit"), QKeySequence::Quit, tr("Close Patchwork"), &QWidget::close);

    auto* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setToolTip(tr("Undo the last edit"));
    QAction* redo = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence::Redo});
    redo->setToolTip(tr("Redo the edit undone last"));
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    add(edit, tr("&Delete Patch"), QKeySequence::Delete, tr("Delete the selected patch"),
        &MainWindow::deleteSelection);
    add(edit, tr("Select All Points"), QKeySequence::SelectAll,
        tr("Select every control point of the current patch"), [this] {
            const auto* p = m_document->patch(m_document->currentPatch());
            if (!p)
                return;
            std::vector<ControlPointRef> all;
            for (int j = 0; j < p->surface.count(core::ParamDir::V); ++j)
                for (int i = 0; i < p->surface.count(core::ParamDir::U); ++i)
                    all.push_back({p->id, i, j});
            m_document->setSelectedPoints(all);
        });

    auto* create = menuBar()->addMenu(tr("&Create"));
    add(create, tr("New &Patch…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N),
        tr("Add a flat patch at the view centre"), &MainWindow::newPatch);

    auto* view = menuBar()->addMenu(tr("&View"));
    add(view, tr("Frame &All"), QKeySequence(Qt::Key_Home), tr("Fit the whole scene in view"),
        [this] { m_viewport->frameAll(); });
    add(view, tr("&Frame Selection"), QKeySequence(Qt::Key_F),
        tr("Fit the selected points (or patch) in view"), [this] { m_viewport->frameSelection(); });
    view->addSeparator();
    auto toggle = [&](const QString& text, bool on, const QString& tip, auto apply) {
        QAction* a = view->addAction(text);
        a->setCheckable(true);
        a->setChecked(on);
        a->setToolTip(tip);
        a->setStatusTip(tip);
        connect(a, &QAction::toggled, this, apply);
        return a;
    };
    toggle(tr("Control &Net"), true, tr("Show control points and net lines"),
           [this](bool on) { m_viewport->setShowControlNet(on); });
    toggle(tr("&Grid and Axes"), true, tr("Show the ground grid and the axes"),
           [this](bool on) { m_viewport->setShowGrid(on); });
    toggle(tr("&Knot Isolines"), false, tr("Draw the surface curves at every knot"),
           [this](bool on) { m_viewport->setShowIsolines(on); });
    toggle(tr("&Bounding Boxes"), false,
           tr("Show the direct method's subdivision boxes, coloured by depth"),
           [this](bool on) { m_viewport->setShowBoxes(on); })
        ->setShortcut(QKeySequence(Qt::Key_B));
    toggle(tr("Tessellation &Wireframe"), false, tr("Show the display mesh's triangles"),
           [this](bool on) { m_viewport->setShowWireframe(on); })
        ->setShortcut(QKeySequence(Qt::Key_W));
    auto* quality = view->addMenu(tr("Display &Tessellation"));
    auto* group = new QActionGroup(this);
    for (int steps : {2, 4, 8, 16, 32}) {
        QAction* a = quality->addAction(tr("%1 steps per span").arg(steps));
        a->setCheckable(true);
        a->setChecked(steps == m_viewport->displayTessellation());
        group->addAction(a);
        connect(a, &QAction::triggered, this,
                [this, steps] { m_viewport->setDisplayTessellation(steps); });
    }
    view->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        view->addAction(dock->toggleViewAction());

    auto* renderMenu = menuBar()->addMenu(tr("&Render"));
    add(renderMenu, tr("&Render…"), QKeySequence(Qt::Key_F12),
        tr("Ray-trace the scene from the viewport's camera"), &MainWindow::showRenderWindow);
    add(renderMenu, tr("&Compare Methods…"), QKeySequence(Qt::SHIFT | Qt::Key_F12),
        tr("Render with every method and evaluator and compare them with a reference"),
        &MainWindow::compareMethods);

    auto* help = menuBar()->addMenu(tr("&Help"));
    add(help, tr("&Controls"), QKeySequence::HelpContents, tr("Mouse and keyboard controls"),
        [this] {
            QMessageBox::information(
                this, tr("Controls"),
                tr("<b>Viewport</b><br>Left click: select a control point or patch (Shift adds)<br>"
                   "Left drag on a point: move the selection in the view plane; hold X, Y or Z to "
                   "move along that axis; Esc cancels<br>Left drag on empty space: rubber-band "
                   "selection<br>Middle drag or Alt+left drag: orbit<br>Right drag or Shift+middle "
                   "drag: pan<br>Wheel: zoom towards the cursor<br>F: frame selection, Home: frame "
                   "all, F12: render"));
        });
}

RenderWindow* MainWindow::renderWindow() {
    if (!m_renderWindow)
        m_renderWindow = new RenderWindow(m_document, m_viewport, this);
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
        const render::ExportReport r = render::exportMesh(
            m_document->scene(), dialog.options(m_document->patchIndex(m_document->currentPatch())),
            path.toStdString());
        QApplication::restoreOverrideCursor();
        QSettings().setValue("files/lastExportDir", QFileInfo(path).absolutePath());
        showMessage(tr("Exported %1: %2 triangles, largest measured deviation %3")
                        .arg(path)
                        .arg(r.triangles)
                        .arg(r.maxDeviation, 0, 'g', 3),
                    10000);
    } catch (const render::ExportError& e) {
        QApplication::restoreOverrideCursor();
        m_lastError = QString::fromStdString(e.what());
        QMessageBox::critical(this, tr("Cannot export mesh"), m_lastError);
    }
}

void MainWindow::compareMethods() {
    auto* dialog = new CompareDialog(m_document->snapshot(), m_document->viewCamera(),
                                     m_viewport->width(), m_viewport->height(), this);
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

bool MainWindow::maybeSave() {
    if (!m_document->isModified())
        return true;
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved changes"),
        tr("%1 has unsaved changes. Save them?").arg(m_document->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::newScene() {
    if (maybeSave())
        m_document->reset(core::Scene{});
}

void MainWindow::open() {
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open Scene"), QSettings().value("files/lastDir").toString(), tr(kFileFilter));
    if (!path.isEmpty())
        openFile(path);
}

bool MainWindow::openFile(const QString& path, bool quiet) {
    QString error;
    if (!m_document->load(path, &error)) {
        m_lastError = error;
        if (!quiet)
            QMessageBox::critical(this, tr("Cannot open scene"), error);
        showMessage(error, 10000);
        return false;
    }
    QSettings().setValue("files/lastDir", QFileInfo(path).absolutePath());
    addRecentFile(path);
    const QStringList warnings = m_document->loadWarnings();
    if (!warnings.isEmpty())
        showMessage(warnings.join("; "), 10000);
    else
        showMessage(tr("Opened %1").arg(path));
    return true;
}

bool MainWindow::saveTo(const QString& path) {
    QString error;
    if (!m_document->save(path, &error)) {
        m_lastError = error;
        QMessageBox::critical(this, tr("Cannot save scene"), error);
        return false;
    }
    addRecentFile(path);
    showMessage(tr("Saved %1").arg(path));
    return true;
}

bool MainWindow::save() {
    if (m_document->filePath().isEmpty())
        return saveAs();
    return saveTo(m_document->filePath());
}

bool MainWindow::saveAs() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save Scene As"),
                                                m_document->filePath().isEmpty()
                                                    ? QSettings().value("files/lastDir").toString()
                                                    : m_document->filePath(),
                                                tr(kFileFilter));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += ".s3d";
    return saveTo(path);
}

void MainWindow::addRecentFile(const QString& path) {
    QSettings settings;
    QStringList files = settings.value("files/recent").toStringList();
    files.removeAll(QFileInfo(path).absoluteFilePath());
    files.prepend(QFileInfo(path).absoluteFilePath());
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    settings.setValue("files/recent", files);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    m_recentMenu->clear();
    const QStringList files = QSettings().value("files/recent").toStringList();
    for (const QString& f : files) {
        QAction* a = m_recentMenu->addAction(QFileInfo(f).fileName());
        a->setToolTip(f);
        a->setStatusTip(f);
        connect(a, &QAction::triggered, this, [this, f] {
            if (maybeSave())
                openFile(f);
        });
    }
    m_recentMenu->setEnabled(!files.isEmpty());
}

void MainWindow::newPatch() {
    NewPatchDialog dialog(this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    core::PatchObject patch;
    patch.surface = dialog.surface(m_document->viewCamera().target);
    patch.name =
        QStringLiteral("Patch %1").arg(m_document->scene().patches.size() + 1).toStdString();
    m_document->undoStack()->push(
        new AddPatchCommand(m_document, int(m_document->scene().patches.size()), patch,
                            tr("New %1").arg(QString::fromStdString(patch.name))));
}

void MainWindow::deleteSelection() {
    if (!m_document->patch(m_document->currentPatch())) {
        m_document->refuse(tr("Nothing to delete: select a patch first"));
        return;
    }
    m_document->undoStack()->push(new RemovePatchCommand(m_document, m_document->currentPatch()));
}

void MainWindow::setAutosaveInterval(int milliseconds) {
    m_autosaveTimer.start(milliseconds);
}

bool MainWindow::autosave() {
    if (!m_document->isModified())
        return false;
    QString error;
    if (!m_recovery->write(*m_document, &error)) {
        showMessage(tr("Autosave failed: %1").arg(error), 10000);
        return false;
    }
    return true;
}

bool MainWindow::offerRecovery(RecoveryAnswer answer) {
    const std::vector<RecoveryEntry> found = m_recovery->orphans();
    if (found.empty())
        return false;
    const RecoveryEntry& latest = found.front();
    if (answer == RecoveryAnswer::Ask) {
        const QString name = latest.originalPath.isEmpty()
                                 ? tr("an untitled scene")
                                 : QFileInfo(latest.originalPath).fileName();
        const auto reply = QMessageBox::question(
            this, tr("Recover unsaved changes"),
            tr("Patchwork did not close normally. Restore the unsaved changes to %1 from %2?")
                .arg(name, QLocale().toString(latest.written, QLocale::ShortFormat)),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
        answer = reply == QMessageBox::Yes ? RecoveryAnswer::Restore : RecoveryAnswer::Discard;
    }
    bool restored = false;
    if (answer == RecoveryAnswer::Restore) {
        QString error;
        restored = m_document->restore(latest.recoveryPath, latest.originalPath, &error);
        if (!restored) {
            m_lastError = error;
            showMessage(error, 10000);
        } else {
            showMessage(tr("Restored unsaved changes; save to keep them"), 10000);
            autosave(); // now this process's own recovery file holds them
        }
    }
    for (const RecoveryEntry& e : found)
        if (answer == RecoveryAnswer::Discard || restored)
            Recovery::discard(e);
    return restored;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    m_recovery->removeOwn(); // a normal close: nothing to recover
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    if (m_renderWindow)
        m_renderWindow->close();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile() && url.toLocalFile().endsWith(".s3d", Qt::CaseInsensitive)) {
            event->acceptProposedAction();
            return;
        }
}

void MainWindow::dropEvent(QDropEvent* event) {
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile() && url.toLocalFile().endsWith(".s3d", Qt::CaseInsensitive)) {
            if (maybeSave())
                openFile(url.toLocalFile());
            event->acceptProposedAction();
            return;
        }
}

} // namespace ui
