#include "patchwork/editor/Recovery.h"

#include "patchwork/editor/Document.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/S3dWriter.h"
#include "patchwork/io/AtomicFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

#include <algorithm>
#include <cerrno>
#include <csignal>

namespace editor {

namespace {

// recovery-<pid>.s3d beside recovery-<pid>.path (the original file's path, one line).
QString baseName(qint64 pid) {
    return QStringLiteral("recovery-%1").arg(pid);
}

bool processRuns(qint64 pid) {
    return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

} // namespace

Recovery::Recovery(QString folder) : m_folder(std::move(folder)) {
    if (m_folder.isEmpty())
        m_folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/recovery";
}

QString Recovery::ownPath() const {
    return QDir(m_folder).filePath(baseName(QCoreApplication::applicationPid()) + ".s3d");
}

core::Status Recovery::write(const Document& document) const {
    if (!QDir().mkpath(m_folder))
        return core::Error::io("cannot create the folder", m_folder.toStdString());
    core::Scene scene = document.scene();
    scene.camera = document.viewCamera();
    const std::string text = core::writeS3d(scene);
    const QString s3d = ownPath();
    const QString info = s3d.chopped(4) + ".path";
    // The path first: a recovery file is only ever offered with its original's name.
    try {
        io::writeFileAtomically(info.toStdString(), document.filePath().toStdString());
        io::writeFileAtomically(s3d.toStdString(), text);
        return {};
    } catch (const core::Error& e) {
        return e;
    }
}

void Recovery::removeOwn() const {
    const QString s3d = ownPath();
    QFile::remove(s3d);
    QFile::remove(s3d.chopped(4) + ".path");
}

std::vector<RecoveryEntry> Recovery::orphans() const {
    std::vector<RecoveryEntry> found;
    const QDir dir(m_folder);
    for (const QFileInfo& f : dir.entryInfoList({"recovery-*.s3d"}, QDir::Files)) {
        bool ok = false;
        const qint64 pid = f.completeBaseName().mid(int(strlen("recovery-"))).toLongLong(&ok);
        if (!ok || pid == QCoreApplication::applicationPid() || processRuns(pid))
            continue;
        RecoveryEntry e;
        e.recoveryPath = f.absoluteFilePath();
        QFile info(dir.filePath(f.completeBaseName() + ".path"));
        if (info.open(QIODevice::ReadOnly))
            e.originalPath = QString::fromUtf8(info.readAll());
        e.written = f.lastModified();
        found.push_back(e);
    }
    std::sort(found.begin(), found.end(),
              [](const RecoveryEntry& a, const RecoveryEntry& b) { return a.written > b.written; });
    return found;
}

void Recovery::discard(const RecoveryEntry& entry) {
    QFile::remove(entry.recoveryPath);
    QFile::remove(entry.recoveryPath.chopped(4) + ".path");
}

} // namespace editor
