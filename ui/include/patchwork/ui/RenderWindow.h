#pragma once
// Ray-traces the document from the active view's camera at its size: tiles fill in as
// they finish, with progress, timing and rays per second. "Live" re-renders on every edit.
#include "patchwork/editor/Document.h"

#include "patchwork/render/ProgressiveRenderer.h"

#include <QImage>
#include <QTimer>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace ui {

class ViewLayout;

class ImageView : public QWidget {
    Q_OBJECT
public:
    using QWidget::QWidget;
    void setImage(const QImage& image);
    QSize sizeHint() const override { return m_image.isNull() ? QSize(640, 480) : m_image.size(); }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QImage m_image;
};

class RenderWindow : public QWidget {
    Q_OBJECT
public:
    RenderWindow(editor::Document* document, ViewLayout* views, QWidget* parent = nullptr);

    void startRender();
    void stopRender();
    bool isRendering() const { return m_renderer.isRunning(); }
    const QImage& image() const { return m_image; }
    render::RenderSettings settings() const;
    render::ProgressiveRenderer& renderer() { return m_renderer; }
    void setLive(bool live);
    QComboBox* methodBox() const { return m_method; }

signals:
    void renderFinished();

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void onTile(quint64 generation, int pass, int x, int y, int w, int h);
    void updateStats();
    void saveImage();

    editor::Document* m_document;
    ViewLayout* m_views;
    render::ProgressiveRenderer m_renderer;
    QImage m_image;
    QTimer m_liveTimer;    // coalesces edits into one restart
    QTimer m_displayTimer; // throttles repaints while tiles stream in
    ImageView* m_view;
    QComboBox* m_method;
    QComboBox* m_evaluator;
    QSpinBox* m_spp;
    QSpinBox* m_threads;
    QSpinBox* m_tess;
    QDoubleSpinBox* m_flatness;
    QSpinBox* m_depth;
    QCheckBox* m_live;
    QPushButton* m_renderButton;
    QPushButton* m_stopButton;
    QPushButton* m_saveButton;
    QProgressBar* m_progress;
    QLabel* m_stats;
    QString m_lastSaveDir;
};

} // namespace ui
