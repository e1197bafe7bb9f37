#pragma once
// The editor window: four views in the centre, docks around it, menus, status bar, files.
#include "patchwork/ui/controllers/FileController.h"

#include <QMainWindow>

class QAction;
class QLabel;
class QMenu;

namespace editor {
class Document;
class Editor;
} // namespace editor

namespace ui {

class Viewport;
class ViewLayout;
class ModelingController;
class RenderWindow;
class SceneDock;
class ControlPointDock;
class KnotDock;
class TrimDock;
class PropertiesDock;
class AnalysisDock;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    editor::Document* document() const { return m_document; }
    editor::Editor* editor() const { return m_editor; }
    FileController* files() const { return m_files; }
    ModelingController* modeling() const { return m_modeling; }
    // The perspective view (the document's camera); views() holds all four.
    Viewport* viewport() const;
    ViewLayout* views() const { return m_views; }
    RenderWindow* renderWindow();
    ControlPointDock* controlPointDock() const { return m_pointDock; }
    KnotDock* knotDock() const { return m_knotDock; }
    TrimDock* trimDock() const { return m_trimDock; }
    PropertiesDock* propertiesDock() const { return m_propertiesDock; }
    SceneDock* sceneDock() const { return m_sceneDock; }
    AnalysisDock* analysisDock() const { return m_analysisDock; }

    // Opens a file; on failure shows the error (a dialog unless quiet) and keeps what was open.
    bool openFile(const QString& path, bool quiet = false);
    bool saveTo(const QString& path);

    // The last error shown (a refused edit, a file that could not be opened or saved).
    QString lastError() const;

    using RecoveryAnswer = FileController::RecoveryAnswer;
    bool offerRecovery(RecoveryAnswer answer = RecoveryAnswer::Ask) {
        return m_files->offerRecovery(answer);
    }

public slots:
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
    void createViewMenu(); // MainWindowViewMenu.cpp
    void updateTitle();
    void showMessage(const QString& text, int timeout = 5000);

    editor::Document* m_document;
    ViewLayout* m_views;
    QAction* m_orthographicAction = nullptr;
    RenderWindow* m_renderWindow = nullptr;
    SceneDock* m_sceneDock;
    ControlPointDock* m_pointDock;
    KnotDock* m_knotDock;
    TrimDock* m_trimDock;
    PropertiesDock* m_propertiesDock;
    AnalysisDock* m_analysisDock;
    editor::Editor* m_editor;
    FileController* m_files;
    ModelingController* m_modeling;
    QLabel* m_hoverLabel;
    QLabel* m_selectionLabel;
    QString m_lastError; // refusals; file errors are the controller's
};

} // namespace ui
