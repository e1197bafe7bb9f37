#include "patchwork/ui/dialogs/CompareDialog.h"

#include "patchwork/render/Comparison.h"

#include <QDesktopServices>
#include <QDir>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QStandardPaths>
#include <QTableWidget>
#include <QThread>
#include <QUrl>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace ui {

CompareDialog::CompareDialog(std::shared_ptr<const core::Scene> scene, const core::Camera& camera,
                             int width, int height, QWidget* parent)
    : QDialog(parent), m_scene(std::move(scene)), m_camera(camera), m_width(width),
      m_height(height) {
    setWindowTitle(tr("Compare Methods"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(
        tr("Renders %1 x %2 from the viewport's camera with tessellation (4 and 16 steps per "
           "span) and direct intersection, with both evaluators, and compares each with a "
           "converged reference.")
            .arg(width)
            .arg(height),
        this));
    auto* row = new QHBoxLayout;
    m_run = new QPushButton(tr("Run…"), this);
    m_run->setToolTip(tr("Choose a folder for the report and start"));
    m_stop = new QPushButton(tr("Stop"), this);
    m_stop->setEnabled(false);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    row->addWidget(m_run);
    row->addWidget(m_stop);
    row->addWidget(m_progress, 1);
    layout->addLayout(row);
    m_step = new QLabel(this);
    layout->addWidget(m_step);
    m_table = new QTableWidget(0, 9, this);
    m_table->setHorizontalHeaderLabels({tr("variant"), tr("spp"), tr("seconds"), tr("Mrays/s"),
                                        tr("RMSE"), tr("PSNR dB"), tr("visible %"),
                                        tr("silhouette px"), tr("Newton failures")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    layout->addWidget(m_table, 1);
    auto* scroll = new QScrollArea(this);
    auto* grid = new QWidget(scroll);
    m_thumbnails = new QGridLayout(grid);
    scroll->setWidget(grid);
    scroll->setWidgetResizable(true);
    scroll->setMinimumHeight(200);
    layout->addWidget(scroll, 1);
    connect(m_run, &QPushButton::clicked, this, [this] {
        const QString base = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
        const QString folder =
            QFileDialog::getExistingDirectory(this, tr("Folder for the report"), base);
        if (!folder.isEmpty())
            start(folder);
    });
    connect(m_stop, &QPushButton::clicked, this, [this] {
        if (m_cancel)
            *m_cancel = true;
        m_step->setText(tr("stopping…"));
    });
    resize(980, 720);
}

CompareDialog::~CompareDialog() {
    if (m_cancel)
        *m_cancel = true; // the worker owns what it uses; it stops soon and reports to no one
}

void CompareDialog::start(const QString& folder) {
    if (m_running)
        return;
    m_running = true;
    m_run->setEnabled(false);
    m_stop->setEnabled(true);
    m_table->setRowCount(0);
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    auto cancel = m_cancel;
    QPointer<CompareDialog> self(this);
    const auto scene = m_scene;
    const auto camera = m_camera;
    const int w = m_width, h = m_height;
    const std::string out = folder.toStdString();
    [[maybe_unused]] auto future = QtConcurrent::run([=] {
        auto report = [self](auto function) {
            if (self)
                QMetaObject::invokeMethod(self, function, Qt::QueuedConnection);
        };
        try {
            auto compared = render::runComparison(
                scene, camera, w, h, 0, out,
                [&](double f, const std::string& step) {
                    report([self, f, step] {
                        if (!self)
                            return;
                        self->m_progress->setValue(int(std::lround(f * 1000)));
                        self->m_step->setText(QString::fromStdString(step));
                    });
                },
                cancel.get());
            if (!compared) { // cancelled: nothing half-done is shown
                report([self] {
                    if (!self)
                        return;
                    self->m_running = false;
                    self->m_run->setEnabled(true);
                    self->m_stop->setEnabled(false);
                    self->m_step->setText(tr("Cancelled"));
                    emit self->comparisonFinished(false);
                });
                return;
            }
            auto result = std::make_shared<render::ComparisonResult>(std::move(*compared));
            report([self, result, folder, cancel] {
                if (!self)
                    return;
                self->m_running = false;
                self->m_run->setEnabled(true);
                self->m_stop->setEnabled(false);
                self->showResult(*result, folder);
                emit self->comparisonFinished(!cancel->load());
            });
        } catch (const std::exception& e) {
            const QString message = QString::fromUtf8(e.what());
            report([self, message] {
                if (!self)
                    return;
                self->m_running = false;
                self->m_run->setEnabled(true);
                self->m_stop->setEnabled(false);
                self->m_step->setText(tr("Failed: %1").arg(message));
                emit self->comparisonFinished(false);
            });
        }
    });
}

void CompareDialog::showResult(const render::ComparisonResult& r, const QString& folder) {
    auto add = [&](const render::ComparisonRow& c) {
        const int row = m_table->rowCount();
        m_table->insertRow(row);
        const QStringList cells = {QString::fromStdString(c.variant.label),
                                   QString::number(c.variant.settings.samplesPerPixel),
                                   QString::number(c.stats.seconds, 'f', 3),
                                   QString::number(c.stats.raysPerSecond() * 1e-6, 'f', 2),
                                   QString::number(c.difference.rmse, 'g', 4),
                                   std::isinf(c.difference.psnr)
                                       ? QStringLiteral("∞")
                                       : QString::number(c.difference.psnr, 'f', 2),
                                   QString::number(c.difference.visiblePercent, 'f', 3),
                                   QString::number(c.silhouetteMismatch),
                                   QString::number(qulonglong(c.stats.rays.newtonFailures))};
        for (int k = 0; k < cells.size(); ++k)
            m_table->setItem(row, k, new QTableWidgetItem(cells[k]));
    };
    for (const auto& c : r.rows)
        add(c);
    if (!r.reference.image.empty())
        add(r.reference);
    // Thumbnails: each image with its difference map.
    while (QLayoutItem* item = m_thumbnails->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    int index = 0;
    auto thumb = [&](const std::string& file, const QString& caption) {
        auto* label = new QLabel;
        QPixmap pixmap(QDir(folder).filePath(QString::fromStdString(file)));
        label->setPixmap(pixmap.scaledToWidth(220, Qt::SmoothTransformation));
        label->setToolTip(caption);
        auto* text = new QLabel(caption);
        text->setWordWrap(true);
        m_thumbnails->addWidget(label, (index / 4) * 2, index % 4);
        m_thumbnails->addWidget(text, (index / 4) * 2 + 1, index % 4);
        ++index;
    };
    if (!r.reference.image.empty())
        thumb(r.reference.image, QString::fromStdString(r.reference.variant.label));
    for (const auto& c : r.rows) {
        thumb(c.image, QString::fromStdString(c.variant.label));
        thumb(c.heatMap, tr("difference: %1").arg(QString::fromStdString(c.variant.label)));
    }
    m_step->setText(
        r.html.empty()
            ? tr("stopped")
            : tr("Report: %1").arg(QDir(folder).filePath(QString::fromStdString(r.html))));
}

} // namespace ui
