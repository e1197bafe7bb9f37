#include "patchwork/ui/docks/TrimDock.h"

#include "patchwork/editor/Editor.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QShortcut>
#include <QVBoxLayout>

#include <algorithm>
#include <set>

namespace ui {

QString describeTrimLoop(int index, const core::TrimLoop& loop) {
    std::set<int> degrees;
    bool rational = false;
    for (const core::TrimCurve& c : loop.curves) {
        degrees.insert(c.degree);
        rational = rational || !c.weights.empty();
    }
    QStringList d;
    for (int degree : degrees)
        d << QString::number(degree);
    const double area = core::trimLoopSignedArea(loop);
    const int curves = int(loop.curves.size());
    return QDockWidget::tr("%1. %2, %3, degree %4%5, %6")
        .arg(index + 1)
        .arg(loop.kind == core::TrimLoop::Kind::Outer ? QDockWidget::tr("Outer")
                                                      : QDockWidget::tr("Hole"))
        .arg(curves == 1 ? QDockWidget::tr("1 curve") : QDockWidget::tr("%1 curves").arg(curves))
        .arg(d.join(", "))
        .arg(rational ? QDockWidget::tr(" rational") : QString())
        .arg(area >= 0 ? QDockWidget::tr("counter-clockwise") : QDockWidget::tr("clockwise"));
}

namespace {

QDoubleSpinBox* parameterBox(QWidget* parent, double lo, double hi, double value) {
    auto* box = new QDoubleSpinBox(parent);
    box->setDecimals(6);
    box->setRange(lo - (hi - lo), hi + (hi - lo)); // outside on purpose: the refusal says why
    box->setSingleStep((hi - lo) / 100);
    box->setValue(value);
    return box;
}

} // namespace

TrimDock::TrimDock(editor::Editor* editor, QWidget* parent)
    : QDockWidget(tr("Trim Loops"), parent), m_editor(editor), m_document(editor->document()) {
    setObjectName("TrimDock");
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body);
    m_loops = new QListWidget(body);
    m_loops->setToolTip(tr("The current patch's trim loops: a point is surface when an odd "
                           "number of loops enclose it (the domain counts when no loop is outer)"));
    layout->addWidget(m_loops);
    auto* buttons = new QHBoxLayout;
    m_delete = new QPushButton(tr("Delete Loop"), body);
    m_delete->setToolTip(tr("Delete the selected trim loop (Del)"));
    m_round = new QPushButton(tr("Circle..."), body);
    m_round->setToolTip(tr("Cut an exact circle out of the patch, given in (u, v)"));
    m_rectangle = new QPushButton(tr("Rectangle..."), body);
    m_rectangle->setToolTip(tr("Cut a rectangle out of the patch, given in (u, v)"));
    buttons->addWidget(m_delete);
    buttons->addWidget(m_round);
    buttons->addWidget(m_rectangle);
    layout->addLayout(buttons);
    auto* drawing = new QHBoxLayout;
    m_drawRound = new QPushButton(tr("Draw Circle"), body);
    m_drawRound->setToolTip(tr("Cut a round hole: drag on the patch in the viewport from its centre out"));
    m_drawRectangle = new QPushButton(tr("Draw Rectangle"), body);
    m_drawRectangle->setToolTip(tr("Cut a rectangular hole: drag on the patch in the viewport from corner to corner"));
    drawing->addWidget(m_drawRound);
    drawing->addWidget(m_drawRectangle);
    layout->addLayout(drawing);
    connect(m_drawRound, &QPushButton::clicked, this, [this] { emit drawHoleRequested(true); });
    connect(m_drawRectangle, &QPushButton::clicked, this, [this] { emit drawHoleRequested(false); });
    setWidget(body);
    connect(m_delete, &QPushButton::clicked, this, &TrimDock::deleteSelectedLoop);
    connect(m_round, &QPushButton::clicked, this, &TrimDock::askForRoundHole);
    connect(m_rectangle, &QPushButton::clicked, this, &TrimDock::askForRectangularHole);
    auto* del = new QShortcut(QKeySequence::Delete, m_loops, nullptr, nullptr, Qt::WidgetShortcut);
    connect(del, &QShortcut::activated, this, &TrimDock::deleteSelectedLoop);
    connect(m_loops, &QListWidget::currentRowChanged, this,
            [this](int row) { m_delete->setEnabled(row >= 0); });
    for (auto signal : {&editor::Document::selectionChanged, &editor::Document::structureChanged,
                        &editor::Document::sceneReset})
        connect(m_document, signal, this, &TrimDock::refresh);
    connect(m_document, &editor::Document::patchChanged, this, &TrimDock::refresh);
    refresh();
}

void TrimDock::refresh() {
    const auto* p = m_document->patch(m_document->currentPatch());
    const int row = m_loops->currentRow();
    m_loops->clear();
    widget()->setEnabled(p != nullptr);
    if (!p)
        return;
    for (size_t i = 0; i < p->trims.size(); ++i)
        m_loops->addItem(describeTrimLoop(int(i), p->trims[i]));
    if (p->trims.empty())
        m_loops->addItem(tr("(untrimmed: the whole domain is surface)"));
    const bool any = !p->trims.empty();
    m_loops->setEnabled(any);
    m_loops->setCurrentRow(any ? std::min(row, int(p->trims.size()) - 1) : -1);
    m_delete->setEnabled(any && m_loops->currentRow() >= 0);
}

void TrimDock::deleteSelectedLoop() {
    const auto* p = m_document->patch(m_document->currentPatch());
    if (!p || p->trims.empty() || m_loops->currentRow() < 0)
        return;
    (void)m_editor->removeTrimLoop(p->id, m_loops->currentRow());
}

void TrimDock::askForRoundHole() {
    const auto* p = m_document->patch(m_document->currentPatch());
    if (!p)
        return;
    const auto [u0, u1] = p->surface.domain(core::ParamDir::U);
    const auto [v0, v1] = p->surface.domain(core::ParamDir::V);
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Round Hole"));
    auto* form = new QFormLayout(&dialog);
    form->addRow(new QLabel(tr("An exact circle in the patch's (u, v) domain [%1, %2] x [%3, %4]")
                                .arg(u0).arg(u1).arg(v0).arg(v1)));
    auto* cu = parameterBox(&dialog, u0, u1, 0.5 * (u0 + u1));
    auto* cv = parameterBox(&dialog, v0, v1, 0.5 * (v0 + v1));
    auto* radius = parameterBox(&dialog, 0, std::min(u1 - u0, v1 - v0),
                                0.15 * std::min(u1 - u0, v1 - v0));
    form->addRow(tr("Centre u"), cu);
    form->addRow(tr("Centre v"), cv);
    form->addRow(tr("Radius"), radius);
    auto* ok = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(ok);
    connect(ok, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(ok, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() == QDialog::Accepted)
        (void)m_editor->addCircularHole(p->id, {cu->value(), cv->value()}, radius->value());
}

void TrimDock::askForRectangularHole() {
    const auto* p = m_document->patch(m_document->currentPatch());
    if (!p)
        return;
    const auto [u0, u1] = p->surface.domain(core::ParamDir::U);
    const auto [v0, v1] = p->surface.domain(core::ParamDir::V);
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Rectangular Hole"));
    auto* form = new QFormLayout(&dialog);
    form->addRow(new QLabel(tr("A rectangle in the patch's (u, v) domain [%1, %2] x [%3, %4]")
                                .arg(u0).arg(u1).arg(v0).arg(v1)));
    const double du = u1 - u0, dv = v1 - v0;
    auto* a = parameterBox(&dialog, u0, u1, u0 + 0.35 * du);
    auto* b = parameterBox(&dialog, v0, v1, v0 + 0.35 * dv);
    auto* c = parameterBox(&dialog, u0, u1, u0 + 0.65 * du);
    auto* d = parameterBox(&dialog, v0, v1, v0 + 0.65 * dv);
    form->addRow(tr("From u"), a);
    form->addRow(tr("From v"), b);
    form->addRow(tr("To u"), c);
    form->addRow(tr("To v"), d);
    auto* ok = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(ok);
    connect(ok, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(ok, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() == QDialog::Accepted)
        (void)m_editor->addRectangularHole(p->id, {a->value(), b->value()}, {c->value(), d->value()});
}

} // namespace ui
