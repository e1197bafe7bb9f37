// The render window's analysis shading (curvature, zebra, isophotes, normals from the exact
// surface): run on a worker of its own, the newest run shown, its legend in real units.
#include "patchwork/ui/windows/RenderWindow.h"

#include "patchwork/core/Lighting.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QPainter>
#include <QSpinBox>
#include <QThread>

#include <cmath>

namespace ui {

std::optional<render::AnalysisSettings> RenderWindow::analysis() const {
    const int mode = m_shading->currentData().toInt();
    if (mode < 0)
        return std::nullopt;
    render::AnalysisSettings a;
    a.mode = render::AnalysisMode(mode);
    a.range = m_range->value();
    a.stripes = m_stripes->value();
    return a;
}

void RenderWindow::cancelAnalysis() {
    if (m_analysisCancel)
        m_analysisCancel->store(true);
    m_analysisRunning = false;
    m_analysisProgress.stop();
}

void RenderWindow::startAnalysis(const render::RenderJob& job, const render::AnalysisSettings& analysis) {
    m_renderer.cancel();
    cancelAnalysis();
    auto cancel = std::make_shared<std::atomic<bool>>(false);
    auto rows = std::make_shared<std::atomic<int>>(0);
    m_analysisCancel = cancel;
    m_analysisRows = rows;
    m_analysisHeight = job.height;
    m_analysisRunning = true;
    const quint64 generation = ++m_analysisGeneration;
    const auto snapshot = m_document->snapshot();
    m_analysisProgress.start();
    m_analysisPool.start([this, job, analysis, snapshot, cancel, rows, generation] {
        QElapsedTimer clock;
        clock.start();
        auto built = render::RenderScene::build(snapshot, job.settings.geometry, nullptr, *cancel);
        if (!built)
            return; // cancelled
        render::AnalysisImage image =
            render::renderAnalysis(**built, job, analysis, {cancel.get(), rows.get()});
        if (image.cancelled)
            return;
        const double seconds = clock.nsecsElapsed() * 1e-9;
        // Queued: runs on the window's thread, or never if the window is gone by then.
        QMetaObject::invokeMethod(
            this, [this, generation, seconds, image = std::move(image)] {
                m_analysisSeconds = seconds;
                showAnalysis(generation, image);
            },
            Qt::QueuedConnection);
    });
}

void RenderWindow::showAnalysis(quint64 generation, const render::AnalysisImage& image) {
    if (generation != m_analysisGeneration || !m_analysisRunning)
        return; // a newer render started, or this one was stopped
    m_analysisRunning = false;
    m_analysisProgress.stop();
    m_analysisImage = image.image;
    m_analysisRange = image.range;
    m_image = QImage(image.image.width, image.image.height, QImage::Format_RGB888);
    for (int y = 0; y < image.image.height; ++y) {
        uchar* line = m_image.scanLine(y);
        for (int x = 0; x < image.image.width; ++x)
            for (int k = 0; k < 3; ++k)
                line[3 * x + k] = uchar(std::lround(
                    core::linearToSrgb(image.image.linear[3 * (size_t(y) * image.image.width + x) + k]) * 255.0));
    }
    m_view->setImage(m_image);
    m_progress->setValue(1000);
    m_stats->setText(tr("<b>%1</b>, %2<br>%3 x %4, one ray per pixel<br>%5 s, %6 pixels on patches")
                         .arg(m_shading->currentText(), m_method->currentText())
                         .arg(image.image.width)
                         .arg(image.image.height)
                         .arg(m_analysisSeconds, 0, 'f', 3)
                         .arg(qulonglong(image.hits)));
    updateLegend();
    m_stopButton->setEnabled(false);
    m_saveButton->setEnabled(true);
    emit renderFinished();
}

void RenderWindow::updateLegend() {
    const auto a = analysis();
    if (!a || !render::isCurvature(a->mode) || m_analysisRange <= 0) {
        m_legend->setVisible(false);
        return;
    }
    // The diverging map from -range to +range, its ends and middle labelled in real units.
    const int w = 220, h = 14;
    QImage bar(w, h, QImage::Format_RGB888);
    for (int x = 0; x < w; ++x) {
        const glm::dvec3 c = render::divergingColour(2.0 * (x + 0.5) / w - 1.0);
        const QColor q = QColor::fromRgbF(float(core::linearToSrgb(c.x)), float(core::linearToSrgb(c.y)),
                                          float(core::linearToSrgb(c.z)));
        for (int y = 0; y < h; ++y)
            bar.setPixelColor(x, y, q);
    }
    const QString range = QString::number(m_analysisRange, 'g', 4);
    QPixmap legend(w, h + 18);
    legend.fill(palette().window().color());
    QPainter painter(&legend);
    painter.drawImage(0, 0, bar);
    painter.setPen(palette().windowText().color());
    const QRect text(0, h + 2, w, 16);
    painter.drawText(text, Qt::AlignLeft, "-" + range);
    painter.drawText(text, Qt::AlignHCenter, "0");
    painter.drawText(text, Qt::AlignRight, "+" + range);
    painter.end();
    m_legend->setPixmap(legend);
    m_legend->setToolTip(tr("%1 in 1 / length units of the scene: blue negative, white 0, red "
                            "positive (signs towards Su x Sv)").arg(m_shading->currentText()));
    m_legend->setVisible(true);
}

} // namespace ui
