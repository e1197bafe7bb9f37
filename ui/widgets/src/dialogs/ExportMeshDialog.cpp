#include "patchwork/ui/dialogs/ExportMeshDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QRadioButton>
#include <QSpinBox>

#include <cmath>

namespace ui {

ExportMeshDialog::ExportMeshDialog(bool haveSelection, double sceneSize, QWidget* parent)
    : QDialog(parent) {
    setWindowTitle(tr("Export Mesh"));
    auto* form = new QFormLayout(this);
    m_method = new QComboBox(this);
    m_method->addItem(tr("Adaptive (chordal tolerance)"));
    m_method->addItem(tr("Uniform (steps per knot span)"));
    m_level = new QSpinBox(this);
    m_level->setRange(1, 256);
    m_level->setValue(8);
    m_tolerance = new QDoubleSpinBox(this);
    m_tolerance->setDecimals(6);
    m_tolerance->setRange(1e-6, 1e6);
    m_tolerance->setValue(std::max(1e-6, 1e-3 * sceneSize));
    m_tolerance->setToolTip(tr("Largest distance allowed between mesh and surface, measured"));
    m_normals = new QCheckBox(tr("Vertex normals (from the exact partials)"), this);
    m_normals->setChecked(true);
    m_selection = new QRadioButton(tr("Selected patch"), this);
    auto* whole = new QRadioButton(tr("Whole scene"), this);
    whole->setChecked(true);
    m_selection->setEnabled(haveSelection);
    form->addRow(tr("Tessellation"), m_method);
    form->addRow(tr("Tolerance"), m_tolerance);
    form->addRow(tr("Steps per span"), m_level);
    form->addRow(m_normals);
    form->addRow(tr("Export"), whole);
    form->addRow(QString(), m_selection);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto sync = [this] {
        m_tolerance->setEnabled(m_method->currentIndex() == 0);
        m_level->setEnabled(m_method->currentIndex() == 1);
    };
    connect(m_method, &QComboBox::currentIndexChanged, this, sync);
    sync();
}

io::ExportOptions ExportMeshDialog::options(int currentPatch) const {
    io::ExportOptions o;
    if (m_method->currentIndex() == 0)
        o.tolerance = m_tolerance->value();
    o.level = m_level->value();
    o.normals = m_normals->isChecked();
    if (m_selection->isChecked() && currentPatch >= 0)
        o.patches = {currentPatch};
    return o;
}

} // namespace ui
