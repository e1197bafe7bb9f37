#pragma once
// File > Export Mesh: tessellation method and level or tolerance, normals, selection or scene.
#include "patchwork/io/MeshExport.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QRadioButton;
class QSpinBox;

namespace ui {

class ExportMeshDialog : public QDialog {
    Q_OBJECT
public:
    ExportMeshDialog(bool haveSelection, double sceneSize, QWidget* parent = nullptr);
    // Options as chosen; `currentPatch` is used when "selected patch" is chosen.
    io::ExportOptions options(int currentPatch) const;

private:
    QComboBox* m_method;
    QSpinBox* m_level;
    QDoubleSpinBox* m_tolerance;
    QCheckBox* m_normals;
    QRadioButton* m_selection;
};

} // namespace ui
