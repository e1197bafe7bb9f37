#include "patchwork/ui/controllers/ModelingController.h"

#include "patchwork/ui/tools/CurveTool.h"

#include "common/WidgetHelpers.h"
#include "patchwork/ui/dialogs/PatchOperationDialogs.h"
#include "patchwork/ui/dialogs/TransformDialog.h"
#include "patchwork/ui/views/ViewLayout.h"
#include "patchwork/ui/views/Viewport.h"

#include "patchwork/editor/CameraControl.h"
#include "patchwork/editor/Document.h"
#include "patchwork/editor/Editor.h"

#include "patchwork/modeling/PatchOperations.h"

#include <QAction>
#include <QInputDialog>
#include <QMenu>

#include <tuple>
#include <QSettings>

#include <glm/geometric.hpp>

namespace ui {

using core::ParamDir;

ModelingController::ModelingController(editor::Editor* editor, ViewLayout* views, QWidget* window)
    : QObject(window), m_editor(editor), m_document(editor->document()), m_views(views),
      m_window(window) {}

void ModelingController::populate(QMenu* edit, QMenu* create, QMenu* surface) {
    auto add = [this](QMenu* menu, const QString& text, const QKeySequence& key,
                      const QString& tip, auto slot) {
        return addMenuAction(menu, this, text, key, tip, slot);
    };
    edit->addSeparator();
    add(edit, tr("&Transform…"), QKeySequence(Qt::CTRL | Qt::Key_T),
        tr("Move, rotate, scale or mirror the selected points (or the current patch) by typed "
           "values, optionally as a copy"),
        &ModelingController::transform);
    add(edit, tr("D&uplicate Patch"), QKeySequence(Qt::CTRL | Qt::Key_D),
        tr("Add a copy of the current patch"),
        [this] { (void)m_editor->duplicatePatch(m_document->currentPatch()); });
    edit->addSeparator();
    // Snapping, remembered between sessions; a yellow square marks where a drag snapped.
    auto snap = [&](const QString& text, const QKeySequence& key, const QString& setting,
                    const QString& tip, void (Viewport::*apply)(bool)) {
        QAction* a = add(edit, text, key, tip, [] {});
        a->setCheckable(true);
        connect(a, &QAction::toggled, this, [this, setting, apply](bool on) {
            QSettings().setValue(setting, on);
            m_views->forEachView([&](Viewport& v) { (v.*apply)(on); });
        });
        a->setChecked(QSettings().value(setting, false).toBool());
        m_views->forEachView([&](Viewport& v) { (v.*apply)(a->isChecked()); });
    };
    snap(tr("Snap to &Grid"), QKeySequence(Qt::Key_G), "snap/grid",
         tr("Dragged points land on the grid's lines (its spacing as drawn)"),
         &Viewport::setSnapToGrid);
    snap(tr("Snap to &Points"), QKeySequence(Qt::Key_P), "snap/points",
         tr("Dragged points land on control points and patch corners under the cursor"),
         &Viewport::setSnapToPoints);

    add(create, tr("&Curve by Points"), QKeySequence(Qt::Key_C),
        tr("Click control points on the active view's construction plane; Enter makes the curve"),
        [this] {
            Viewport* view = m_views->activeView();
            view->setTool(std::make_unique<CurveTool>(*view));
        });
    using Kind = PrimitiveDialog::Kind;
    create->addSeparator();
    for (auto [kind, text] : {std::pair(Kind::Plane, tr("P&lane…")), std::pair(Kind::Sphere, tr("&Sphere…")),
                              std::pair(Kind::Cylinder, tr("C&ylinder…")), std::pair(Kind::Cone, tr("C&one…")),
                              std::pair(Kind::Torus, tr("&Torus…"))})
        add(create, text, {}, tr("An exact rational NURBS primitive, sized and placed in a dialog"),
            [this, kind = kind] { createPrimitive(kind); });

    using Tool = editor::Editor::SurfaceTool;
    QMenu* fromCurves = surface->addMenu(tr("From &Curves"));
    for (auto [tool, text, tip] :
         {std::tuple(Tool::Extrude, tr("&Extrude…"), tr("The picked curve moved along a vector")),
          std::tuple(Tool::Revolve, tr("&Revolve…"), tr("The picked curve turned about an axis (exact)")),
          std::tuple(Tool::Ruled, tr("R&uled"), tr("Straight lines between two picked curves")),
          std::tuple(Tool::Loft, tr("&Loft"), tr("A surface through the picked curves, in the order picked")),
          std::tuple(Tool::Coons, tr("&Coons Patch"), tr("From four picked boundaries: bottom, top, left, right")),
          std::tuple(Tool::Sweep, tr("&Sweep…"), tr("The first picked curve swept along the second"))})
        add(fromCurves, text, {}, tip, [this, tool = tool] { surfaceFromCurves(tool); });
    surface->addSeparator();
    add(surface, tr("&Split…"), {}, tr("Cut the current patch in two at a parameter (exact)"),
        &ModelingController::split);
    add(surface, tr("&Join with Neighbour"), QKeySequence(Qt::CTRL | Qt::Key_J),
        tr("Merge the current patch with a patch whose edge it meets (made compatible first)"),
        &ModelingController::joinWithNeighbour);
    surface->addSeparator();
    add(surface, tr("Reverse &U"), {}, tr("Run u the other way (the normal flips)"),
        [this] { (void)m_editor->reversePatch(m_document->currentPatch(), ParamDir::U); });
    add(surface, tr("Reverse &V"), {}, tr("Run v the other way (the normal flips)"),
        [this] { (void)m_editor->reversePatch(m_document->currentPatch(), ParamDir::V); });
    add(surface, tr("S&wap U and V"), {}, tr("Exchange the parameter directions"),
        [this] { (void)m_editor->swapPatchDirections(m_document->currentPatch()); });
    surface->addSeparator();
    add(surface, tr("&Refine…"), {}, tr("Insert knots evenly in every span (exact)"),
        &ModelingController::refine);
    add(surface, tr("Re&build…"), {},
        tr("Fit a surface of chosen degrees and point counts, the deviation shown first"),
        &ModelingController::rebuild);
}

void ModelingController::surfaceFromCurves(editor::Editor::SurfaceTool tool) {
    using Tool = editor::Editor::SurfaceTool;
    editor::Editor::SurfaceToolParameters parameters;
    if (tool == Tool::Revolve) // about the active view's target, along its up direction
        parameters.axisPoint = m_views->activeView()->camera().target;
    if (tool == Tool::Extrude || tool == Tool::Revolve || tool == Tool::Sweep) {
        CurveToolDialog dialog(tool, m_window);
        dialog.setParameters(parameters);
        if (dialog.exec() != QDialog::Accepted)
            return;
        parameters = dialog.parameters();
    }
    const auto made = m_editor->addSurfaceFromCurves(tool, m_document->selectedCurves(), parameters);
    if (made && tool == Tool::Sweep)
        emit message(tr("Swept: at most %1 from the ideal sweep").arg(m_editor->lastDeviation(), 0, 'g', 3),
                     8000);
}

void ModelingController::createPrimitive(PrimitiveDialog::Kind kind) {
    const core::Camera& camera = m_views->activeView()->camera();
    const core::Bounds b = m_document->scene().bounds();
    const double size = b.empty() ? 1.0 : std::max(0.1 * glm::length(b.extent()), 1e-3);
    PrimitiveDialog dialog(kind, camera.target, size, m_window);
    if (dialog.exec() != QDialog::Accepted)
        return;
    (void)m_editor->addPatch(dialog.surface(),
                             QStringLiteral("%1 %2").arg(dialog.name()).arg(m_document->scene().patches.size() + 1));
}

void ModelingController::transform() {
    const auto& points = m_document->selectedPoints();
    const core::PatchObject* current = m_document->patch(m_document->currentPatch());
    if (points.empty() && !current) {
        m_document->refuse(tr("Select control points or a patch to transform"));
        return;
    }
    const core::Bounds b = editor::selectionBounds(*m_document);
    const QString target =
        !points.empty() ? tr("%n selected control point(s)", nullptr, int(points.size()))
                        : tr("the patch %1").arg(QString::fromStdString(current->name));
    TransformDialog dialog(target, b.center(), points.empty(), m_window);
    if (dialog.exec() != QDialog::Accepted)
        return;
    if (!points.empty())
        (void)m_editor->transformPoints(points, dialog.matrix(), dialog.description());
    else
        (void)m_editor->transformPatches({current->id}, dialog.matrix(), dialog.copy(),
                                         dialog.description());
}

void ModelingController::split() {
    const core::PatchObject* p = m_document->patch(m_document->currentPatch());
    if (!p) {
        m_document->refuse(tr("Select a patch to split"));
        return;
    }
    SplitDialog dialog(p->surface, m_window);
    if (dialog.exec() == QDialog::Accepted)
        (void)m_editor->splitPatch(p->id, dialog.direction(), dialog.parameter());
}

std::vector<core::ObjectId> ModelingController::joinCandidates() const {
    std::vector<core::ObjectId> out;
    const core::PatchObject* p = m_document->patch(m_document->currentPatch());
    if (!p)
        return out;
    for (const core::PatchObject& q : m_document->scene().patches) {
        if (q.id == p->id || !q.trims.empty())
            continue;
        try {
            (void)modeling::joinAnyEdge(p->surface, q.surface);
            out.push_back(q.id);
        } catch (const core::Error&) { // no edge meets this one
        }
    }
    return out;
}

void ModelingController::joinWithNeighbour() {
    const core::PatchObject* p = m_document->patch(m_document->currentPatch());
    if (!p) {
        m_document->refuse(tr("Select a patch to join"));
        return;
    }
    const std::vector<core::ObjectId> candidates = joinCandidates();
    if (candidates.empty()) {
        m_document->refuse(tr("No patch meets an edge of %1 closely enough to join it")
                               .arg(QString::fromStdString(p->name)));
        return;
    }
    core::ObjectId other = candidates.front();
    if (candidates.size() > 1) {
        QStringList names;
        for (core::ObjectId id : candidates)
            names << QString::fromStdString(m_document->patch(id)->name);
        bool ok = false;
        const QString chosen = QInputDialog::getItem(m_window, tr("Join"),
                                                     tr("Join %1 with").arg(QString::fromStdString(p->name)),
                                                     names, 0, false, &ok);
        if (!ok)
            return;
        other = candidates[size_t(names.indexOf(chosen))];
    }
    if (m_editor->joinPatches(p->id, other))
        emit message(tr("Joined into %1").arg(QString::fromStdString(p->name)), 5000);
}

void ModelingController::refine() {
    const core::ObjectId id = m_document->currentPatch();
    if (!m_document->patch(id)) {
        m_document->refuse(tr("Select a patch to refine"));
        return;
    }
    RefineDialog dialog(m_window);
    if (dialog.exec() == QDialog::Accepted)
        (void)m_editor->refinePatch(id, dialog.divisions(ParamDir::U), dialog.divisions(ParamDir::V));
}

void ModelingController::rebuild() {
    const core::PatchObject* p = m_document->patch(m_document->currentPatch());
    if (!p) {
        m_document->refuse(tr("Select a patch to rebuild"));
        return;
    }
    RebuildDialog dialog(p->surface, m_window);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const auto r = m_editor->rebuildPatch(p->id, dialog.degree(ParamDir::U), dialog.degree(ParamDir::V),
                                          dialog.count(ParamDir::U), dialog.count(ParamDir::V));
    if (r)
        emit message(tr("Rebuilt: deviation at most %1").arg(*r, 0, 'g', 3), 8000);
}

} // namespace ui
