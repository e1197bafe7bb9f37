#include "patchwork/ui/dialogs/TransformDialog.h"

#include "common/WidgetHelpers.h"

#include "patchwork/modeling/Transform.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QStackedWidget>

namespace ui {

namespace {

QDoubleSpinBox* number(QWidget* parent, double value, double lo = -1e9, double hi = 1e9) {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(lo, hi);
    box->setDecimals(6);
    box->setValue(value);
    return box;
}

// Three boxes in a row, named x, y, z for tests and for the user.
QWidget* triple(QWidget* parent, std::array<QDoubleSpinBox*, 3>& boxes, double value,
                const QString& name) {
    auto* row = new QWidget(parent);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    for (int k = 0; k < 3; ++k) {
        boxes[size_t(k)] = number(row, value);
        boxes[size_t(k)]->setObjectName(name + QChar("xyz"[k]));
        boxes[size_t(k)]->setPrefix(QStringLiteral("%1 ").arg(QChar("XYZ"[k])));
        layout->addWidget(boxes[size_t(k)]);
    }
    return row;
}

const char* kAxes[] = {"X", "Y", "Z"};

} // namespace

TransformDialog::TransformDialog(const QString& target, const glm::dvec3& selectionCentre,
                                 bool patches, QWidget* parent)
    : QDialog(parent), m_selectionCentre(selectionCentre) {
    setWindowTitle(tr("Transform"));
    auto* form = new QFormLayout(this);
    form->addRow(new QLabel(tr("Transforms %1").arg(target), this));
    m_operation = new QComboBox(this);
    m_operation->addItems({tr("Move"), tr("Rotate"), tr("Scale"), tr("Mirror")});
    form->addRow(tr("Operation"), m_operation);

    m_pages = new QStackedWidget(this);
    m_pages->addWidget(triple(this, m_offset, 0.0, "offset"));
    auto* rotate = new QWidget(this);
    auto* rotateLayout = new QHBoxLayout(rotate);
    rotateLayout->setContentsMargins(0, 0, 0, 0);
    m_angle = number(rotate, 90.0, -36000, 36000);
    m_angle->setSuffix(tr(" degrees"));
    m_rotationAxis = new QComboBox(rotate);
    for (const char* a : kAxes)
        m_rotationAxis->addItem(tr("about %1").arg(a));
    m_rotationAxis->setCurrentIndex(2);
    rotateLayout->addWidget(m_angle);
    rotateLayout->addWidget(m_rotationAxis);
    m_pages->addWidget(rotate);
    m_pages->addWidget(triple(this, m_factors, 1.0, "factor"));
    m_mirrorPlane = new QComboBox(this);
    m_mirrorPlane->addItems({tr("in the YZ plane (x flips)"), tr("in the XZ plane (y flips)"),
                             tr("in the XY plane (z flips)")});
    m_pages->addWidget(m_mirrorPlane);
    form->addRow(tr("Values"), m_pages);
    connect(m_operation, &QComboBox::currentIndexChanged, m_pages, &QStackedWidget::setCurrentIndex);

    m_pivot = new QComboBox(this);
    m_pivot->addItems({tr("Selection centre (%1, %2, %3)")
                           .arg(selectionCentre.x, 0, 'g', 5)
                           .arg(selectionCentre.y, 0, 'g', 5)
                           .arg(selectionCentre.z, 0, 'g', 5),
                       tr("Origin"), tr("Point")});
    form->addRow(tr("Pivot"), m_pivot);
    QWidget* point = triple(this, m_pivotPoint, 0.0, "pivot");
    form->addRow(QString(), point);
    point->setEnabled(false);
    connect(m_pivot, &QComboBox::currentIndexChanged, point,
            [point](int index) { point->setEnabled(index == int(Pivot::Point)); });

    m_copy = new QCheckBox(tr("Transform a copy (duplicate), keep the original"), this);
    m_copy->setEnabled(patches);
    form->addRow(m_copy);
    addOkCancel(this, form);
}

void TransformDialog::setOperation(Operation op) {
    m_operation->setCurrentIndex(int(op));
}
TransformDialog::Operation TransformDialog::operation() const {
    return Operation(m_operation->currentIndex());
}
void TransformDialog::setVector(const glm::dvec3& v) {
    auto& boxes = operation() == Operation::Scale ? m_factors : m_offset;
    for (int k = 0; k < 3; ++k)
        boxes[size_t(k)]->setValue(v[k]);
}
void TransformDialog::setRotation(int axis, double degrees) {
    m_rotationAxis->setCurrentIndex(axis);
    m_angle->setValue(degrees);
}
void TransformDialog::setMirrorPlane(int normalAxis) {
    m_mirrorPlane->setCurrentIndex(normalAxis);
}
void TransformDialog::setPivot(Pivot pivot, const glm::dvec3& point) {
    m_pivot->setCurrentIndex(int(pivot));
    for (int k = 0; k < 3; ++k)
        m_pivotPoint[size_t(k)]->setValue(point[k]);
}
void TransformDialog::setCopy(bool copy) {
    m_copy->setChecked(copy);
}
bool TransformDialog::copy() const {
    return m_copy->isEnabled() && m_copy->isChecked();
}

glm::dvec3 TransformDialog::pivot() const {
    switch (Pivot(m_pivot->currentIndex())) {
    case Pivot::SelectionCentre:
        return m_selectionCentre;
    case Pivot::Origin:
        return glm::dvec3(0.0);
    case Pivot::Point:
        break;
    }
    return {m_pivotPoint[0]->value(), m_pivotPoint[1]->value(), m_pivotPoint[2]->value()};
}

glm::dmat4 TransformDialog::matrix() const {
    auto read = [](const std::array<QDoubleSpinBox*, 3>& b) {
        return glm::dvec3(b[0]->value(), b[1]->value(), b[2]->value());
    };
    glm::dvec3 axis(0.0);
    switch (operation()) {
    case Operation::Move:
        return modeling::translation(read(m_offset));
    case Operation::Rotate:
        axis[m_rotationAxis->currentIndex()] = 1;
        return modeling::rotation(axis, m_angle->value(), pivot());
    case Operation::Scale:
        return modeling::scaling(read(m_factors), pivot());
    case Operation::Mirror:
        axis[m_mirrorPlane->currentIndex()] = 1;
        return modeling::mirror(axis, pivot());
    }
    return glm::dmat4(1.0);
}

QString TransformDialog::description() const {
    const QString copy = this->copy() ? tr(" (copy)") : QString();
    switch (operation()) {
    case Operation::Move:
        return tr("Move by (%1, %2, %3)%4")
            .arg(m_offset[0]->value())
            .arg(m_offset[1]->value())
            .arg(m_offset[2]->value())
            .arg(copy);
    case Operation::Rotate:
        return tr("Rotate %1 degrees about %2%3")
            .arg(m_angle->value())
            .arg(kAxes[m_rotationAxis->currentIndex()])
            .arg(copy);
    case Operation::Scale:
        return tr("Scale by (%1, %2, %3)%4")
            .arg(m_factors[0]->value())
            .arg(m_factors[1]->value())
            .arg(m_factors[2]->value())
            .arg(copy);
    case Operation::Mirror:
        return tr("Mirror %1%2").arg(m_mirrorPlane->currentText()).arg(copy);
    }
    return {};
}

} // namespace ui
