#include "patchwork/ui/FileController.h"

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
    "FileController", "Scenes and CAD files (*.s3d *.step *.stp *.iges *.igs);;s3d scenes (*.s3d);;"
                      "STEP (*.step *.stp);;IGES (*.iges *.igs);;All files (*)");
const char* kSaveFilter = QT_TRANSLATE_NOOP("FileController", "s3d scenes (*.s3d)");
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
    if (maybeSave())
        m_document->reset(core::Scene{});
}

void FileController::open() {
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(
        m_window, tr("Open Scene"), QSettings().value("files/lastDir").toString(), tr(kFileFilter));
    if (!path.isEmpty())
        openFile(path);
}

std::optional<io::LoadedScene> FileController::readInBackground(const QString& path, bool quiet) {
    std::atomic<bool> cancel{false};
    std::atomic<int> permille{0};
    struct Outcome {
        std::optional<io::LoadedScene> scene;
        std::optional<core::Error> error;
    };
    QFutureWatcher<Outcome> watcher;
    QEventLoop wait;
    connect(&watcher, &QFutureWatcher<Outcome>::finished, &wait, &QEventLoop::quit);
    const std::string file = path.toStdString();
    watcher.setFuture(QtConcurrent::run([file, &cancel, &permille]() {
        Outcome out;
        try {
            out.scene = io::readSceneFile(
                file, [&](double f) { permille = int(f * 1000); }, &cancel);
        } catch (const core::Error& e) {
            out.error = e;
        }
        return out;
    }));
    std::unique_ptr<QProgressDialog> progress;
    if (!quiet) {
        progress = std::make_unique<QProgressDialog>(
            tr("Reading %1...").arg(QFileInfo(path).fileName()), tr("Cancel"), 0, 1000, m_window);
        progress->setWindowModality(Qt::WindowModal);
        progress->setMinimumDuration(400);
        connect(progress.get(), &QProgressDialog::canceled, this, [&cancel] { cancel = true; });
    }
    QTimer poll;
    connect(&poll, &QTimer::timeout, this, [&] {
        if (progress)
            progress->setValue(permille);
    });
    poll.start(50);
    wait.exec(); // the window keeps handling events (and Cancel) while the worker reads
    poll.stop();
    progress.reset();
    Outcome out = watcher.result();
    if (out.error) {
        if (out.error->kind() == core::ErrorKind::Cancelled)
            emit message(tr("Reading %1 cancelled: nothing changed").arg(path), 5000);
        else
            fail(tr("Cannot read"), QString::fromStdString(out.error->what()), quiet);
        return std::nullopt;
    }
    return std::move(out.scene);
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
    const size_t count = loaded->scene.patches.size();
    if (!m_editor->importPatches(std::move(loaded->scene.patches), QFileInfo(path).fileName()))
        return false;
    QSettings().setValue("files/lastDir", QFileInfo(path).absolutePath());
    emit message(tr("Imported %1 patch(es) from %2%3")
                     .arg(count)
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
        const size_t patches = loaded->scene.patches.size(), faces = loaded->sourceFaces;
        const QString unit = QString::fromStdString(loaded->lengthUnit);
        m_document->adoptImported(std::move(loaded->scene), warnings);
        QSettings().setValue("files/lastDir", QFileInfo(path).absolutePath());
        addRecentFile(path);
        emit message(tr("Opened %1: %2 of %3 faces as patches, lengths in %4%5")
                         .arg(path)
                         .arg(patches)
                         .arg(faces)
                         .arg(unit)
                         .arg(warnings.isEmpty() ? QString() : "; " + warnings.join("; ")),
                     kLongMessageMs);
        return true;
    }
    if (const core::Status loaded = m_document->load(path); !loaded) {
        fail(tr("Cannot open scene"), QString::fromStdString(loaded.error().what()), quiet);
        return false;
    }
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
             tr("%1: Patchwork saves scenes as s3d; STEP and IGES export are not there yet")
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
