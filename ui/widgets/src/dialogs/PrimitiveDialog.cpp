#include "patchwork/ui/dialogs/PrimitiveDialog.h"

#include "common/WidgetHelpers.h"

#include "patchwork/modeling/Primitives.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace ui {

namespace {
QDoubleSpinBox* number(QWidget* parent, double value, double lo) {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(lo, 1e9);
    box->setDecimals(6);
    box->setValue(value);
    return box;
}
} // namespace

PrimitiveDialog::PrimitiveDialog(Kind kind, const glm::dvec3& centre, double size, QWidget* parent)
    : QDialog(parent), m_kind(kind) {
    setWindowTitle(tr("New %1").arg(name()));
    auto* form = new QFormLayout(this);
    auto* row = new QWidget(this);
    auto* rowLayout = new QHBoxLayout(row);
    rowLayout->setContentsMargins(0, 0, 0, 0);
    for (int k = 0; k < 3; ++k) {
        m_centre[size_t(k)] = number(row, centre[k], -1e9);
        m_centre[size_t(k)]->setPrefix(QStringLiteral("%1 ").arg(QChar("XYZ"[k])));
        rowLayout->addWidget(m_centre[size_t(k)]);
    }
    const bool based = kind == Kind::Cylinder || kind == Kind::Cone;
    form->addRow(kind == Kind::Plane ? tr("Corner") : based ? tr("Base centre") : tr("Centre"), row);
    m_axis = new QComboBox(this);
    m_axis->addItems({tr("X"), tr("Y"), tr("Z")});
    m_axis->setCurrentIndex(2);
    form->addRow(kind == Kind::Plane ? tr("Normal") : tr("Axis"), m_axis);
    m_axis->setEnabled(kind != Kind::Sphere); // poles on z, like every s3d sphere
    m_first = number(this, size, 0.0);
    m_second = number(this, kind == Kind::Torus ? size / 4 : kind == Kind::Cone ? 0.0 : size, 0.0);
    m_height = number(this, 2 * size, 0.0);
    switch (kind) {
    case Kind::Plane:
        form->addRow(tr("Width"), m_first);
        form->addRow(tr("Length"), m_second);
        break;
    case Kind::Sphere:
        form->addRow(tr("Radius"), m_first);
        break;
    case Kind::Cylinder:
        form->addRow(tr("Radius"), m_first);
        form->addRow(tr("Height"), m_height);
        break;
    case Kind::Cone:
        form->addRow(tr("Base radius"), m_first);
        form->addRow(tr("Top radius"), m_second);
        form->addRow(tr("Height"), m_height);
        break;
    case Kind::Torus:
        form->addRow(tr("Major radius"), m_first);
        form->addRow(tr("Minor radius"), m_second);
        break;
    }
    m_problem = new QLabel(this);
    m_problem->setStyleSheet("color: #e07050;");
    form->addRow(m_problem);
    addOkCancel(this, form);
    for (QDoubleSpinBox* box : {m_first, m_second, m_height})
        connect(box, &QDoubleSpinBox::valueChanged, this, &PrimitiveDialog::validate);
    validate();
}

QString PrimitiveDialog::name() const {
    switch (m_kind) {
    case Kind::Plane:
        return tr("Plane");
    case Kind::Sphere:
        return tr("Sphere");
    case Kind::Cylinder:
        return tr("Cylinder");
    case Kind::Cone:
        return tr("Cone");
    case Kind::Torus:
        break;
    }
    return tr("Torus");
}

void PrimitiveDialog::setValues(const glm::dvec3& centre, int axis, double first, double second,
                                double height) {
    for (int k = 0; k < 3; ++k)
        m_centre[size_t(k)]->setValue(centre[k]);
    m_axis->setCurrentIndex(axis);
    m_first->setValue(first);
    m_second->setValue(second);
    m_height->setValue(height);
}

QString PrimitiveDialog::problem() const {
    const double a = m_first->value(), b = m_second->value(), h = m_height->value();
    switch (m_kind) {
    case Kind::Plane:
        return a > 0 && b > 0 ? QString() : tr("A plane needs a width and a length above 0");
    case Kind::Sphere:
        return a > 0 ? QString() : tr("A sphere needs a radius above 0");
    case Kind::Cylinder:
        return a > 0 && h > 0 ? QString() : tr("A cylinder needs a radius and a height above 0");
    case Kind::Cone:
        if (!(h > 0))
            return tr("A cone needs a height above 0");
        return a > 0 || b > 0 ? QString() : tr("A cone needs one radius above 0");
    case Kind::Torus:
        if (!(a > 0 && b > 0))
            return tr("A torus needs both radii above 0");
        return b < a ? QString()
                     : tr("The minor radius must be below the major one (else the torus passes "
                          "through itself)");
    }
    return {};
}

void PrimitiveDialog::validate() {
    const QString p = problem();
    m_problem->setText(p);
    if (auto* box = findChild<QDialogButtonBox*>())
        box->button(QDialogButtonBox::Ok)->setEnabled(p.isEmpty());
}

core::BSplineSurface PrimitiveDialog::surface() const {
    const glm::dvec3 c(m_centre[0]->value(), m_centre[1]->value(), m_centre[2]->value());
    glm::dvec3 axis(0.0), x(0.0), y(0.0);
    const int k = m_axis->currentIndex();
    axis[k] = 1, x[(k + 1) % 3] = 1, y[(k + 2) % 3] = 1;
    const double a = m_first->value(), b = m_second->value(), h = m_height->value();
    switch (m_kind) {
    case Kind::Plane:
        return modeling::plane(c, a * x, b * y);
    case Kind::Sphere:
        return modeling::sphere(c, a);
    case Kind::Cylinder:
        return modeling::cylinder(c, axis, a, h);
    case Kind::Cone:
        return modeling::cone(c, axis, a, b, h);
    case Kind::Torus:
        break;
    }
    return modeling::torus(c, axis, a, b);
}

} // namespace ui
