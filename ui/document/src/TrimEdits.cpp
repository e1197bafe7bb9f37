// The Editor's trim-loop edits (Editor.h).
#include "patchwork/editor/Editor.h"

#include "patchwork/editor/SetSurfaceCommand.h"

#include "patchwork/core/Trim.h"

#include <glm/common.hpp>

#include <cmath>

namespace editor {

QString Editor::trimProblem(const std::vector<core::TrimLoop>& loops,
                            const core::BSplineSurface& surface) {
    const auto [u0, u1] = surface.domain(core::ParamDir::U);
    const auto [v0, v1] = surface.domain(core::ParamDir::V);
    if (const auto problem = core::trimLoopsProblem(loops, u0, u1, v0, v1)) {
        const QString message = QString::fromStdString(problem->message);
        return problem->curve ? tr("trim loop %1, curve %2: %3")
                                    .arg(problem->loop + 1)
                                    .arg(*problem->curve + 1)
                                    .arg(message)
                              : tr("trim loop %1: %2").arg(problem->loop + 1).arg(message);
    }
    if (const auto crossing = core::findTrimCrossing(loops))
        return crossing->loopA == crossing->loopB
                   ? tr("trim loop %1 crosses itself near (%2, %3)")
                         .arg(crossing->loopA + 1)
                         .arg(crossing->at.x)
                         .arg(crossing->at.y)
                   : tr("trim loops %1 and %2 cross near (%3, %4)")
                         .arg(crossing->loopA + 1)
                         .arg(crossing->loopB + 1)
                         .arg(crossing->at.x)
                         .arg(crossing->at.y);
    return {};
}

core::Status Editor::setTrimLoops(core::ObjectId patch, std::vector<core::TrimLoop> loops,
                                  const QString& text) {
    const auto found = requirePatch(patch, tr("Select a patch first"));
    if (!found)
        return found.error();
    const core::PatchObject* p = *found;
    if (loops == p->trims)
        return {};
    if (const QString problem = trimProblem(loops, p->surface); !problem.isEmpty())
        return refuse(tr("Refused: %1").arg(problem), "trims");
    m_document->push(new SetTrimsCommand(m_document, patch, std::move(loops),
                                         tr("%1 of %2").arg(text, QString::fromStdString(p->name))));
    return {};
}

core::Status Editor::removeTrimLoop(core::ObjectId patch, int loop) {
    const auto found = requirePatch(patch, tr("Select a patch first"));
    if (!found)
        return found.error();
    std::vector<core::TrimLoop> loops = (*found)->trims;
    if (loop < 0 || loop >= int(loops.size()))
        return refuse(tr("Refused: there is no trim loop %1").arg(loop + 1), "trims");
    loops.erase(loops.begin() + loop);
    return setTrimLoops(patch, std::move(loops), tr("Delete trim loop %1").arg(loop + 1));
}

core::Status Editor::addCircularHole(core::ObjectId patch, glm::dvec2 centre, double radius) {
    const auto found = requirePatch(patch, tr("Select a patch first"));
    if (!found)
        return found.error();
    if (!(radius > 0) || !std::isfinite(radius) || !std::isfinite(centre.x) ||
        !std::isfinite(centre.y))
        return refuse(tr("Refused: a round hole needs a finite centre and a radius > 0"), "trims");
    std::vector<core::TrimLoop> loops = (*found)->trims;
    loops.push_back({core::TrimLoop::Kind::Hole, {core::trimCircle(centre, radius, true)}});
    return setTrimLoops(patch, std::move(loops), tr("Add round hole"));
}

core::Status Editor::addRectangularHole(core::ObjectId patch, glm::dvec2 corner,
                                        glm::dvec2 opposite) {
    const auto found = requirePatch(patch, tr("Select a patch first"));
    if (!found)
        return found.error();
    const glm::dvec2 lo = glm::min(corner, opposite), hi = glm::max(corner, opposite);
    if (!(lo.x < hi.x && lo.y < hi.y) || !std::isfinite(lo.x + lo.y + hi.x + hi.y))
        return refuse(tr("Refused: a rectangular hole needs two finite corners apart in u and v"),
                      "trims");
    std::vector<core::TrimLoop> loops = (*found)->trims;
    loops.push_back({core::TrimLoop::Kind::Hole, {core::trimRectangle(lo, hi, true)}});
    return setTrimLoops(patch, std::move(loops), tr("Add rectangular hole"));
}

} // namespace editor
