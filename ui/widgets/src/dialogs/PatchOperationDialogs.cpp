#include "patchwork/ui/dialogs/PatchOperationDialogs.h"

#include "common/WidgetHelpers.h"

#include "patchwork/modeling/PatchOperations.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/KnotVector.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

#include <algorithm>

namespace ui {


SplitDialog::SplitDialog(const core::BSplineSurface& surface, QWidget* parent)
    : QDialog(parent), m_surface(surface) {
    setWindowTitle(tr("Split Patch"));
    auto* form = new QFormLayout(this);
    m_direction = new QComboBox(this);
    m_direction->addItems({tr("at a u parameter (cut across u)"), tr("at a v parameter (cut across v)")});
    form->addRow(tr("Split"), m_direction);
    m_parameter = new QDoubleSpinBox(this);
    m_parameter->setDecimals(6);
    form->addRow(tr("Parameter"), m_parameter);
    form->addRow(new QLabel(tr("Exact: knots inserted to full multiplicity; the two halves are "
                               "the surface."),
                            this));
    auto update = [this] {
        const auto [lo, hi] = m_surface.domain(direction());
        const double step = (hi - lo) * 1e-6;
        m_parameter->setRange(lo + step, hi - step);
        m_parameter->setSingleStep((hi - lo) / 20);
        m_parameter->setValue(0.5 * (lo + hi));
    };
    connect(m_direction, &QComboBox::currentIndexChanged, this, update);
    update();
    addOkCancel(this, form);
}

void SplitDialog::setSplit(core::ParamDir dir, double t) {
    m_direction->setCurrentIndex(core::index(dir));
    m_parameter->setValue(t);
}
core::ParamDir SplitDialog::direction() const {
    return m_direction->currentIndex() == 0 ? core::ParamDir::U : core::ParamDir::V;
}
double SplitDialog::parameter() const {
    return m_parameter->value();
}

RefineDialog::RefineDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Refine Patch"));
    auto* form = new QFormLayout(this);
    for (int d = 0; d < 2; ++d) {
        m_divisions[d] = new QSpinBox(this);
        m_divisions[d]->setRange(1, 16);
        m_divisions[d]->setValue(2);
        form->addRow(tr("Parts per knot span along %1").arg(d == 0 ? "u" : "v"), m_divisions[d]);
    }
    form->addRow(new QLabel(tr("Exact: knots inserted evenly inside every span."), this));
    addOkCancel(this, form);
}

int RefineDialog::divisions(core::ParamDir dir) const {
    return m_divisions[core::index(dir)]->value();
}

namespace {
QWidget* tripleRow(QWidget* parent, std::array<QDoubleSpinBox*, 3>& boxes, glm::dvec3 value) {
    auto* row = new QWidget(parent);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    for (int k = 0; k < 3; ++k) {
        boxes[size_t(k)] = new QDoubleSpinBox(row);
        boxes[size_t(k)]->setRange(-1e9, 1e9);
        boxes[size_t(k)]->setDecimals(6);
        boxes[size_t(k)]->setValue(value[k]);
        boxes[size_t(k)]->setPrefix(QStringLiteral("%1 ").arg(QChar("XYZ"[k])));
        layout->addWidget(boxes[size_t(k)]);
    }
    return row;
}
glm::dvec3 read(const std::array<QDoubleSpinBox*, 3>& b) {
    return b[0] ? glm::dvec3(b[0]->value(), b[1]->value(), b[2]->value()) : glm::dvec3(0.0);
}
} // namespace

CurveToolDialog::CurveToolDialog(editor::Editor::SurfaceTool tool, QWidget* parent) : QDialog(parent) {
    using Tool = editor::Editor::SurfaceTool;
    const editor::Editor::SurfaceToolParameters defaults;
    auto* form = new QFormLayout(this);
    switch (tool) {
    case Tool::Extrude:
        setWindowTitle(tr("Extrude Curve"));
        form->addRow(tr("Along"), tripleRow(this, m_vector, defaults.vector));
        break;
    case Tool::Revolve:
        setWindowTitle(tr("Revolve Curve"));
        form->addRow(tr("Axis through"), tripleRow(this, m_point, defaults.axisPoint));
        form->addRow(tr("Axis direction"), tripleRow(this, m_axis, defaults.axis));
        m_degrees = new QDoubleSpinBox(this);
        m_degrees->setRange(0.001, 360);
        m_degrees->setValue(defaults.degrees);
        m_degrees->setSuffix(tr(" degrees"));
        form->addRow(tr("Angle"), m_degrees);
        form->addRow(new QLabel(tr("Exact: rational circle arcs (a line makes a cone)."), this));
        break;
    default:
        setWindowTitle(tr("Sweep Curve"));
        m_sections = new QSpinBox(this);
        m_sections->setRange(0, 1000);
        m_sections->setSpecialValueText(tr("automatic (4 per rail span)"));
        form->addRow(tr("Sections"), m_sections);
        form->addRow(new QLabel(tr("The first picked curve is the profile, the second the rail.\n"
                                   "Not exact in general: the deviation is reported."),
                                this));
        break;
    }
    addOkCancel(this, form);
}

void CurveToolDialog::setParameters(const editor::Editor::SurfaceToolParameters& p) {
    auto write = [](std::array<QDoubleSpinBox*, 3>& b, glm::dvec3 v) {
        if (b[0])
            for (int k = 0; k < 3; ++k)
                b[size_t(k)]->setValue(v[k]);
    };
    write(m_vector, p.vector);
    write(m_point, p.axisPoint);
    write(m_axis, p.axis);
    if (m_degrees)
        m_degrees->setValue(p.degrees);
    if (m_sections)
        m_sections->setValue(p.sections);
}

editor::Editor::SurfaceToolParameters CurveToolDialog::parameters() const {
    editor::Editor::SurfaceToolParameters p;
    if (m_vector[0])
        p.vector = read(m_vector);
    if (m_point[0])
        p.axisPoint = read(m_point), p.axis = read(m_axis);
    if (m_degrees)
        p.degrees = m_degrees->value();
    if (m_sections)
        p.sections = m_sections->value();
    return p;
}

RebuildDialog::RebuildDialog(const core::BSplineSurface& surface, QWidget* parent)
    : QDialog(parent), m_surface(surface) {
    setWindowTitle(tr("Rebuild Patch"));
    auto* form = new QFormLayout(this);
    for (int d = 0; d < 2; ++d) {
        const auto dir = d == 0 ? core::ParamDir::U : core::ParamDir::V;
        m_degree[d] = new QSpinBox(this);
        m_degree[d]->setRange(1, core::kMaxDegree);
        m_degree[d]->setValue(std::min(3, surface.degree(dir)));
        m_count[d] = new QSpinBox(this);
        m_count[d]->setRange(2, 512);
        m_count[d]->setValue(surface.count(dir));
        const QString axis = d == 0 ? "u" : "v";
        form->addRow(tr("Degree %1").arg(axis), m_degree[d]);
        form->addRow(tr("Control points along %1").arg(axis), m_count[d]);
        for (QSpinBox* box : {m_degree[d], m_count[d]})
            connect(box, &QSpinBox::valueChanged, this, [this] { m_measure.start(); });
    }
    m_result = new QLabel(this);
    m_result->setWordWrap(true);
    form->addRow(m_result);
    addOkCancel(this, form);
    m_measure.setSingleShot(true);
    m_measure.setInterval(150);
    connect(&m_measure, &QTimer::timeout, this, &RebuildDialog::measureNow);
    measureNow();
}

void RebuildDialog::setTarget(int degreeU, int degreeV, int countU, int countV) {
    m_degree[0]->setValue(degreeU);
    m_degree[1]->setValue(degreeV);
    m_count[0]->setValue(countU);
    m_count[1]->setValue(countV);
    measureNow();
}

int RebuildDialog::degree(core::ParamDir dir) const {
    return m_degree[core::index(dir)]->value();
}
int RebuildDialog::count(core::ParamDir dir) const {
    return m_count[core::index(dir)]->value();
}

void RebuildDialog::measureNow() {
    m_measure.stop();
    auto* ok = findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    try {
        const modeling::Rebuilt r =
            modeling::rebuild(m_surface, degree(core::ParamDir::U), degree(core::ParamDir::V),
                              count(core::ParamDir::U), count(core::ParamDir::V));
        m_deviation = r.maxDeviation;
        m_result->setText(r.bounded ? tr("Largest deviation from the original: at most %1 "
                                         "(a bound, from the exact difference)")
                                          .arg(r.maxDeviation, 0, 'g', 3)
                                    : tr("Largest deviation from the original: %1 (measured "
                                         "on a dense grid; the original is rational)")
                                          .arg(r.maxDeviation, 0, 'g', 3));
        m_result->setStyleSheet({});
        ok->setEnabled(true);
    } catch (const core::Error& e) {
        m_deviation = -1;
        m_result->setText(QString::fromStdString(e.message()));
        m_result->setStyleSheet("color: #e07050;");
        ok->setEnabled(false);
    }
}

} // namespace ui
