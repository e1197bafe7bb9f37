#pragma once
// Edit > Transform (Ctrl+T): move, rotate, scale or mirror by typed values about a pivot
// (the selection's centre, the origin or a point), optionally as a copy. The map is built by
// modeling/Transform.h; the editor applies it as one undo step.
#include <QDialog>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <array>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QStackedWidget;

namespace ui {

class TransformDialog : public QDialog {
    Q_OBJECT
public:
    enum class Operation { Move, Rotate, Scale, Mirror };
    enum class Pivot { SelectionCentre, Origin, Point };

    // `target` says what is transformed ("3 control points of Tile 0,0"); copies only make
    // sense for whole patches.
    TransformDialog(const QString& target, const glm::dvec3& selectionCentre, bool patches,
                    QWidget* parent = nullptr);

    void setOperation(Operation op);
    Operation operation() const;
    void setVector(const glm::dvec3& v); // move offset or scale factors, per operation
    void setRotation(int axis, double degrees); // axis 0, 1, 2 = x, y, z
    void setMirrorPlane(int normalAxis);        // 0: the YZ plane, 1: XZ, 2: XY
    void setPivot(Pivot pivot, const glm::dvec3& point = glm::dvec3(0.0));
    void setCopy(bool copy);
    bool copy() const;

    glm::dmat4 matrix() const;
    QString description() const; // the undo step's text

private:
    glm::dvec3 pivot() const;

    glm::dvec3 m_selectionCentre;
    QComboBox* m_operation;
    QStackedWidget* m_pages;
    std::array<QDoubleSpinBox*, 3> m_offset{}, m_factors{}, m_pivotPoint{};
    QComboBox* m_rotationAxis;
    QDoubleSpinBox* m_angle;
    QComboBox* m_mirrorPlane;
    QComboBox* m_pivot;
    QCheckBox* m_copy;
};

} // namespace ui
