#include "patchwork/ui/windows/RenderWindow.h"

#include "patchwork/ui/views/ViewLayout.h"
#include "patchwork/ui/windows/RenderSizeBox.h"

#include "patchwork/editor/Editor.h"
#include "patchwork/ui/views/Viewport.h"

#include "patchwork/io/ImageFile.h"
#include "patchwork/core/Lighting.h"

#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

#include <cmath>

namespace ui {

RenderWindow::RenderWindow(editor::Editor* editor, ViewLayout* views, QWidget* parent)
    : QWidget(parent, Qt::Window), m_document(editor->document()), m_views(views) {
    const render::RenderSettings defaults; // every default comes from render::RenderSettings
    setWindowTitle(tr("Render — Patchwork"));
    auto* layout = new QHBoxLayout(this);
    m_view = new ImageView(this);
    m_view->setMinimumSize(320, 240);
    layout->addWidget(m_view, 1);

    auto* side = new QVBoxLayout;
    auto* form = new QFormLayout;
    m_method = new QComboBox(this);
    m_method->addItem(tr("Direct (Newton)"), int(render::Method::Direct));
    m_method->addItem(tr("Tessellated"), int(render::Method::Tessellated));
    m_method->setToolTip(tr("Direct ray/surface intersection, or triangles from tessellation"));
    m_evaluator = new QComboBox(this);
    m_evaluator->addItem(tr("de Boor"), int(core::EvaluatorKind::DeBoor));
    m_evaluator->addItem(tr("Basis functions"), int(core::EvaluatorKind::Basis));
    m_evaluator->setToolTip(tr("Surface evaluator used for intersection and tessellation"));
    m_spp = new QSpinBox(this);
    m_spp->setRange(1, render::kMaxSamplesPerPixel);
    m_spp->setValue(defaults.samplesPerPixel);
    m_spp->setToolTip(tr("Samples per pixel (stratified)"));
    m_threads = new QSpinBox(this);
    m_threads->setRange(1, render::kMaxThreads);
    m_threads->setValue(std::max(1, QThread::idealThreadCount()));
    m_threads->setToolTip(tr("Worker threads"));
    m_tess = new QSpinBox(this);
    m_tess->setRange(1, render::kMaxTessellationLevel);
    m_tess->setValue(defaults.geometry.tessellationLevel);
    m_tess->setToolTip(tr("Tessellation steps per knot span (tessellated method)"));
    m_flatness = new QDoubleSpinBox(this);
    m_flatness->setRange(-1, 0.9999);
    m_flatness->setDecimals(3);
    m_flatness->setSingleStep(0.05);
    m_flatness->setValue(defaults.geometry.subdivision.flatness);
    m_flatness->setObjectName("flatness");
    m_flatness->setToolTip(tr("Subdivide a patch piece while its corner normals' dot product is "
                              "at or below this"));
    m_depth = new QSpinBox(this);
    m_depth->setRange(1, render::kMaxSubdivisionDepth);
    m_depth->setValue(defaults.geometry.subdivision.maxDepth);
    m_depth->setObjectName("depth");
    m_depth->setToolTip(tr("Subdivision depth bound (direct method)"));
    m_size = new RenderSizeBox(editor, this);
    form->addRow(tr("Size"), m_size);
    form->addRow(tr("Method"), m_method);
    form->addRow(tr("Evaluator"), m_evaluator);
    form->addRow(tr("Samples"), m_spp);
    form->addRow(tr("Threads"), m_threads);
    form->addRow(tr("Tessellation"), m_tess);
    form->addRow(tr("Flatness"), m_flatness);
    form->addRow(tr("Depth"), m_depth);
    m_shading = new QComboBox(this);
    m_shading->setObjectName("shading");
    m_shading->addItem(tr("Lighting"), -1);
    m_shading->addItem(tr("Gaussian curvature"), int(render::AnalysisMode::Gaussian));
    m_shading->addItem(tr("Mean curvature"), int(render::AnalysisMode::Mean));
    m_shading->addItem(tr("Max. principal curvature"), int(render::AnalysisMode::MaxPrincipal));
    m_shading->addItem(tr("Min. principal curvature"), int(render::AnalysisMode::MinPrincipal));
    m_shading->addItem(tr("Zebra stripes"), int(render::AnalysisMode::Zebra));
    m_shading->addItem(tr("Isophotes"), int(render::AnalysisMode::Isophote));
    m_shading->addItem(tr("Normal direction"), int(render::AnalysisMode::Normal));
    m_shading->setToolTip(tr("Lighting, or analysis of the surface at each pixel: exact (from the "
                             "patch's second derivatives) with the direct method, per vertex "
                             "with the tessellated one"));
    m_range = new QDoubleSpinBox(this);
    m_range->setObjectName("range");
    m_range->setRange(0, 1e9);
    m_range->setDecimals(6);
    m_range->setSpecialValueText(tr("auto (98th percentile)"));
    m_range->setToolTip(tr("Curvature shown at full colour (1 / length units); 0: the 98th "
                           "percentile of |value| in the image"));
    m_stripes = new QSpinBox(this);
    m_stripes->setObjectName("stripes");
    m_stripes->setRange(1, 1000);
    m_stripes->setValue(render::AnalysisSettings{}.stripes);
    m_stripes->setToolTip(tr("Zebra stripes and isophote bands"));
    form->addRow(tr("Shading"), m_shading);
    form->addRow(tr("Range"), m_range);
    form->addRow(tr("Stripes"), m_stripes);
    side->addLayout(form);
    m_legend = new QLabel(this);
    m_legend->setObjectName("legend");
    m_legend->setVisible(false);
    side->addWidget(m_legend);
    m_live = new QCheckBox(tr("Live: re-render on every edit"), this);
    side->addWidget(m_live);
    auto* buttons = new QHBoxLayout;
    m_renderButton = new QPushButton(tr("Render"), this);
    m_renderButton->setToolTip(tr("Render the active view from its camera (F12)"));
    m_stopButton = new QPushButton(tr("Stop"), this);
    m_stopButton->setToolTip(tr("Cancel the render"));
    buttons->addWidget(m_renderButton);
    buttons->addWidget(m_stopButton);
    side->addLayout(buttons);
    m_saveButton = new QPushButton(tr("Save Image…"), this);
    m_saveButton->setToolTip(tr("Save as PNG, EXR or TIFF"));
    side->addWidget(m_saveButton);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(false);
    side->addWidget(m_progress);
    m_stats = new QLabel(this);
    m_stats->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_stats->setMinimumWidth(220);
    m_stats->setWordWrap(true);
    side->addWidget(m_stats);
    side->addStretch();
    layout->addLayout(side);

    QSettings settings;
    m_lastSaveDir = settings.value("render/saveDir").toString();
    m_method->setCurrentIndex(settings.value("render/method", 0).toInt());
    m_evaluator->setCurrentIndex(settings.value("render/evaluator", 0).toInt());

    connect(m_renderButton, &QPushButton::clicked, this, &RenderWindow::startRender);
    connect(m_stopButton, &QPushButton::clicked, this, &RenderWindow::stopRender);
    connect(m_saveButton, &QPushButton::clicked, this, &RenderWindow::saveImage);
    connect(m_live, &QCheckBox::toggled, this, [this](bool on) {
        if (on)
            startRender();
    });
    for (QWidget* w : std::initializer_list<QWidget*>{m_method, m_evaluator})
        connect(qobject_cast<QComboBox*>(w), &QComboBox::currentIndexChanged, this, [this] {
            QSettings s;
            s.setValue("render/method", m_method->currentIndex());
            s.setValue("render/evaluator", m_evaluator->currentIndex());
            if (m_live->isChecked())
                m_liveTimer.start();
        });

    // The viewport's box overlay follows the subdivision settings as they change.
    auto subdivisionChanged = [this] {
        m_views->forEachView([this](Viewport& v) {
            v.setSubdivision({m_flatness->value(), m_depth->value()});
        });
        if (m_live->isChecked())
            m_liveTimer.start();
    };
    connect(m_flatness, &QDoubleSpinBox::valueChanged, this, subdivisionChanged);
    auto analysisChanged = [this] {
        const bool curvature = analysis() && render::isCurvature(analysis()->mode);
        m_range->setEnabled(curvature);
        m_stripes->setEnabled(analysis() && !curvature && analysis()->mode != render::AnalysisMode::Normal);
        if (m_live->isChecked())
            m_liveTimer.start();
    };
    connect(m_shading, &QComboBox::currentIndexChanged, this, analysisChanged);
    connect(m_range, &QDoubleSpinBox::valueChanged, this, analysisChanged);
    connect(m_stripes, &QSpinBox::valueChanged, this, analysisChanged);
    analysisChanged();
    m_analysisPool.setMaxThreadCount(1);
    m_analysisProgress.setInterval(50);
    connect(&m_analysisProgress, &QTimer::timeout, this, [this] {
        if (m_analysisRows && m_analysisHeight > 0)
            m_progress->setValue(int(1000.0 * m_analysisRows->load() / m_analysisHeight));
    });
    connect(m_depth, &QSpinBox::valueChanged, this, subdivisionChanged);

    // Edits posted in one turn of the event loop (a drag's moves) start one render; a render
    // under way is cancelled by the next start, so waiting longer only delays the picture.
    m_liveTimer.setSingleShot(true);
    m_liveTimer.setInterval(0);
    connect(&m_liveTimer, &QTimer::timeout, this, &RenderWindow::startRender);
    auto edited = [this] {
        if (m_live->isChecked() && isVisible())
            m_liveTimer.start();
    };
    connect(m_document, &editor::Document::patchChanged, this, edited);
    connect(m_document, &editor::Document::materialChanged, this, edited);
    connect(m_document, &editor::Document::structureChanged, this, edited);
    connect(m_document, &editor::Document::sceneReset, this, edited);
    connect(m_views, &ViewLayout::activeCameraChanged, this, edited);
    connect(m_document, &editor::Document::renderSizeChanged, this, edited);
    connect(m_view, &ImageView::regionChanged, this, [this](const QRect& region) {
        if (!region.isEmpty() && !analysis())
            startRender(); // the region now, at full quality
    });

    m_displayTimer.setSingleShot(true);
    m_displayTimer.setInterval(40);
    connect(&m_displayTimer, &QTimer::timeout, this, [this] {
        m_view->setImage(m_image);
        updateStats();
    });
    connect(&m_renderer, &render::ProgressiveRenderer::tileFinished, this, &RenderWindow::onTile);
    connect(&m_renderer, &render::ProgressiveRenderer::progressChanged, this,
            [this](quint64, double f) {
                m_fraction = f;
                m_progress->setValue(int(std::lround(f * 1000)));
            });
    connect(&m_renderer, &render::ProgressiveRenderer::finished, this, [this](quint64) {
        m_view->setImage(m_image);
        m_progress->setValue(1000);
        updateStats();
        m_stopButton->setEnabled(false);
        m_saveButton->setEnabled(true);
        emit renderFinished();
    });
    connect(&m_renderer, &render::ProgressiveRenderer::failed, this,
            [this](quint64, const QString& message) {
                m_stats->setText(tr("Render failed: %1").arg(message));
                m_stopButton->setEnabled(false);
            });
    m_stopButton->setEnabled(false);
    m_saveButton->setEnabled(false);
    resize(1100, 700);
}

RenderWindow::~RenderWindow() {
    cancelAnalysis();
    m_analysisPool.waitForDone(); // its task posts to this window
}

render::RenderSettings RenderWindow::settings() const {
    render::RenderSettings s;
    s.geometry.method = render::Method(m_method->currentData().toInt());
    s.geometry.evaluator = core::EvaluatorKind(m_evaluator->currentData().toInt());
    s.geometry.tessellationLevel = m_tess->value();
    s.geometry.subdivision.flatness = m_flatness->value();
    s.geometry.subdivision.maxDepth = m_depth->value();
    s.samplesPerPixel = m_spp->value();
    s.threads = m_threads->value();
    return s;
}

void RenderWindow::setLive(bool live) {
    m_live->setChecked(live);
}

void RenderWindow::startRender() {
    render::RenderJob job;
    const Viewport* view = m_views->activeView(); // what the user looks at, as it shows it
    job.camera = view->camera();
    const auto size = m_document->scene().renderSize;
    job.width = size ? size->width : std::max(1, view->width());
    job.height = size ? size->height : std::max(1, view->height());
    // A region marked on this frame re-renders alone, through the farm's crop path: its pixels
    // are the whole frame's, bit for bit.
    const QRect region = m_view->region();
    if (!region.isEmpty() && m_image.size() == QSize(job.width, job.height) && !analysis())
        job.crop = render::PixelWindow{region.x(), region.y(), region.width(), region.height()};
    job.settings = settings();
    if (const auto a = analysis()) {
        startAnalysis(job, *a);
        m_stopButton->setEnabled(true);
        m_saveButton->setEnabled(false);
        m_progress->setValue(0);
        return;
    }
    cancelAnalysis();
    m_legend->setVisible(false);
    if (m_image.size() != QSize(job.width, job.height)) {
        m_image = QImage(job.width, job.height, QImage::Format_RGB888);
        m_image.fill(QColor(30, 31, 34));
        m_frame = io::RgbImage{job.width, job.height, std::vector<float>(size_t(job.width) * job.height * 3)};
    }
    m_fraction = 0;
    m_renderer.start(m_document->snapshot(), job);
    m_stopButton->setEnabled(true);
    m_saveButton->setEnabled(false);
    m_progress->setValue(0);
}

void RenderWindow::stopRender() {
    m_renderer.cancel();
    cancelAnalysis();
    m_stopButton->setEnabled(false);
    m_stats->setText(m_stats->text() + tr("<br><i>stopped</i>"));
}

void RenderWindow::onTile(quint64 generation, int, int x, int y, int w, int h) {
    const render::Film* film = m_renderer.film();
    if (generation != m_renderer.generation() || !film)
        return;
    for (int row = y; row < y + h; ++row) {
        uchar* line = m_image.scanLine(row);
        for (int col = x; col < x + w; ++col) {
            const glm::vec3 c = film->pixel(col, row);
            float* linear = &m_frame.linear[3 * (size_t(row) * m_frame.width + col)];
            for (int k = 0; k < 3; ++k) {
                line[3 * col + k] = uchar(std::lround(core::linearToSrgb(c[k]) * 255.0));
                linear[k] = c[k];
            }
        }
    }
    if (!m_displayTimer.isActive())
        m_displayTimer.start();
}

// Time left from the share done so far (passes cost alike: each traces every pixel once more).
QString RenderWindow::timeLeft(double elapsed) const {
    if (m_fraction <= 0.02 || m_fraction >= 1 || !isRendering())
        return {};
    return tr(", about %1 s left").arg(elapsed * (1 - m_fraction) / m_fraction, 0, 'f', 1);
}

void RenderWindow::updateStats() {
    const render::RenderStats s = m_renderer.stats();
    const render::RenderJob* job = m_renderer.job();
    if (!job)
        return;
    const render::PixelWindow w = job->window();
    QString text = tr("<b>%1</b>, %2<br>%3 x %4%11, %5 spp, %6 thread(s)<br>"
                      "elapsed %7 s%12 (build %8 ms)<br>%9 Mrays/s, %10 rays")
                       .arg(m_method->currentText(), m_evaluator->currentText())
                       .arg(job->width)
                       .arg(job->height)
                       .arg(job->settings.samplesPerPixel)
                       .arg(job->settings.threads)
                       .arg(s.seconds, 0, 'f', 3)
                       .arg(s.buildSeconds * 1e3, 0, 'f', 1)
                       .arg(s.raysPerSecond() * 1e-6, 0, 'f', 2)
                       .arg(qulonglong(s.rays.rays))
                       .arg(job->crop ? tr(" (region %1 x %2 at %3, %4)").arg(w.width).arg(w.height).arg(w.x).arg(w.y)
                                      : QString())
                       .arg(timeLeft(s.seconds));
    if (job->settings.geometry.method == render::Method::Direct)
        text += tr("<br>%1 boxes, %2 Newton iterations per call, %3 failures")
                    .arg(s.boxes)
                    .arg(s.meanNewtonIterations(), 0, 'f', 2)
                    .arg(qulonglong(s.rays.newtonFailures));
    else
        text += tr("<br>%1 triangles").arg(s.triangles);
    m_stats->setText(text);
}

void RenderWindow::saveImage() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save Image"),
        m_lastSaveDir.isEmpty() ? QString("render.png") : m_lastSaveDir + "/render.png",
        tr("PNG image (*.png);;OpenEXR (*.exr);;TIFF (*.tif *.tiff)"));
    const bool analysed = analysis() && !m_analysisImage.linear.empty();
    if (path.isEmpty() || (!analysed && !m_renderer.film()))
        return;
    try { // the whole frame, whatever region was rendered last
        io::writeImage(path.toStdString(), analysed ? m_analysisImage : m_frame);
    } catch (const core::Error& e) {
        QMessageBox::warning(this, tr("Save Image"), QString::fromStdString(e.what()));
        return;
    }
    m_lastSaveDir = QFileInfo(path).absolutePath();
    QSettings().setValue("render/saveDir", m_lastSaveDir);
}

void RenderWindow::closeEvent(QCloseEvent* event) {
    m_renderer.cancel(); // never render for a window nobody sees
    cancelAnalysis();
    m_live->setChecked(false);
    event->accept();
}

} // namespace ui
