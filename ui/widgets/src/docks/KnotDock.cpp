#include "patchwork/ui/docks/KnotDock.h"

#include "common/WidgetHelpers.h"
#include "patchwork/ui/docks/KnotModel.h"

#include "patchwork/editor/Editor.h"

#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QItemSelectionModel>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ui {


KnotDock::KnotDock(editor::Editor* editor, QWidget* parent)
    : QDockWidget(tr("Knots"), parent), m_editor(editor), m_document(editor->document()) {
    setObjectName("KnotDock");
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body); // u above v: the dock stays narrow
    layout->setContentsMargins(2, 2, 2, 2);
    for (core::ParamDir dir : {core::ParamDir::U, core::ParamDir::V}) {
        const int d = core::index(dir);
        const QString axis = QChar(core::name(dir));
        auto* column = new QVBoxLayout;
        column->addWidget(new QLabel(tr("Knot vector %1").arg(axis), body));
        m_tables[d] = makeTable(new KnotModel(editor, dir, this), body);
        m_tables[d]->setToolTip(tr("Double-click a value to edit it; the vector must stay "
                                   "non-decreasing"));
        column->addWidget(m_tables[d]);
        auto* row = new QHBoxLayout;
        m_values[d] = new QDoubleSpinBox(body);
        m_values[d]->setDecimals(6);
        m_values[d]->setRange(-1e9, 1e9);
        m_values[d]->setSingleStep(0.05);
        m_values[d]->setToolTip(tr("Parameter value of the knot to insert along %1").arg(axis));
        m_insert[d] = new QPushButton(tr("Insert"), body);
        m_insert[d]->setToolTip(tr("Insert the knot exactly (the surface does not change)"));
        row->addWidget(m_values[d]);
        row->addWidget(m_insert[d]);
        column->addLayout(row);
        auto* presets = new QHBoxLayout;
        auto* clampedButton = new QPushButton(tr("Clamped uniform"), body);
        clampedButton->setToolTip(tr("Replace knots %1 with a clamped uniform vector (changes "
                                     "the shape)")
                                      .arg(axis));
        auto* uniformButton = new QPushButton(tr("Uniform"), body);
        uniformButton->setToolTip(tr("Replace knots %1 with a uniform, unclamped vector "
                                     "(changes the shape)")
                                      .arg(axis));
        presets->addWidget(clampedButton);
        presets->addWidget(uniformButton);
        column->addLayout(presets);
        layout->addLayout(column);
        connect(m_insert[d], &QPushButton::clicked, this,
                [this, dir, d] { insertKnot(dir, m_values[d]->value()); });
        connect(clampedButton, &QPushButton::clicked, this,
                [this, dir] { applyPreset(dir, true); });
        connect(uniformButton, &QPushButton::clicked, this,
                [this, dir] { applyPreset(dir, false); });
    }
    setWidget(body);
    auto suggest = [this] { // propose the middle of the widest span
        const auto* p = m_document->patch(m_document->currentPatch());
        const auto* c = p ? nullptr : m_document->curve(m_document->currentCurve());
        if (!p && !c)
            return;
        for (core::ParamDir dir : {core::ParamDir::U, core::ParamDir::V}) {
            if (c && dir == core::ParamDir::V)
                continue; // a curve has one knot vector, in the u table
            const auto& k = p ? p->surface.knots(dir) : c->curve.knots();
            const auto [lo, hi] = p ? p->surface.domain(dir) : c->curve.domain();
            double best = 0.5 * (lo + hi), width = 0;
            for (size_t i = 0; i + 1 < k.size(); ++i)
                if (k[i] >= lo && k[i + 1] <= hi && k[i + 1] - k[i] > width) {
                    width = k[i + 1] - k[i];
                    best = 0.5 * (k[i] + k[i + 1]);
                }
            m_values[core::index(dir)]->setValue(best);
        }
    };
    connect(m_document, &editor::Document::selectionChanged, this, suggest);
    connect(m_document, &editor::Document::patchChanged, this, suggest);
    connect(m_document, &editor::Document::curveChanged, this, suggest);
    connect(m_document, &editor::Document::sceneReset, this, suggest);
}

void KnotDock::insertKnot(core::ParamDir dir, double value) {
    if (!m_document->currentPatch() && m_document->currentCurve() && dir == core::ParamDir::U) {
        (void)m_editor->insertCurveKnot(m_document->currentCurve(), value);
        return;
    }
    (void)m_editor->insertKnot(m_document->currentPatch(), dir, value);
}

void KnotDock::applyPreset(core::ParamDir dir, bool clampedPreset) {
    (void)m_editor->applyKnotPreset(m_document->currentPatch(), dir,
                                    clampedPreset ? editor::KnotPreset::ClampedUniform
                                                  : editor::KnotPreset::Uniform);
}

} // namespace ui
