#pragma once
// Degrees (with exact raise) and material of the current patch.
#include "patchwork/core/KnotVector.h"
#include "patchwork/core/Scene.h"

#include <QDockWidget>

#include <functional>

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace editor {
class Document;
class Editor;
} // namespace editor

namespace ui {

class PropertiesDock : public QDockWidget {
    Q_OBJECT
public:
    explicit PropertiesDock(editor::Editor* editor, QWidget* parent = nullptr);
    void raiseDegree(core::ParamDir dir);
    // Not exact: new degrees with clamped uniform knots on the same net; refused when the net
    // cannot carry them.
    void setDegrees(int du, int dv);

private:
    void refresh();
    void editMaterial(const QString& what, const std::function<void(core::Material&)>& change);
    editor::Editor* m_editor;
    editor::Document* m_document;
    QLabel* m_summary;
    QLabel* m_degree[2];
    QPushButton* m_raise[2];
    QSpinBox* m_newDegree[2];
    QPushButton* m_diffuse;
    QPushButton* m_specular;
    QDoubleSpinBox* m_exponent;
    QDoubleSpinBox* m_reflectance;
    bool m_updating = false;
};

} // namespace ui
