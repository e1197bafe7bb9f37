#include "patchwork/ui/dialogs/NewPatchDialog.h"

#include "common/WidgetHelpers.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

namespace ui {

NewPatchDialog::NewPatchDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("New Patch"));
    auto* form = new QFormLayout(this);
    for (int d = 0; d < 2; ++d) {
        const QString axis = d == 0 ? "u" : "v";
        m_degree[d] = new QSpinBox(this);
        m_degree[d]->setRange(core::kMinDegree, core::kMaxDegree);
        m_degree[d]->setValue(3);
        m_count[d] = new QSpinBox(this);
        m_count[d]->setRange(2, 64);
        m_count[d]->setValue(4);
        form->addRow(tr("Degree %1").arg(axis), m_degree[d]);
        form->addRow(tr("Control points along %1").arg(axis), m_count[d]);
        connect(m_degree[d], &QSpinBox::valueChanged, this, &NewPatchDialog::validateInput);
        connect(m_count[d], &QSpinBox::valueChanged, this, &NewPatchDialog::validateInput);
    }
    m_size = new QDoubleSpinBox(this);
    m_size->setRange(1e-3, 1e6);
    m_size->setValue(2.0);
    form->addRow(tr("Size"), m_size);
    m_problem = new QLabel(this);
    m_problem->setStyleSheet("color: #e07050;");
    form->addRow(m_problem);
    addOkCancel(this, form);
    validateInput();
}

void NewPatchDialog::validateInput() {
    QString problem;
    for (int d = 0; d < 2; ++d)
        if (m_count[d]->value() < m_degree[d]->value() + 1)
            problem = tr("%1 control points along %2 cannot carry degree %3 (needs %4)")
                          .arg(m_count[d]->value())
                          .arg(d == 0 ? "u" : "v")
                          .arg(m_degree[d]->value())
                          .arg(m_degree[d]->value() + 1);
    m_problem->setText(problem);
    if (auto* box = findChild<QDialogButtonBox*>())
        box->button(QDialogButtonBox::Ok)->setEnabled(problem.isEmpty());
}

core::BSplineSurface NewPatchDialog::surface(const glm::dvec3& centre) const {
    core::SurfaceData d;
    for (int k = 0; k < 2; ++k) {
        d.degree[k] = m_degree[k]->value();
        d.count[k] = m_count[k]->value();
        d.knots[k] = core::clampedUniformKnots(d.degree[k], d.count[k]);
    }
    const double size = m_size->value();
    for (int j = 0; j < d.count[1]; ++j)
        for (int i = 0; i < d.count[0]; ++i)
            d.points.push_back(centre + glm::dvec3(size * (double(i) / (d.count[0] - 1) - 0.5),
                                                   size * (double(j) / (d.count[1] - 1) - 0.5),
                                                   0.0));
    return core::BSplineSurface(std::move(d));
}

} // namespace ui
