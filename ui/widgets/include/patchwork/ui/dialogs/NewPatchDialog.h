#pragma once
// Degrees, control-point counts and size of a new flat patch.
#include "patchwork/core/BSplineSurface.h"

#include <QDialog>

class QDoubleSpinBox;
class QSpinBox;
class QLabel;

namespace ui {

class NewPatchDialog : public QDialog {
    Q_OBJECT
public:
    explicit NewPatchDialog(QWidget* parent = nullptr);
    // A flat grid in the plane z = centre.z, centred at `centre`, clamped uniform knots.
    core::BSplineSurface surface(const glm::dvec3& centre) const;

private:
    void validateInput();
    QSpinBox* m_degree[2];
    QSpinBox* m_count[2];
    QDoubleSpinBox* m_size;
    QLabel* m_problem;
};

} // namespace ui
