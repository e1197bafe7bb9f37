#pragma once
// The editor's dock widgets: scene list, control points, knots, properties.
#include "ui/Document.h"

#include <QDockWidget>

class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;
class QTableView;

namespace ui {

class ControlPointModel;
class KnotModel;

// Patches and meshes: select, rename (double-click), show/hide (check box), delete, duplicate.
class SceneDock : public QDockWidget {
    Q_OBJECT
public:
    explicit SceneDock(Document* document, QWidget* parent = nullptr);
    QListWidget* list() const { return m_list; }

signals:
    void newPatchRequested();

private:
    void rebuild();
    void syncSelection();
    Document* m_document;
    QListWidget* m_list;
    bool m_updating = false;
};

// The current patch's control points; table and viewport selection follow each other.
class ControlPointDock : public QDockWidget {
    Q_OBJECT
public:
    explicit ControlPointDock(Document* document, QWidget* parent = nullptr);
    QTableView* table() const { return m_table; }
    ControlPointModel* model() const { return m_model; }

private:
    Document* m_document;
    ControlPointModel* m_model;
    QTableView* m_table;
    bool m_updating = false;
};

// Both knot vectors of the current patch, with exact knot insertion and presets.
class KnotDock : public QDockWidget {
    Q_OBJECT
public:
    explicit KnotDock(Document* document, QWidget* parent = nullptr);
    QTableView* table(core::ParamDir dir) const { return m_tables[core::index(dir)]; }
    QDoubleSpinBox* insertValue(core::ParamDir dir) const { return m_values[core::index(dir)]; }
    QPushButton* insertButton(core::ParamDir dir) const { return m_insert[core::index(dir)]; }

    // The actions behind the buttons (refused edits report their reason to the document).
    void insertKnot(core::ParamDir dir, double value);
    void applyPreset(core::ParamDir dir, bool clamped);

private:
    Document* m_document;
    QTableView* m_tables[2];
    QDoubleSpinBox* m_values[2];
    QPushButton* m_insert[2];
};

// Degrees (with exact raise) and material of the current patch.
class PropertiesDock : public QDockWidget {
    Q_OBJECT
public:
    explicit PropertiesDock(Document* document, QWidget* parent = nullptr);
    void raiseDegree(core::ParamDir dir);
    // Not exact: new degrees with clamped uniform knots on the same net; refused when the net
    // cannot carry them.
    void setDegrees(int du, int dv);

private:
    void refresh();
    void editMaterial(const QString& what, const std::function<void(core::Material&)>& change);
    Document* m_document;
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
