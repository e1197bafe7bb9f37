#pragma once
// The small dialogs of the Surface menu: where to split, how finely to refine, and what to
// rebuild to, with the rebuild's deviation shown before the user accepts.
#include "patchwork/core/BSplineSurface.h"
#include "patchwork/editor/Editor.h"

#include <array>

#include <QDialog>
#include <QTimer>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace ui {

class SplitDialog : public QDialog {
    Q_OBJECT
public:
    SplitDialog(const core::BSplineSurface& surface, QWidget* parent = nullptr);
    void setSplit(core::ParamDir dir, double t);
    core::ParamDir direction() const;
    double parameter() const;

private:
    core::BSplineSurface m_surface;
    QComboBox* m_direction;
    QDoubleSpinBox* m_parameter;
};

class RefineDialog : public QDialog {
    Q_OBJECT
public:
    explicit RefineDialog(QWidget* parent = nullptr);
    int divisions(core::ParamDir dir) const;

private:
    QSpinBox* m_divisions[2];
};

// The values of a surface tool on curves: the extrusion vector; the axis and angle of a
// revolution; the sections of a sweep.
class CurveToolDialog : public QDialog {
    Q_OBJECT
public:
    CurveToolDialog(editor::Editor::SurfaceTool tool, QWidget* parent = nullptr);
    void setParameters(const editor::Editor::SurfaceToolParameters& p);
    editor::Editor::SurfaceToolParameters parameters() const;

private:
    std::array<QDoubleSpinBox*, 3> m_vector{}, m_point{}, m_axis{};
    QDoubleSpinBox* m_degrees = nullptr;
    QSpinBox* m_sections = nullptr;
};

class RebuildDialog : public QDialog {
    Q_OBJECT
public:
    RebuildDialog(const core::BSplineSurface& surface, QWidget* parent = nullptr);
    void setTarget(int degreeU, int degreeV, int countU, int countV);
    int degree(core::ParamDir dir) const;
    int count(core::ParamDir dir) const;
    // The deviation of the rebuild as now set (measured when the values change), or < 0 when
    // the values make no surface; the label says which.
    double deviation() const { return m_deviation; }
    void measureNow();

private:
    core::BSplineSurface m_surface;
    QSpinBox *m_degree[2], *m_count[2];
    QLabel* m_result;
    QTimer m_measure; // values typed in a burst measure once
    double m_deviation = -1;
};

} // namespace ui
