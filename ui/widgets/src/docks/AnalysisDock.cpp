#include "patchwork/ui/docks/AnalysisDock.h"

#include "patchwork/editor/Document.h"
#include "patchwork/editor/Editor.h"

#include <QtConcurrent/QtConcurrentRun>

#include <QComboBox>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <glm/trigonometric.hpp>

namespace ui {

namespace {
const char* className(int continuity) {
    static const char* names[] = {"gap", "G0", "G1", "G2"};
    return names[continuity + 1];
}
} // namespace

struct AnalysisDock::Measurement {
    int generation = 0;
    std::vector<core::EdgeContinuity> edges;
    std::vector<core::ObjectId> ids;
    std::vector<QString> names;
};

AnalysisDock::AnalysisDock(editor::Editor* editor, QWidget* parent)
    : QDockWidget(tr("Analysis"), parent), m_editor(editor), m_document(editor->document()) {
    setObjectName("AnalysisDock");
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body);
    layout->setContentsMargins(2, 2, 2, 2);
    m_summary = new QLabel(body);
    m_summary->setObjectName("AnalysisSummary");
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);
    m_table = new QTableWidget(0, 6, body);
    m_table->setObjectName("ContinuityTable");
    m_table->setHorizontalHeaderLabels({tr("patch"), tr("patch"), tr("gap"), tr("angle°"), tr("Δk"), tr("class")});
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->setToolTip(tr("Edges patches share. Click one to highlight it in the views."));
    layout->addWidget(m_table);
    auto* row = new QHBoxLayout;
    m_level = new QComboBox(body);
    m_level->addItems({tr("G0 (position)"), tr("G1 (tangent)"), tr("G2 (curvature)")});
    m_level->setCurrentIndex(2);
    auto* match = new QPushButton(tr("Match"), body);
    match->setToolTip(tr("Move the first patch's rows at the selected edge so it joins the second "
                         "at the chosen continuity"));
    row->addWidget(m_level);
    row->addWidget(match);
    layout->addLayout(row);
    setWidget(body);

    connect(match, &QPushButton::clicked, this, [this] { matchSelected(m_level->currentIndex()); });
    connect(m_table, &QTableWidget::itemSelectionChanged, this, [this] {
        const int r = m_table->currentRow();
        if (r >= 0 && size_t(r) < m_edges.size())
            m_document->setCurrentPatch(m_ids[m_edges[size_t(r)].a]);
        publish();
    });
    m_watcher = new QFutureWatcher<std::shared_ptr<const Measurement>>(this);
    connect(m_watcher, &QFutureWatcherBase::finished, this, [this] {
        const std::shared_ptr<const Measurement> m = m_watcher->future().result();
        if (m->generation == m_generation) // not given up, nor overtaken by a newer one
            showMeasurement(*m);
    });
    m_remeasure.setSingleShot(true);
    m_remeasure.setInterval(250);
    connect(&m_remeasure, &QTimer::timeout, this, &AnalysisDock::measureNow);
    // Measured while it shows (a large model takes a moment): hidden, it waits to be opened.
    // isVisible() stays true for a dock behind another's tab: its own signal says what shows.
    // Hidden, a run still going is given up (a large model's takes seconds of a core); the
    // dock measures again when it shows.
    connect(this, &QDockWidget::visibilityChanged, this, [this](bool shown) {
        m_shown = shown;
        if (!shown)
            giveUpRun();
    });
    auto later = [this] {
        if (m_shown)
            m_remeasure.start();
    };
    connect(m_document, &editor::Document::sceneReset, this, later);
    connect(m_document, &editor::Document::structureChanged, this, later);
    connect(m_document, &editor::Document::patchChanged, this, later);
}

AnalysisDock::~AnalysisDock() {
    giveUpRun(); // the run owns its copies and ends soon; nobody waits for it
}

void AnalysisDock::giveUpRun() {
    if (m_cancel)
        m_cancel->store(true);
    ++m_generation; // what it may still deliver is not shown
}

bool AnalysisDock::measuring() const {
    return m_watcher->isRunning();
}

void AnalysisDock::measureNow() {
    m_remeasure.stop();
    giveUpRun();
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    auto job = std::make_shared<Measurement>();
    job->generation = m_generation;
    std::vector<core::BSplineSurface> surfaces;
    for (const auto& p : m_document->scene().patches) {
        surfaces.push_back(p.surface);
        job->ids.push_back(p.id);
        job->names.push_back(QString::fromStdString(p.name));
    }
    m_summary->setText(surfaces.size() == 1
                           ? tr("Measuring the edges of 1 patch…")
                           : tr("Measuring the edges of %1 patches…").arg(surfaces.size()));
    m_watcher->setFuture(QtConcurrent::run(
        [job, surfaces = std::move(surfaces),
         cancel = m_cancel]() -> std::shared_ptr<const Measurement> {
            std::vector<const core::BSplineSurface*> pointers;
            for (const auto& s : surfaces)
                pointers.push_back(&s);
            job->edges = core::analyzeContinuity(pointers, {}, 33, cancel.get());
            return job; // given up, its generation is no longer the dock's
        }));
}

void AnalysisDock::showMeasurement(const Measurement& m) {
    const int selected = m_table->currentRow();
    m_ids = m.ids;
    m_edges = m.edges;
    int counts[4] = {};
    const QSignalBlocker quiet(m_table);
    // Filled without repaints, then the columns fitted once: fitting them as each cell comes
    // (ResizeToContents) measures every row again and again (seconds for thousands of edges).
    m_table->setUpdatesEnabled(false);
    m_table->clearContents();
    m_table->setRowCount(int(m_edges.size()));
    for (size_t i = 0; i < m_edges.size(); ++i) {
        const auto& e = m_edges[i];
        ++counts[e.continuity + 1];
        auto cell = [&](int column, const QString& text) {
            auto* item = new QTableWidgetItem(text);
            const glm::vec3 c = continuityColour(e.continuity);
            item->setForeground(QColor::fromRgbF(c.x, c.y, c.z));
            m_table->setItem(int(i), column, item);
        };
        auto side = [&](size_t patch, int edge) {
            return QStringLiteral("%1 %2").arg(m.names[patch],
                                               QString::fromStdString(core::edgeName(edge)));
        };
        cell(0, side(e.a, e.edgeA));
        cell(1, side(e.b, e.edgeB));
        cell(2, QString::number(e.gap, 'g', 3));
        cell(3, QString::number(glm::degrees(e.angle), 'g', 3));
        cell(4, QString::number(e.curvatureJump, 'g', 3));
        cell(5, QString::fromLatin1(className(e.continuity)));
    }
    if (selected >= 0 && selected < m_table->rowCount())
        m_table->selectRow(selected);
    m_table->resizeColumnsToContents();
    m_table->setUpdatesEnabled(true);
    if (!m_note.isEmpty())
        m_summary->setText(m_note);
    else
        m_summary->setText(tr("%n shared edge(s): %1 G2, %2 G1, %3 G0, %4 with a gap", nullptr,
                              int(m_edges.size()))
                               .arg(counts[3])
                               .arg(counts[2])
                               .arg(counts[1])
                               .arg(counts[0]));
    m_note.clear();
    publish();
    emit measured();
}

void AnalysisDock::publish() {
    // The views colour the edges only while the dock shows (a run may end after it was hidden).
    if (!m_shown)
        return;
    std::vector<ContinuityEdgeMark> marks;
    const int selected = m_table->currentRow();
    const bool anySelected = !m_table->selectedItems().isEmpty();
    for (size_t i = 0; i < m_edges.size(); ++i) {
        const auto& e = m_edges[i];
        const bool on = int(i) == selected && anySelected;
        marks.push_back({m_ids[e.a], e.edgeA, e.continuity, on});
        if (e.b != e.a || e.edgeB != e.edgeA)
            marks.push_back({m_ids[e.b], e.edgeB, e.continuity, on});
    }
    emit edgesChanged(marks);
}

void AnalysisDock::matchSelected(int level) {
    const int r = m_table->currentRow();
    if (r < 0 || size_t(r) >= m_edges.size()) {
        m_document->refuse(tr("Select an edge in the Analysis list to match"));
        return;
    }
    const core::EdgeContinuity e = m_edges[size_t(r)];
    const auto reached = m_editor->matchEdge(m_ids[e.a], e.edgeA, m_ids[e.b], e.edgeB, level);
    if (reached)
        m_note = tr("Matched to G%1: now %2 (gap %3, angle %4°, Δk %5)")
                     .arg(level)
                     .arg(QString::fromLatin1(className(reached->continuity)))
                     .arg(reached->gap, 0, 'g', 3)
                     .arg(glm::degrees(reached->angle), 0, 'g', 3)
                     .arg(reached->curvatureJump, 0, 'g', 3);
    measureNow();
}

} // namespace ui
