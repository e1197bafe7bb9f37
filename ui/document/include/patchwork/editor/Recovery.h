#pragma once
// Crash recovery: the editor writes unsaved changes to a recovery file every minute; a file
// left behind by a process that no longer runs is offered for restoring at the next start.
#include "patchwork/core/Error.h"

#include <QDateTime>
#include <QString>

#include <optional>
#include <vector>

namespace editor {

class Document;

struct RecoveryEntry {
    QString recoveryPath; // the s3d written by the autosave
    QString originalPath; // the document's own file ("" when it was never saved)
    QDateTime written;
};

class Recovery {
public:
    // Files of this process live under `folder` (default: the application's data location).
    explicit Recovery(QString folder = {});

    const QString& folder() const { return m_folder; }
    QString ownPath() const; // this process's recovery file

    // Writes the document atomically.
    core::Status write(const Document& document) const;
    void removeOwn() const;

    // Recovery files whose writer is gone (crashed or killed), newest first.
    std::vector<RecoveryEntry> orphans() const;
    static void discard(const RecoveryEntry& entry);

private:
    QString m_folder;
};

} // namespace editor
