#pragma once
// Ray-traces the document from the active view's camera at the scene's render size (or the
// view's; RenderSizeBox): tiles fill in as
// they finish, with progress, timing and rays per second. "Live" re-renders on every edit.
// Shading: lighting, or analysis from the exact surface (curvature with a legend in real
// units, zebra, isophotes, normals; render/Analysis.h) on a worker thread, cancellable.
#include "patchwork/ui/windows/ImageView.h"
#include "patchwork/editor/Document.h"

#include "patchwork/render/Analysis.h"
#include "patchwork/render/ProgressiveRenderer.h"

#include <QImage>
#include <QThreadPool>
#include <QTimer>
#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace ui {

class ViewLayout;
class RenderSizeBox;

class RenderWindow : public QWidget {
    Q_OBJECT
public:
    RenderWindow(editor::Editor* editor, ViewLayout* views, QWidget* parent = nullptr);
    ~RenderWindow() override;

    void startRender();
    void stopRender();
    bool isRendering() const { return m_renderer.isRunning() || m_analysisRunning; }
    const QImage& image() const { return m_image; }
    const io::RgbImage& frame() const { return m_frame; }
    ImageView* imageView() const { return m_view; }
    render::RenderSettings settings() const;
    render::ProgressiveRenderer& renderer() { return m_renderer; }
    void setLive(bool live);
    QComboBox* methodBox() const { return m_method; }
    RenderSizeBox* sizeBox() const { return m_size; }
    QComboBox* shadingBox() const { return m_shading; }
    // The analysis settings chosen, or nullopt for lighting.
    std::optional<render::AnalysisSettings> analysis() const;
    double analysisRange() const { return m_analysisRange; } // the range the colours span

signals:
    void renderFinished();

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void onTile(quint64 generation, int pass, int x, int y, int w, int h);
    void updateStats();
    QString timeLeft(double elapsed) const;
    void saveImage();
    void startAnalysis(const render::RenderJob& job, const render::AnalysisSettings& analysis);
    void cancelAnalysis();
    void showAnalysis(quint64 generation, const render::AnalysisImage& image);
    void updateLegend();

    editor::Document* m_document;
    ViewLayout* m_views;
    RenderSizeBox* m_size;
    render::ProgressiveRenderer m_renderer;
    QImage m_image;        // the whole frame as shown (sRGB)
    io::RgbImage m_frame;  // the whole frame, linear: what Save Image writes (regions included)
    double m_fraction = 0; // of the render under way, for the estimate of the time left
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
    QComboBox* m_shading;
    QDoubleSpinBox* m_range;
    QSpinBox* m_stripes;
    QLabel* m_legend;
    QString m_lastSaveDir;

    // Analysis renders: one at a time on their own pool; a newer start cancels the older.
    QThreadPool m_analysisPool;
    std::shared_ptr<std::atomic<bool>> m_analysisCancel;
    std::shared_ptr<std::atomic<int>> m_analysisRows;
    quint64 m_analysisGeneration = 0;
    bool m_analysisRunning = false;
    int m_analysisHeight = 0;
    double m_analysisRange = 0;
    double m_analysisSeconds = 0;
    QTimer m_analysisProgress;
    io::RgbImage m_analysisImage; // what Save Image writes after an analysis render
};

} // namespace ui
