#pragma once
// Create > Plane/Sphere/Cylinder/Cone/Torus: sizes and placement (centre or base, axis) of an
// exact primitive (modeling/Primitives.h), defaulting to the active view's target.
#include "patchwork/core/BSplineSurface.h"

#include <QDialog>

#include <array>

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace ui {

class PrimitiveDialog : public QDialog {
    Q_OBJECT
public:
    enum class Kind { Plane, Sphere, Cylinder, Cone, Torus };
    PrimitiveDialog(Kind kind, const glm::dvec3& centre, double size, QWidget* parent = nullptr);

    Kind kind() const { return m_kind; }
    QString name() const; // "Sphere", ...
    // The values by role: first size (radius, major radius, base radius, width), second size
    // (minor radius, top radius, length), height; axis 0..2 = x, y, z.
    void setValues(const glm::dvec3& centre, int axis, double first, double second, double height);
    // Why the values make no surface, or empty.
    QString problem() const;
    core::BSplineSurface surface() const;

private:
    void validate();

    Kind m_kind;
    std::array<QDoubleSpinBox*, 3> m_centre{};
    QComboBox* m_axis;
    QDoubleSpinBox *m_first, *m_second, *m_height;
    QLabel* m_problem;
};

} // namespace ui
