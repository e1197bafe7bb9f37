#pragma once
// The editor window: viewport in the centre, docks around it, menus, status bar, files.
#include <QMainWindow>

#include "ui/Recovery.h"

#include <QTimer>

#include <memory>

class QAction;
class QLabel;
class QMenu;

namespace ui {

class Document;
class Viewport;
class RenderWindow;
class SceneDock;
class ControlPointDock;
class KnotDock;
class PropertiesDock;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    Document* document() const { return m_document; }
    Viewport* viewport() const { return m_viewport; }
    RenderWindow* renderWindow();
    ControlPointDock* controlPointDock() const { return m_pointDock; }
    KnotDock* knotDock() const { return m_knotDock; }
    PropertiesDock* propertiesDock() const { return m_propertiesDock; }
    SceneDock* sceneDock() const { return m_sceneDock; }

    // Opens a file; on failure shows the error (a dialog unless quiet) and keeps what was open.
    bool openFile(const QString& path, bool quiet = false);
    bool saveTo(const QString& path);

    QString lastError() const { return m_lastError; }

    // Crash recovery: autosave every `interval` ms while there are unsaved changes; at start,
    // offer what a crashed session left (interactive unless `answer` says what to do).
    Recovery& recovery() { return *m_recovery; }
    void setAutosaveInterval(int milliseconds);
    bool autosave();
    enum class RecoveryAnswer { Ask, Restore, Discard };
    bool offerRecovery(RecoveryAnswer answer = RecoveryAnswer::Ask);

public slots:
    void newScene();
    void open();
    bool save();
    bool saveAs();
    void newPatch();
    void deleteSelection();
    void showRenderWindow();
    void exportMesh();
    void compareMethods();

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    bool maybeSave();
    void updateTitle();
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void showMessage(const QString& text, int timeout = 5000);

    Document* m_document;
    Viewport* m_viewport;
    RenderWindow* m_renderWindow = nullptr;
    SceneDock* m_sceneDock;
    ControlPointDock* m_pointDock;
    KnotDock* m_knotDock;
    PropertiesDock* m_propertiesDock;
    QMenu* m_recentMenu = nullptr;
    QLabel* m_hoverLabel;
    QLabel* m_selectionLabel;
    QString m_lastError;
    std::unique_ptr<Recovery> m_recovery;
    QTimer m_autosaveTimer;
};

} // namespace ui
