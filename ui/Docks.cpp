#include "Docks.h"

#include "ui/ControlPointModel.h"
#include "ui/KnotModel.h"
#include "ui/commands/SetSurfaceCommand.h"

#include "core/SurfaceEdits.h"

#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace ui {

namespace {

QTableView* makeTable(QAbstractItemModel* model, QWidget* parent) {
    auto* table = new QTableView(parent);
    table->setModel(model);
    table->verticalHeader()->hide();
    table->horizontalHeader()->setStretchLastSection(true);
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::AnyKeyPressed);
    return table;
}

QColor toColor(const glm::dvec3& c) {
    return QColor::fromRgbF(float(std::clamp(c.x, 0.0, 1.0)), float(std::clamp(c.y, 0.0, 1.0)),
                            float(std::clamp(c.z, 0.0, 1.0)));
}

void paintSwatch(QPushButton* button, const glm::dvec3& c) {
    button->setStyleSheet(
        QStringLiteral("background-color: %1; min-width: 3em;").arg(toColor(c).name()));
}

// Items of the scene list carry the object id and whether it is a patch.
constexpr int kIdRole = Qt::UserRole;
constexpr int kIsPatchRole = Qt::UserRole + 1;

} // namespace

// ---------------------------------------------------------------- SceneDock

SceneDock::SceneDock(Document* document, QWidget* parent)
    : QDockWidget(tr("Scene"), parent), m_document(document) {
    setObjectName("SceneDock");
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body);
    layout->setContentsMargins(2, 2, 2, 2);
    m_list = new QListWidget(body);
    m_list->setToolTip(tr("Patches and meshes. Check to show, double-click to rename."));
    layout->addWidget(m_list);
    auto* buttons = new QHBoxLayout;
    auto* add = new QPushButton(tr("New…"), body);
    add->setToolTip(tr("Add a flat patch at the view centre"));
    auto* duplicate = new QPushButton(tr("Duplicate"), body);
    duplicate->setToolTip(tr("Copy the selected patch"));
    auto* remove = new QPushButton(tr("Delete"), body);
    remove->setToolTip(tr("Delete the selected patch (Delete)"));
    buttons->addWidget(add);
    buttons->addWidget(duplicate);
    buttons->addWidget(remove);
    layout->addLayout(buttons);
    setWidget(body);

    connect(add, &QPushButton::clicked, this, &SceneDock::newPatchRequested);
    connect(duplicate, &QPushButton::clicked, this, [this] {
        const auto* p = m_document->patch(m_document->currentPatch());
        if (!p)
            return m_document->refuse(tr("Select a patch to duplicate"));
        core::PatchObject copy = *p;
        copy.id = 0;
        copy.name += " copy";
        m_document->undoStack()->push(
            new AddPatchCommand(m_document, m_document->patchIndex(p->id) + 1, copy,
                                tr("Duplicate %1").arg(QString::fromStdString(p->name))));
    });
    connect(remove, &QPushButton::clicked, this, [this] {
        if (!m_document->patch(m_document->currentPatch()))
            return m_document->refuse(tr("Select a patch to delete"));
        m_document->undoStack()->push(
            new RemovePatchCommand(m_document, m_document->currentPatch()));
    });
    connect(m_list, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        if (m_updating)
            return;
        const auto id = item->data(kIdRole).value<core::ObjectId>();
        m_document->setVisible(id, item->checkState() == Qt::Checked);
        if (item->data(kIsPatchRole).toBool()) {
            const QString name = item->text().trimmed();
            const auto* p = m_document->patch(id);
            if (p && !name.isEmpty() && name != QString::fromStdString(p->name))
                m_document->undoStack()->push(new RenamePatchCommand(m_document, id, name));
            else if (p && name.isEmpty())
                rebuild(); // an empty name is refused: put the old one back
        }
    });
    connect(m_list, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
        if (m_updating || !item || !item->data(kIsPatchRole).toBool())
            return;
        m_document->setCurrentPatch(item->data(kIdRole).value<core::ObjectId>());
    });
    connect(document, &Document::structureChanged, this, &SceneDock::rebuild);
    connect(document, &Document::sceneReset, this, &SceneDock::rebuild);
    connect(document, &Document::selectionChanged, this, &SceneDock::syncSelection);
    rebuild();
}

void SceneDock::rebuild() {
    m_updating = true;
    m_list->clear();
    for (const auto& p : m_document->scene().patches) {
        auto* item = new QListWidgetItem(QString::fromStdString(p.name), m_list);
        item->setData(kIdRole, QVariant::fromValue(p.id));
        item->setData(kIsPatchRole, true);
        item->setFlags(item->flags() | Qt::ItemIsEditable | Qt::ItemIsUserCheckable);
        item->setCheckState(m_document->isVisible(p.id) ? Qt::Checked : Qt::Unchecked);
        item->setToolTip(tr("Patch, degree %1 x %2, %3 x %4 control points")
                             .arg(p.surface.degree(core::ParamDir::U))
                             .arg(p.surface.degree(core::ParamDir::V))
                             .arg(p.surface.count(core::ParamDir::U))
                             .arg(p.surface.count(core::ParamDir::V)));
    }
    for (const auto& m : m_document->scene().meshes) {
        auto* item = new QListWidgetItem(QString::fromStdString(m.name), m_list);
        item->setData(kIdRole, QVariant::fromValue(m.id));
        item->setData(kIsPatchRole, false);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(m_document->isVisible(m.id) ? Qt::Checked : Qt::Unchecked);
        item->setForeground(QColor(150, 150, 160));
        item->setToolTip(tr("Mesh, %n face(s)", nullptr, int(m.mesh.faceSizes.size())));
    }
    m_updating = false;
    syncSelection();
}

void SceneDock::syncSelection() {
    m_updating = true;
    for (int r = 0; r < m_list->count(); ++r) {
        auto* item = m_list->item(r);
        if (item->data(kIsPatchRole).toBool() &&
            item->data(kIdRole).value<core::ObjectId>() == m_document->currentPatch())
            m_list->setCurrentItem(item);
    }
    m_updating = false;
}

// ---------------------------------------------------------------- ControlPointDock

ControlPointDock::ControlPointDock(Document* document, QWidget* parent)
    : QDockWidget(tr("Control points"), parent), m_document(document) {
    setObjectName("ControlPointDock");
    m_model = new ControlPointModel(document, this);
    m_table = makeTable(m_model, this);
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_table->setToolTip(tr("Control points of the current patch. Edit x, y, z or w to move one."));
    setWidget(m_table);
    // Table selection -> document selection.
    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
        if (m_updating)
            return;
        std::vector<ControlPointRef> points;
        for (const QModelIndex& row : m_table->selectionModel()->selectedRows())
            points.push_back(m_model->pointAt(row.row()));
        m_updating = true;
        m_document->setSelectedPoints(points);
        m_updating = false;
    });
    // Document selection -> table selection.
    auto sync = [this] {
        if (m_updating)
            return;
        m_updating = true;
        QItemSelection selection;
        for (const auto& ref : m_document->selectedPoints()) {
            const int row = m_model->rowOf(ref);
            if (row >= 0)
                selection.select(m_model->index(row, 0),
                                 m_model->index(row, ControlPointModel::ColumnCount - 1));
        }
        m_table->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect);
        if (!selection.isEmpty())
            m_table->scrollTo(selection.indexes().first());
        m_updating = false;
    };
    connect(document, &Document::selectionChanged, this, sync);
    connect(m_model, &QAbstractItemModel::modelReset, this, sync);
}

// ---------------------------------------------------------------- KnotDock

KnotDock::KnotDock(Document* document, QWidget* parent)
    : QDockWidget(tr("Knots"), parent), m_document(document) {
    setObjectName("KnotDock");
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body); // u above v: the dock stays narrow
    layout->setContentsMargins(2, 2, 2, 2);
    for (core::ParamDir dir : {core::ParamDir::U, core::ParamDir::V}) {
        const int d = core::index(dir);
        const QString axis = QChar(core::name(dir));
        auto* column = new QVBoxLayout;
        column->addWidget(new QLabel(tr("Knot vector %1").arg(axis), body));
        m_tables[d] = makeTable(new KnotModel(document, dir, this), body);
        m_tables[d]->setToolTip(tr("Double-click a value to edit it; the vector must stay "
                                   "non-decreasing"));
        column->addWidget(m_tables[d]);
        auto* row = new QHBoxLayout;
        m_values[d] = new QDoubleSpinBox(body);
        m_values[d]->setDecimals(6);
        m_values[d]->setRange(-1e9, 1e9);
        m_values[d]->setSingleStep(0.05);
        m_values[d]->setToolTip(tr("Parameter value of the knot to insert along %1").arg(axis));
        m_insert[d] = new QPushButton(tr("Insert"), body);
        m_insert[d]->setToolTip(tr("Insert the knot exactly (the surface does not change)"));
        row->addWidget(m_values[d]);
        row->addWidget(m_insert[d]);
        column->addLayout(row);
        auto* presets = new QHBoxLayout;
        auto* clampedButton = new QPushButton(tr("Clamped uniform"), body);
        clampedButton->setToolTip(tr("Replace knots %1 with a clamped uniform vector (changes "
                                     "the shape)")
                                      .arg(axis));
        auto* uniformButton = new QPushButton(tr("Uniform"), body);
        uniformButton->setToolTip(tr("Replace knots %1 with a uniform, unclamped vector "
                                     "(changes the shape)")
                                      .arg(axis));
        presets->addWidget(clampedButton);
        presets->addWidget(uniformButton);
        column->addLayout(presets);
        layout->addLayout(column);
        connect(m_insert[d], &QPushButton::clicked, this,
                [this, dir, d] { insertKnot(dir, m_values[d]->value()); });
        connect(clampedButton, &QPushButton::clicked, this,
                [this, dir] { applyPreset(dir, true); });
        connect(uniformButton, &QPushButton::clicked, this,
                [this, dir] { applyPreset(dir, false); });
    }
    setWidget(body);
    auto suggest = [this] { // propose the middle of the widest span
        const auto* p = m_document->patch(m_document->currentPatch());
        if (!p)
            return;
        for (core::ParamDir dir : {core::ParamDir::U, core::ParamDir::V}) {
            const auto& k = p->surface.knots(dir);
            const auto [lo, hi] = p->surface.domain(dir);
            double best = 0.5 * (lo + hi), width = 0;
            for (size_t i = 0; i + 1 < k.size(); ++i)
                if (k[i] >= lo && k[i + 1] <= hi && k[i + 1] - k[i] > width) {
                    width = k[i + 1] - k[i];
                    best = 0.5 * (k[i] + k[i + 1]);
                }
            m_values[core::index(dir)]->setValue(best);
        }
    };
    connect(document, &Document::selectionChanged, this, suggest);
    connect(document, &Document::patchChanged, this, suggest);
    connect(document, &Document::sceneReset, this, suggest);
}

void KnotDock::insertKnot(core::ParamDir dir, double value) {
    const auto* p = m_document->patch(m_document->currentPatch());
    if (!p)
        return m_document->refuse(tr("Select a patch to insert a knot into"));
    try {
        core::BSplineSurface s = core::insertKnot(p->surface, dir, value);
        m_document->undoStack()->push(new SetSurfaceCommand(
            m_document, p->id, std::move(s),
            tr("Insert knot %1 = %2").arg(QChar(core::name(dir))).arg(value)));
    } catch (const core::EditRefused& e) {
        m_document->refuse(tr("Refused: %1").arg(QString::fromStdString(e.what())));
    }
}

void KnotDock::applyPreset(core::ParamDir dir, bool clampedPreset) {
    const auto* p = m_document->patch(m_document->currentPatch());
    if (!p)
        return m_document->refuse(tr("Select a patch first"));
    core::SurfaceData data = p->surface.data();
    const int d = core::index(dir);
    data.knots[d] = clampedPreset ? core::clampedUniformKnots(data.degree[d], data.count[d])
                                  : core::uniformKnots(data.degree[d], data.count[d]);
    m_document->undoStack()->push(new SetSurfaceCommand(
        m_document, p->id, core::BSplineSurface(std::move(data)),
        (clampedPreset ? tr("Clamped uniform knots %1") : tr("Uniform knots %1"))
            .arg(QChar(core::name(dir)))));
}

// ---------------------------------------------------------------- PropertiesDock

PropertiesDock::PropertiesDock(Document* document, QWidget* parent)
    : QDockWidget(tr("Properties"), parent), m_document(document) {
    setObjectName("PropertiesDock");
    auto* body = new QWidget(this);
    auto* form = new QFormLayout(body);
    m_summary = new QLabel(body);
    form->addRow(m_summary);
    for (core::ParamDir dir : {core::ParamDir::U, core::ParamDir::V}) {
        const int d = core::index(dir);
        auto* row = new QHBoxLayout;
        m_degree[d] = new QLabel(body);
        m_raise[d] = new QPushButton(tr("Raise"), body);
        m_raise[d]->setToolTip(tr("Raise the degree along %1 by one, exactly (the surface does "
                                  "not change)")
                                   .arg(QChar(core::name(dir))));
        row->addWidget(m_degree[d]);
        row->addWidget(m_raise[d]);
        form->addRow(tr("Degree %1").arg(QChar(core::name(dir))), row);
        connect(m_raise[d], &QPushButton::clicked, this, [this, dir] { raiseDegree(dir); });
    }
    {
        auto* row = new QHBoxLayout;
        for (int d = 0; d < 2; ++d) {
            m_newDegree[d] = new QSpinBox(body);
            m_newDegree[d]->setRange(1, 12); // above 7 on purpose: the refusal explains why
            m_newDegree[d]->setToolTip(tr("New degree along %1").arg(d == 0 ? "u" : "v"));
            row->addWidget(m_newDegree[d]);
        }
        auto* apply = new QPushButton(tr("Set"), body);
        apply->setToolTip(tr("Give the net these degrees with clamped uniform knots (changes the "
                             "shape; refused when the net cannot carry the degree)"));
        row->addWidget(apply);
        form->addRow(tr("Set degrees"), row);
        connect(apply, &QPushButton::clicked, this,
                [this] { setDegrees(m_newDegree[0]->value(), m_newDegree[1]->value()); });
    }
    m_diffuse = new QPushButton(body);
    m_diffuse->setToolTip(tr("Diffuse colour"));
    m_specular = new QPushButton(body);
    m_specular->setToolTip(tr("Specular colour"));
    m_exponent = new QDoubleSpinBox(body);
    m_exponent->setRange(0, 10000);
    m_exponent->setToolTip(tr("Phong exponent: larger is a tighter highlight"));
    m_reflectance = new QDoubleSpinBox(body);
    m_reflectance->setRange(0, 1);
    m_reflectance->setSingleStep(0.05);
    m_reflectance->setToolTip(tr("Mirror reflectance (ray tracer only)"));
    form->addRow(tr("Diffuse"), m_diffuse);
    form->addRow(tr("Specular"), m_specular);
    form->addRow(tr("Exponent"), m_exponent);
    form->addRow(tr("Reflectance"), m_reflectance);
    setWidget(body);

    auto pickColour = [this](bool diffuse) {
        const auto* p = m_document->patch(m_document->currentPatch());
        if (!p)
            return;
        const QColor initial = toColor(diffuse ? p->material.diffuse : p->material.specular);
        const QColor c = QColorDialog::getColor(
            initial, this, diffuse ? tr("Diffuse colour") : tr("Specular colour"));
        if (!c.isValid())
            return;
        const glm::dvec3 value(c.redF(), c.greenF(), c.blueF());
        editMaterial(diffuse ? tr("Diffuse colour") : tr("Specular colour"),
                     [&](core::Material& m) { (diffuse ? m.diffuse : m.specular) = value; });
    };
    connect(m_diffuse, &QPushButton::clicked, this, [pickColour] { pickColour(true); });
    connect(m_specular, &QPushButton::clicked, this, [pickColour] { pickColour(false); });
    connect(m_exponent, &QDoubleSpinBox::editingFinished, this, [this] {
        const double v = m_exponent->value();
        editMaterial(tr("Exponent"), [v](core::Material& m) { m.phongExponent = v; });
    });
    connect(m_reflectance, &QDoubleSpinBox::editingFinished, this, [this] {
        const double v = m_reflectance->value();
        editMaterial(tr("Reflectance"), [v](core::Material& m) { m.reflectance = v; });
    });
    connect(document, &Document::selectionChanged, this, &PropertiesDock::refresh);
    connect(document, &Document::patchChanged, this, &PropertiesDock::refresh);
    connect(document, &Document::materialChanged, this, &PropertiesDock::refresh);
    connect(document, &Document::structureChanged, this, &PropertiesDock::refresh);
    connect(document, &Document::sceneReset, this, &PropertiesDock::refresh);
    refresh();
}

void PropertiesDock::refresh() {
    m_updating = true;
    const auto* p = m_document->patch(m_document->currentPatch());
    widget()->setEnabled(p != nullptr);
    if (p) {
        const auto& s = p->surface;
        m_summary->setText(tr("<b>%1</b><br>%2 x %3 control points%4")
                               .arg(QString::fromStdString(p->name).toHtmlEscaped())
                               .arg(s.count(core::ParamDir::U))
                               .arg(s.count(core::ParamDir::V))
                               .arg(s.isRational() ? tr(", rational") : QString()));
        for (core::ParamDir dir : {core::ParamDir::U, core::ParamDir::V}) {
            m_degree[core::index(dir)]->setText(QString::number(s.degree(dir)));
            m_raise[core::index(dir)]->setEnabled(s.degree(dir) < core::kMaxDegree);
            m_newDegree[core::index(dir)]->setValue(s.degree(dir));
        }
        paintSwatch(m_diffuse, p->material.diffuse);
        paintSwatch(m_specular, p->material.specular);
        m_exponent->setValue(p->material.phongExponent);
        m_reflectance->setValue(p->material.reflectance);
    } else {
        m_summary->setText(tr("No patch selected"));
    }
    m_updating = false;
}

void PropertiesDock::editMaterial(const QString& what,
                                  const std::function<void(core::Material&)>& change) {
    const auto* p = m_document->patch(m_document->currentPatch());
    if (m_updating || !p)
        return;
    core::Material m = p->material;
    change(m);
    if (m == p->material)
        return;
    m_document->undoStack()->push(new SetMaterialCommand(
        m_document, p->id, m, tr("%1 of %2").arg(what, QString::fromStdString(p->name))));
}

void PropertiesDock::raiseDegree(core::ParamDir dir) {
    const auto* p = m_document->patch(m_document->currentPatch());
    if (!p)
        return m_document->refuse(tr("Select a patch first"));
    try {
        core::BSplineSurface s = core::elevateDegree(p->surface, dir);
        m_document->undoStack()->push(new SetSurfaceCommand(m_document, p->id, std::move(s),
                                                            tr("Raise degree %1 to %2")
                                                                .arg(QChar(core::name(dir)))
                                                                .arg(p->surface.degree(dir) + 1)));
    } catch (const core::EditRefused& e) {
        m_document->refuse(tr("Refused: %1").arg(QString::fromStdString(e.what())));
    }
}

void PropertiesDock::setDegrees(int du, int dv) {
    const auto* p = m_document->patch(m_document->currentPatch());
    if (!p)
        return m_document->refuse(tr("Select a patch first"));
    core::SurfaceData data = p->surface.data();
    data.degree[0] = du;
    data.degree[1] = dv;
    for (int d = 0; d < 2; ++d)
        if (data.degree[d] >= 1 && data.count[d] >= data.degree[d] + 1)
            data.knots[d] = core::clampedUniformKnots(data.degree[d], data.count[d]);
    if (auto error = core::validate(data))
        return m_document->refuse(tr("Refused degree %1 x %2: %3")
                                      .arg(du)
                                      .arg(dv)
                                      .arg(QString::fromStdString(error->message)));
    if (du == p->surface.degree(core::ParamDir::U) && dv == p->surface.degree(core::ParamDir::V))
        return;
    m_document->undoStack()->push(
        new SetSurfaceCommand(m_document, p->id, core::BSplineSurface(std::move(data)),
                              tr("Set degrees to %1 x %2").arg(du).arg(dv)));
}

} // namespace ui
