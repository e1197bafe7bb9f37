#pragma once
// The file lifecycle of the editor window: new, open (also recent and dropped files), save,
// save as, the question before unsaved changes are lost, autosave and crash recovery. Dialogs
// open on the given window; messages for the status bar come out as a signal.
#include "patchwork/editor/Recovery.h"

#include "patchwork/io/SceneFile.h"

#include <QObject>
#include <QTimer>

#include <memory>
#include <optional>

class QMenu;
class QWidget;

namespace editor {
class Document;
class Editor;
} // namespace editor

namespace ui {

class FileController : public QObject {
    Q_OBJECT
public:
    FileController(editor::Editor* editor, QWidget* window);
    ~FileController() override;

    // Opens a file; on failure shows the error (a dialog unless quiet) and keeps what was open.
    // STEP and IGES files are imported in a worker with a progress dialog and Cancel (the
    // window keeps responding) and become an untitled, unsaved scene.
    bool openFile(const QString& path, bool quiet = false);
    // File > Import: the file's patches (s3d, STEP or IGES) added to the scene as one undo step.
    bool importFile(const QString& path, bool quiet = false);
    void import();
    bool saveTo(const QString& path);
    // File > Export Scene: the patches as STEP, IGES or OBJ (by extension), written in a worker, in
    // the unit the scene was imported in (else millimetres); the document stays as it is.
    bool exportSceneTo(const QString& path, bool quiet = false);
    void exportScene();
    bool save();
    bool saveAs();
    void newScene();
    void open();
    // Asks whether to save unsaved changes; false when the user cancels.
    bool maybeSave();

    // The Open Recent menu, kept up to date.
    void setRecentMenu(QMenu* menu);

    // Crash recovery: autosave every `interval` ms while there are unsaved changes; at start,
    // offer what a crashed session left (interactive unless `answer` says what to do).
    editor::Recovery& recovery() { return *m_recovery; }
    void setAutosaveInterval(int milliseconds);
    bool autosave();
    enum class RecoveryAnswer { Ask, Restore, Discard };
    bool offerRecovery(RecoveryAnswer answer = RecoveryAnswer::Ask);
    void closing(); // a normal close: nothing is left to recover

    QString lastError() const { return m_lastError; }

signals:
    void message(const QString& text, int timeoutMs);
    void cadModelRead(); // a STEP or IGES file opened or imported: faces by the thousand

private:
    // Reads in a worker with progress and Cancel; nullopt when it failed or was cancelled.
    std::optional<io::LoadedScene> readInBackground(const QString& path, bool quiet);
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void fail(const QString& title, const QString& error, bool quiet);

    editor::Editor* m_editor;
    editor::Document* m_document;
    QWidget* m_window;
    QMenu* m_recentMenu = nullptr;
    QString m_lastError;
    QString m_lengthUnit; // of the CAD file the scene came from; empty: millimetres
    std::unique_ptr<editor::Recovery> m_recovery;
    QTimer m_autosaveTimer;
};

} // namespace ui
