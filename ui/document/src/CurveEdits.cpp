// The Editor's curves in space and the surface tools on them (Editor.h): each one undo step
// (PatchEditCommand), refused with the modeling library's reason when impossible.
#include "patchwork/editor/Editor.h"

#include "patchwork/editor/PatchEditCommand.h"

#include "patchwork/modeling/SurfaceTools.h"

#include "patchwork/core/Text.h"

#include <glm/trigonometric.hpp>

#include <cmath>

namespace editor {

namespace {
QString nameOf(const core::CurveObject& c) {
    return QString::fromStdString(c.name);
}
} // namespace

core::Result<core::ObjectId> Editor::addCurve(const core::NurbsCurve& curve, const QString& name) {
    PatchEdit edit;
    edit.addedCurves.push_back({0, name.toStdString(), curve});
    auto* command = new PatchEditCommand(m_document, std::move(edit), tr("Add curve %1").arg(name));
    m_document->push(command);
    return command->addedCurves().front().id;
}

core::Status Editor::removeCurve(core::ObjectId curve) {
    const auto* c = m_document->curve(curve);
    if (!c)
        return refuse(tr("Select a curve to delete"));
    PatchEdit edit;
    edit.removedCurves.push_back(curve);
    m_document->push(new PatchEditCommand(m_document, std::move(edit), tr("Delete curve %1").arg(nameOf(*c))));
    return {};
}

core::Status Editor::replaceCurve(core::ObjectId curve, const std::function<core::NurbsCurve(const core::NurbsCurve&)>& edit,
                                  const std::function<QString(const QString& name)>& describe) {
    const auto* c = m_document->curve(curve);
    if (!c)
        return refuse(tr("Select a curve first"));
    try {
        core::CurveObject changed = *c;
        changed.curve = edit(c->curve);
        PatchEdit e;
        e.replacedCurves.push_back(std::move(changed));
        m_document->push(new PatchEditCommand(m_document, std::move(e), describe(nameOf(*c))));
        return {};
    } catch (const core::Error& error) {
        return refuse(tr("Refused: %1").arg(QString::fromStdString(error.message())));
    }
}

core::Status Editor::insertCurveKnot(core::ObjectId curve, double t) {
    return replaceCurve(
        curve, [t](const core::NurbsCurve& c) { return core::insertKnot(c, t); },
        [t](const QString& name) { return tr("Insert knot %1 into %2").arg(t).arg(name); });
}

core::Status Editor::raiseCurveDegree(core::ObjectId curve) {
    return replaceCurve(
        curve, [](const core::NurbsCurve& c) { return core::elevateDegree(c); },
        [](const QString& name) { return tr("Raise the degree of %1").arg(name); });
}

core::Status Editor::setCurveWeight(core::ObjectId curve, int index, double weight) {
    if (!(weight > 0) || !std::isfinite(weight))
        return refuse(tr("Refused: weights must be positive"), "weight");
    return replaceCurve(
        curve,
        [&](const core::NurbsCurve& c) {
            core::CurveData d = c.data();
            if (index < 0 || size_t(index) >= d.points.size())
                throw core::Error::refused(core::cat("the curve has no point ", index));
            if (d.weights.empty())
                d.weights.assign(d.points.size(), 1.0);
            d.weights[size_t(index)] = weight;
            return core::NurbsCurve(std::move(d));
        },
        [index](const QString& name) { return tr("Set weight of point %1 of %2").arg(index).arg(name); });
}

core::Status Editor::setCurveKnot(core::ObjectId curve, int index, double value) {
    return replaceCurve(
        curve,
        [&](const core::NurbsCurve& c) {
            core::CurveData d = c.data();
            if (index < 0 || size_t(index) >= d.knots.size())
                throw core::Error::refused(core::cat("the curve has no knot ", index));
            d.knots[size_t(index)] = value;
            if (const auto problem = core::curveProblem(d))
                throw core::Error::refused(*problem);
            return core::NurbsCurve(std::move(d));
        },
        [index, value](const QString& name) {
            return tr("Set knot %1 of %2 to %3").arg(index).arg(name).arg(value);
        });
}

core::Result<core::ObjectId> Editor::addSurfaceFromCurves(SurfaceTool tool,
                                                          const std::vector<core::ObjectId>& curves,
                                                          const SurfaceToolParameters& p) {
    std::vector<core::NurbsCurve> input;
    for (core::ObjectId id : curves) {
        const auto* c = m_document->curve(id);
        if (!c)
            return refuse(tr("Refused: a picked curve no longer exists")).error();
        input.push_back(c->curve);
    }
    const struct {
        const char* name;
        size_t least, most;
    } kTools[] = {{"Extrusion", 1, 1}, {"Revolution", 1, 1}, {"Ruled surface", 2, 2},
                  {"Loft", 2, 1000}, {"Coons patch", 4, 4}, {"Sweep", 2, 2}};
    const auto& spec = kTools[int(tool)];
    const QString name = tr(spec.name);
    if (input.size() < spec.least || input.size() > spec.most)
        return refuse(spec.least == spec.most
                          ? tr("Refused: a %1 takes %n curve(s) (pick them in the Scene list or "
                               "the views, Shift adds)", nullptr, int(spec.least))
                                .arg(name.toLower())
                          : tr("Refused: a %1 takes at least %n curves", nullptr, int(spec.least))
                                .arg(name.toLower()))
            .error();
    try {
        core::BSplineSurface surface;
        QString note;
        switch (tool) {
        case SurfaceTool::Extrude:
            surface = modeling::extrude(input[0], p.vector);
            break;
        case SurfaceTool::Revolve:
            surface = modeling::revolve(input[0], p.axisPoint, p.axis, glm::radians(p.degrees));
            break;
        case SurfaceTool::Ruled:
            surface = modeling::ruled(input[0], input[1]);
            break;
        case SurfaceTool::Loft:
            surface = modeling::loft(input, 3).surface;
            break;
        case SurfaceTool::Coons:
            surface = modeling::coons(input[0], input[1], input[2], input[3]);
            break;
        case SurfaceTool::Sweep: {
            const modeling::Sweep s = modeling::sweep(input[0], input[1], p.sections);
            surface = s.surface;
            m_lastDeviation = s.maxDeviation;
            note = tr(" (deviation %1)").arg(s.maxDeviation, 0, 'g', 3);
            break;
        }
        }
        PatchEdit edit;
        core::PatchObject patch;
        patch.name = QStringLiteral("%1 %2").arg(name).arg(m_document->scene().patches.size() + 1).toStdString();
        patch.surface = std::move(surface);
        edit.added.push_back(std::move(patch));
        auto* command = new PatchEditCommand(m_document, std::move(edit), tr("%1 from %n curve(s)%2", nullptr, int(input.size())).arg(name, note));
        m_document->push(command);
        return command->added().front().id;
    } catch (const core::Error& e) {
        return refuse(tr("Refused: %1").arg(QString::fromStdString(e.message()))).error();
    }
}

} // namespace editor
