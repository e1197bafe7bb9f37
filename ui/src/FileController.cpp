#include "patchwork/ui/FileController.h"

#include "patchwork/editor/Document.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

namespace ui {

namespace {
constexpr int kMaxRecentFiles = 8;
constexpr int kAutosaveIntervalMs = 60 * 1000;
constexpr int kLongMessageMs = 10000;
const char* kFileFilter = QT_TRANSLATE_NOOP("FileController", "s3d scenes (*.s3d);;All files (*)");
} // namespace

FileController::FileController(editor::Document* document, QWidget* window)
    : QObject(window), m_document(document), m_window(window),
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

bool FileController::openFile(const QString& path, bool quiet) {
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
                                                tr(kFileFilter));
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
