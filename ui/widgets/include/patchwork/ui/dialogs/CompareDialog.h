#pragma once
// Render > Compare Methods: runs render::runComparison in the background (progress bar,
// cancel) and shows the table and thumbnails; the report stays in the chosen folder.
#include "patchwork/core/Scene.h"

#include <QDialog>

#include <atomic>
#include <memory>

class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QGridLayout;

namespace render {
struct ComparisonResult;
}

namespace ui {

class CompareDialog : public QDialog {
    Q_OBJECT
public:
    CompareDialog(std::shared_ptr<const core::Scene> scene, const core::Camera& camera, int width,
                  int height, QWidget* parent = nullptr);
    ~CompareDialog() override;

    void start(const QString& folder);
    bool isRunning() const { return m_running; }
    QTableWidget* table() const { return m_table; }

signals:
    void comparisonFinished(bool ok);

private:
    void showResult(const render::ComparisonResult& result, const QString& folder);

    std::shared_ptr<const core::Scene> m_scene;
    core::Camera m_camera;
    int m_width, m_height;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    bool m_running = false;
    QProgressBar* m_progress;
    QLabel* m_step;
    QTableWidget* m_table;
    QGridLayout* m_thumbnails;
    QPushButton* m_run;
    QPushButton* m_stop;
};

} // namespace ui
