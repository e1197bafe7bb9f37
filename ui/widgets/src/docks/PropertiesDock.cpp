#include "patchwork/ui/docks/PropertiesDock.h"

#include "common/WidgetHelpers.h"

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


PropertiesDock::PropertiesDock(editor::Editor* editor, QWidget* parent)
    : QDockWidget(tr("Properties"), parent), m_editor(editor), m_document(editor->document()) {
    setObjectName("PropertiesDock");
    auto* body = new QWidget(this);
    auto* form = new QFormLayout(body);
    m_summary = new QLabel(body);
    form->addRow(m_summary);
    for (core::ParamDir dir : {core::ParamDir::U, core::ParamDir::V}) {
        const int d = core::index(dir);
        auto* row = new QHBoxLayout;
        m_degree[d] = new QLabel(body);
        m_raise[d] = new QPushButton(tr("Raise"), body);
        m_raise[d]->setToolTip(tr("Raise the degree along %1 by one, exactly (the surface does "
                                  "not change)")
                                   .arg(QChar(core::name(dir))));
        row->addWidget(m_degree[d]);
        row->addWidget(m_raise[d]);
        form->addRow(tr("Degree %1").arg(QChar(core::name(dir))), row);
        connect(m_raise[d], &QPushButton::clicked, this, [this, dir] { raiseDegree(dir); });
    }
    {
        auto* row = new QHBoxLayout;
        for (int d = 0; d < 2; ++d) {
            m_newDegree[d] = new QSpinBox(body);
            // Above the maximum on purpose: the refusal explains why.
            m_newDegree[d]->setRange(core::kMinDegree, core::kMaxDegree + 5);
            m_newDegree[d]->setToolTip(tr("New degree along %1").arg(d == 0 ? "u" : "v"));
            row->addWidget(m_newDegree[d]);
        }
        auto* apply = new QPushButton(tr("Set"), body);
        apply->setToolTip(tr("Give the net these degrees with clamped uniform knots (changes the "
                             "shape; refused when the net cannot carry the degree)"));
        row->addWidget(apply);
        form->addRow(tr("Set degrees"), row);
        connect(apply, &QPushButton::clicked, this,
                [this] { setDegrees(m_newDegree[0]->value(), m_newDegree[1]->value()); });
    }
    m_diffuse = new QPushButton(body);
    m_diffuse->setToolTip(tr("Diffuse colour"));
    m_specular = new QPushButton(body);
    m_specular->setToolTip(tr("Specular colour"));
    m_exponent = new QDoubleSpinBox(body);
    m_exponent->setRange(0, 10000);
    m_exponent->setToolTip(tr("Phong exponent: larger is a tighter highlight"));
    m_reflectance = new QDoubleSpinBox(body);
    m_reflectance->setRange(0, 1);
    m_reflectance->setSingleStep(0.05);
    m_reflectance->setToolTip(tr("Mirror reflectance (ray tracer only)"));
    form->addRow(tr("Diffuse"), m_diffuse);
    form->addRow(tr("Specular"), m_specular);
    form->addRow(tr("Exponent"), m_exponent);
    form->addRow(tr("Reflectance"), m_reflectance);
    setWidget(body);

    auto pickColour = [this](bool diffuse) {
        const auto* p = m_document->patch(m_document->currentPatch());
        if (!p)
            return;
        const QColor initial = toColor(diffuse ? p->material.diffuse : p->material.specular);
        const QColor c = QColorDialog::getColor(
            initial, this, diffuse ? tr("Diffuse colour") : tr("Specular colour"));
        if (!c.isValid())
            return;
        const glm::dvec3 value(c.redF(), c.greenF(), c.blueF());
        editMaterial(diffuse ? tr("Diffuse colour") : tr("Specular colour"),
                     [&](core::Material& m) { (diffuse ? m.diffuse : m.specular) = value; });
    };
    connect(m_diffuse, &QPushButton::clicked, this, [pickColour] { pickColour(true); });
    connect(m_specular, &QPushButton::clicked, this, [pickColour] { pickColour(false); });
    connect(m_exponent, &QDoubleSpinBox::editingFinished, this, [this] {
        const double v = m_exponent->value();
        editMaterial(tr("Exponent"), [v](core::Material& m) { m.phongExponent = v; });
    });
    connect(m_reflectance, &QDoubleSpinBox::editingFinished, this, [this] {
        const double v = m_reflectance->value();
        editMaterial(tr("Reflectance"), [v](core::Material& m) { m.reflectance = v; });
    });
    connect(m_document, &editor::Document::selectionChanged, this, &PropertiesDock::refresh);
    connect(m_document, &editor::Document::patchChanged, this, &PropertiesDock::refresh);
    connect(m_document, &editor::Document::curveChanged, this, &PropertiesDock::refresh);
    connect(m_document, &editor::Document::materialChanged, this, &PropertiesDock::refresh);
    connect(m_document, &editor::Document::structureChanged, this, &PropertiesDock::refresh);
    connect(m_document, &editor::Document::sceneReset, this, &PropertiesDock::refresh);
    refresh();
}

void PropertiesDock::refresh() {
    m_updating = true;
    const auto* p = m_document->patch(m_document->currentPatch());
    widget()->setEnabled(p != nullptr);
    if (p) {
        const auto& s = p->surface;
        m_summary->setText(tr("<b>%1</b><br>%2 x %3 control points%4")
                               .arg(QString::fromStdString(p->name).toHtmlEscaped())
                               .arg(s.count(core::ParamDir::U))
                               .arg(s.count(core::ParamDir::V))
                               .arg(s.isRational() ? tr(", rational") : QString()));
        for (core::ParamDir dir : {core::ParamDir::U, core::ParamDir::V}) {
            m_degree[core::index(dir)]->setText(QString::number(s.degree(dir)));
            m_raise[core::index(dir)]->setEnabled(s.degree(dir) < core::kMaxDegree);
            m_newDegree[core::index(dir)]->setValue(s.degree(dir));
        }
        paintSwatch(m_diffuse, p->material.diffuse);
        paintSwatch(m_specular, p->material.specular);
        m_exponent->setValue(p->material.phongExponent);
        m_reflectance->setValue(p->material.reflectance);
    } else if (const auto* c = m_document->curve(m_document->currentCurve())) {
        // A curve in space: its degree can be raised (exactly, from the u row); no material.
        widget()->setEnabled(true);
        m_summary->setText(tr("<b>%1</b><br>curve, %2 control points%3")
                               .arg(QString::fromStdString(c->name).toHtmlEscaped())
                               .arg(c->curve.points().size())
                               .arg(c->curve.isRational() ? tr(", rational") : QString()));
        m_degree[0]->setText(QString::number(c->curve.degree()));
        m_degree[1]->setText(QStringLiteral("–"));
        m_raise[0]->setEnabled(c->curve.degree() < core::kMaxDegree);
        m_raise[1]->setEnabled(false);
        for (QWidget* w : std::initializer_list<QWidget*>{m_newDegree[0], m_newDegree[1], m_diffuse,
                                                          m_specular, m_exponent, m_reflectance})
            w->setEnabled(false);
    } else {
        m_summary->setText(tr("No patch selected"));
    }
    if (p)
        for (QWidget* w : std::initializer_list<QWidget*>{m_newDegree[0], m_newDegree[1], m_diffuse,
                                                          m_specular, m_exponent, m_reflectance})
            w->setEnabled(true);
    m_updating = false;
}

void PropertiesDock::editMaterial(const QString& what,
                                  const std::function<void(core::Material&)>& change) {
    const auto* p = m_document->patch(m_document->currentPatch());
    if (m_updating || !p)
        return;
    core::Material m = p->material;
    change(m);
    (void)m_editor->setMaterial(p->id, m, what);
}

void PropertiesDock::raiseDegree(core::ParamDir dir) {
    if (!m_document->currentPatch() && m_document->currentCurve()) {
        (void)m_editor->raiseCurveDegree(m_document->currentCurve());
        return;
    }
    (void)m_editor->raiseDegree(m_document->currentPatch(), dir);
}

void PropertiesDock::setDegrees(int du, int dv) {
    (void)m_editor->setDegrees(m_document->currentPatch(), du, dv);
}

} // namespace ui
