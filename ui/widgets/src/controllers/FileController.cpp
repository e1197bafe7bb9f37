#include "patchwork/ui/controllers/FileController.h"

#include "patchwork/editor/Document.h"
#include "patchwork/editor/Editor.h"
#include "patchwork/io/SceneFile.h"

#include <QAction>
#include <QEventLoop>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QtConcurrent/QtConcurrentRun>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

#include <atomic>
#include <optional>

namespace ui {

namespace {
constexpr int kMaxRecentFiles = 8;
constexpr int kAutosaveIntervalMs = 60 * 1000;
constexpr int kLongMessageMs = 10000;
const char* kFileFilter = QT_TRANSLATE_NOOP(
    "FileController", "Scenes and CAD files (*.s3d *.step *.stp *.iges *.igs *.obj);;s3d scenes (*.s3d);;"
                      "STEP (*.step *.stp);;IGES (*.iges *.igs);;OBJ free-form (*.obj);;All files (*)");
const char* kSaveFilter = QT_TRANSLATE_NOOP("FileController", "s3d scenes (*.s3d)");
const char* kExportFilter =
    QT_TRANSLATE_NOOP("FileController", "STEP (*.step *.stp);;IGES (*.iges *.igs);;OBJ free-form (*.obj)");
} // namespace

FileController::FileController(editor::Editor* editor, QWidget* window)
    : QObject(window), m_editor(editor), m_document(editor->document()), m_window(window),
      m_recovery(std::make_unique<editor::Recovery>()) {
    m_autosaveTimer.setInterval(kAutosaveIntervalMs);
    connect(&m_autosaveTimer, &QTimer::timeout, this, &FileController::autosave);
    m_autosaveTimer.start();
    // Saved, new or reopened: nothing left to recover.
    connect(m_document, &editor::Document::modifiedChanged, this, [this](bool modified) {
        if (!modified)
            m_recovery->removeOwn();
    });
}

FileController::~FileController() = default;

void FileController::fail(const QString& title, const QString& error, bool quiet) {
    m_lastError = error;
    if (!quiet)
        QMessageBox::critical(m_window, title, error);
    emit message(error, kLongMessageMs);
}

bool FileController::maybeSave() {
    if (!m_document->isModified())
        return true;
    const auto answer = QMessageBox::warning(
        m_window, tr("Unsaved changes"),
        tr("%1 has unsaved changes. Save them?").arg(m_document->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void FileController::newScene() {
    if (maybeSave()) {
        m_document->reset(core::Scene{});
        m_lengthUnit.clear();
    }
}

void FileController::open() {
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(
        m_window, tr("Open Scene"), QSettings().value("files/lastDir").toString(), tr(kFileFilter));
    if (!path.isEmpty())
        openFile(path);
}

namespace {

// Runs `work(permille, cancel)` in a worker while the window keeps handling events (and
// Cancel); a progress dialog appears after 400 ms unless quiet. Errors come back, not thrown.
template <class Result, class Work>
std::pair<std::optional<Result>, std::optional<core::Error>>
runInWorker(QWidget* window, const QString& label, bool cancellable, bool quiet, Work work) {
    std::atomic<bool> cancel{false};
    std::atomic<int> permille{0};
    struct Outcome {
        std::optional<Result> result;
        std::optional<core::Error> error;
    };
    QFutureWatcher<Outcome> watcher;
    QEventLoop wait;
    QObject::connect(&watcher, &QFutureWatcher<Outcome>::finished, &wait, &QEventLoop::quit);
    watcher.setFuture(QtConcurrent::run([&work, &cancel, &permille]() {
        Outcome out;
        try {
            out.result = work(permille, cancel);
        } catch (const core::Error& e) {
            out.error = e;
        }
        return out;
    }));
    std::unique_ptr<QProgressDialog> progress;
    if (!quiet) {
        progress = std::make_unique<QProgressDialog>(
            label, cancellable ? FileController::tr("Cancel") : QString(), 0,
            cancellable ? 1000 : 0, window); // without Cancel: a busy indicator
        progress->setWindowModality(Qt::WindowModal);
        progress->setMinimumDuration(400);
        QObject::connect(progress.get(), &QProgressDialog::canceled, [&cancel] { cancel = true; });
    }
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, [&] {
        if (progress && cancellable)
            progress->setValue(permille);
    });
    poll.start(50);
    wait.exec();
    poll.stop();
    progress.reset();
    Outcome out = watcher.result();
    return {std::move(out.result), std::move(out.error)};
}

} // namespace

std::optional<io::LoadedScene> FileController::readInBackground(const QString& path, bool quiet) {
    const std::string file = path.toStdString();
    auto [scene, error] = runInWorker<io::LoadedScene>(
        m_window, tr("Reading %1...").arg(QFileInfo(path).fileName()), true, quiet,
        [file](std::atomic<int>& permille, std::atomic<bool>& cancel) {
            return io::readSceneFile(
                file, [&](double f) { permille = int(f * 1000); }, &cancel);
        });
    if (error) {
        if (error->kind() == core::ErrorKind::Cancelled)
            emit message(tr("Reading %1 cancelled: nothing changed").arg(path), 5000);
        else
            fail(tr("Cannot read"), QString::fromStdString(error->what()), quiet);
        return std::nullopt;
    }
    return std::move(scene);
}

bool FileController::exportSceneTo(const QString& path, bool quiet) {
    const std::string file = path.toStdString();
    if (!io::isImportedFormat(file)) {
        fail(tr("Cannot export scene"),
             tr("%1: export writes STEP (.step, .stp), IGES (.iges, .igs) or OBJ (.obj)").arg(path),
             quiet);
        return false;
    }
    io::SceneWriteOptions options;
    options.lengthUnit = m_lengthUnit.toStdString();
    const core::Scene scene = m_document->scene(); // a snapshot: editing may go on
    auto [written, error] = runInWorker<io::WrittenScene>(
        m_window, tr("Exporting %1...").arg(QFileInfo(path).fileName()), false, quiet,
        [&scene, file, options](std::atomic<int>&, std::atomic<bool>&) {
            return io::writeSceneFile(scene, file, options);
        });
    if (error) {
        fail(tr("Cannot export scene"), QString::fromStdString(error->what()), quiet);
        return false;
    }
    QSettings().setValue("files/lastSceneExportDir", QFileInfo(path).absolutePath());
    QStringList warnings;
    for (const std::string& w : written->warnings)
        warnings << QString::fromStdString(w);
    emit message(tr("Exported %1: %2%3")
                     .arg(path, QString::fromStdString(written->summary))
                     .arg(warnings.isEmpty() ? QString() : "; " + warnings.join("; ")),
                 kLongMessageMs);
    return true;
}

void FileController::exportScene() {
    QString path = QFileDialog::getSaveFileName(
        m_window, tr("Export Scene"), QSettings().value("files/lastSceneExportDir").toString(),
        tr(kExportFilter));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += ".step";
    exportSceneTo(path);
}

namespace {
QStringList qWarnings(const std::vector<std::string>& warnings) {
    QStringList out;
    for (const std::string& w : warnings)
        out << QString::fromStdString(w);
    return out;
}
} // namespace

bool FileController::importFile(const QString& path, bool quiet) {
    std::optional<io::LoadedScene> loaded = readInBackground(path, quiet);
    if (!loaded)
        return false;
    const QStringList warnings = qWarnings(loaded->warnings);
    const size_t patches = loaded->scene.patches.size(), meshes = loaded->scene.meshes.size();
    if (!m_editor->importObjects(std::move(loaded->scene.patches), std::move(loaded->scene.meshes),
                                 QFileInfo(path).fileName()))
        return false;
    QSettings().setValue("files/lastDir", QFileInfo(path).absolutePath());
    if (loaded->cad)
        emit cadModelRead();
    emit message(tr("Imported %1 patch(es) and %2 mesh(es) from %3%4")
                     .arg(patches)
                     .arg(meshes)
                     .arg(path)
                     .arg(warnings.isEmpty() ? QString() : "; " + warnings.join("; ")),
                 kLongMessageMs);
    return true;
}

void FileController::import() {
    const QString path = QFileDialog::getOpenFileName(m_window, tr("Import into the Scene"),
                                                      QSettings().value("files/lastDir").toString(),
                                                      tr(kFileFilter));
    if (!path.isEmpty())
        importFile(path);
}

bool FileController::openFile(const QString& path, bool quiet) {
    if (io::isImportedFormat(path.toStdString())) { // a new untitled scene, saved as s3d
        std::optional<io::LoadedScene> loaded = readInBackground(path, quiet);
        if (!loaded)
            return false;
        const QStringList warnings = qWarnings(loaded->warnings);
        const size_t patches = loaded->scene.patches.size(), faces = loaded->sourceFaces,
                     meshes = loaded->scene.meshes.size();
        const QString unit = QString::fromStdString(loaded->lengthUnit);
        m_document->adoptImported(std::move(loaded->scene), warnings);
        m_lengthUnit = unit; // exports write in the unit the model came in
        if (loaded->cad)
            emit cadModelRead();
        QSettings().setValue("files/lastDir", QFileInfo(path).absolutePath());
        addRecentFile(path);
        const QString what =
            !loaded->cad // OBJ: no faces to count, no unit
                ? tr("%1 patches, %2 meshes").arg(patches).arg(meshes)
                : tr("%1 faces: %2 exact patches (%3 healed), %4 meshes, %5 lost; lengths in %6")
                      .arg(faces)
                      .arg(loaded->cad->patches)
                      .arg(loaded->cad->healed)
                      .arg(loaded->cad->meshFallbacks)
                      .arg(loaded->cad->lost)
                      .arg(unit);
        emit message(tr("Opened %1: %2%3")
                         .arg(path, what)
                         .arg(warnings.isEmpty() ? QString() : "; " + warnings.join("; ")),
                     kLongMessageMs);
        return true;
    }
    if (const core::Status loaded = m_document->load(path); !loaded) {
        fail(tr("Cannot open scene"), QString::fromStdString(loaded.error().what()), quiet);
        return false;
    }
    m_lengthUnit.clear();
    QSettings().setValue("files/lastDir", QFileInfo(path).absolutePath());
    addRecentFile(path);
    const QStringList warnings = m_document->loadWarnings();
    if (!warnings.isEmpty())
        emit message(warnings.join("; "), kLongMessageMs);
    else
        emit message(tr("Opened %1").arg(path), 5000);
    return true;
}

bool FileController::saveTo(const QString& path) {
    if (io::isImportedFormat(path.toStdString())) {
        fail(tr("Cannot save scene"),
             tr("%1: Patchwork saves scenes as s3d; File > Export Scene writes STEP and IGES")
                 .arg(path),
             false);
        return false;
    }
    if (const core::Status saved = m_document->save(path); !saved) {
        fail(tr("Cannot save scene"), QString::fromStdString(saved.error().what()), false);
        return false;
    }
    addRecentFile(path);
    emit message(tr("Saved %1").arg(path), 5000);
    return true;
}

bool FileController::save() {
    if (m_document->filePath().isEmpty())
        return saveAs();
    return saveTo(m_document->filePath());
}

bool FileController::saveAs() {
    QString path = QFileDialog::getSaveFileName(m_window, tr("Save Scene As"),
                                                m_document->filePath().isEmpty()
                                                    ? QSettings().value("files/lastDir").toString()
                                                    : m_document->filePath(),
                                                tr(kSaveFilter));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += ".s3d";
    return saveTo(path);
}

void FileController::setRecentMenu(QMenu* menu) {
    m_recentMenu = menu;
    rebuildRecentMenu();
}

void FileController::addRecentFile(const QString& path) {
    QSettings settings;
    QStringList files = settings.value("files/recent").toStringList();
    files.removeAll(QFileInfo(path).absoluteFilePath());
    files.prepend(QFileInfo(path).absoluteFilePath());
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    settings.setValue("files/recent", files);
    rebuildRecentMenu();
}

void FileController::rebuildRecentMenu() {
    if (!m_recentMenu)
        return;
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

void FileController::setAutosaveInterval(int milliseconds) {
    m_autosaveTimer.start(milliseconds);
}

bool FileController::autosave() {
    if (!m_document->isModified())
        return false;
    if (const core::Status written = m_recovery->write(*m_document); !written) {
        emit message(tr("Autosave failed: %1").arg(QString::fromStdString(written.error().what())),
                     kLongMessageMs);
        return false;
    }
    return true;
}

bool FileController::offerRecovery(RecoveryAnswer answer) {
    const std::vector<editor::RecoveryEntry> found = m_recovery->orphans();
    if (found.empty())
        return false;
    const editor::RecoveryEntry& latest = found.front();
    if (answer == RecoveryAnswer::Ask) {
        const QString name = latest.originalPath.isEmpty()
                                 ? tr("an untitled scene")
                                 : QFileInfo(latest.originalPath).fileName();
        const auto reply = QMessageBox::question(
            m_window, tr("Recover unsaved changes"),
            tr("Patchwork did not close normally. Restore the unsaved changes to %1 from %2?")
                .arg(name, QLocale().toString(latest.written, QLocale::ShortFormat)),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
        answer = reply == QMessageBox::Yes ? RecoveryAnswer::Restore : RecoveryAnswer::Discard;
    }
    bool restored = false;
    if (answer == RecoveryAnswer::Restore) {
        const core::Status status = m_document->restore(latest.recoveryPath, latest.originalPath);
        restored = status.ok();
        if (!restored) {
            fail(tr("Cannot restore"), QString::fromStdString(status.error().what()), true);
        } else {
            emit message(tr("Restored unsaved changes; save to keep them"), kLongMessageMs);
            autosave(); // now this process's own recovery file holds them
        }
    }
    for (const editor::RecoveryEntry& e : found)
        if (answer == RecoveryAnswer::Discard || restored)
            editor::Recovery::discard(e);
    return restored;
}

void FileController::closing() {
    m_recovery->removeOwn();
}

} // namespace ui
