// The Editor's transforms and patch operations (Editor.h): each a PatchEditCommand (or a move of
// control points), refused with the modeling library's reason when impossible.
#include "patchwork/editor/Editor.h"

#include "patchwork/editor/MoveControlPointsCommand.h"
#include "patchwork/editor/PatchEditCommand.h"

#include "patchwork/modeling/MatchEdge.h"
#include "patchwork/modeling/PatchOperations.h"
#include "patchwork/modeling/Transform.h"

namespace editor {

namespace {
QString axisName(core::ParamDir dir) {
    return dir == core::ParamDir::U ? QStringLiteral("u") : QStringLiteral("v");
}
QString nameOf(const core::PatchObject& p) {
    return QString::fromStdString(p.name);
}
} // namespace

core::Status Editor::transformPoints(const std::vector<ControlPointRef>& points,
                                     const glm::dmat4& m, const QString& text) {
    if (points.empty())
        return refuse(tr("Select control points or a patch to transform"));
    if (!modeling::isUsable(m))
        return refuse(tr("Refused: the transform is not invertible (a scale of 0 flattens it)"));
    std::vector<glm::dvec3> from, to;
    for (const ControlPointRef& ref : points) {
        const auto q = m_document->pointPosition(ref);
        if (!q)
            return refuse(tr("Refused: a selected control point no longer exists"));
        from.push_back(*q);
        to.push_back(modeling::apply(m, from.back()));
    }
    auto* command = new MoveControlPointsCommand(m_document, points, from, to);
    command->setText(text);
    m_document->push(command);
    return {};
}

core::Result<std::vector<core::ObjectId>> Editor::transformPatches(
    const std::vector<core::ObjectId>& patches, const glm::dmat4& m, bool copy,
    const QString& text) {
    if (patches.empty())
        return refuse(tr("Select a patch to transform")).error();
    if (!modeling::isUsable(m))
        return refuse(tr("Refused: the transform is not invertible (a scale of 0 flattens it)"))
            .error();
    PatchEdit edit;
    for (core::ObjectId id : patches) {
        const auto found = requirePatch(id, tr("Select a patch to transform"));
        if (!found)
            return found.error();
        core::PatchObject p = **found;
        p.surface = modeling::transformed(p.surface, m);
        if (modeling::reversesOrientation(m)) {
            p.trims = modeling::reversedTrims(p.trims, core::ParamDir::U,
                                              p.surface.domain(core::ParamDir::U));
            p.surface = modeling::reversed(p.surface, core::ParamDir::U);
        }
        if (copy) {
            p.id = 0;
            p.name += " copy";
            edit.added.push_back(std::move(p));
        } else {
            edit.replaced.push_back(std::move(p));
        }
    }
    auto* command = new PatchEditCommand(m_document, std::move(edit), text);
    m_document->push(command);
    std::vector<core::ObjectId> ids;
    for (const auto& p : copy ? command->added() : std::vector<core::PatchObject>{})
        ids.push_back(p.id);
    if (!copy)
        ids = patches;
    return ids;
}

core::Result<core::ObjectId> Editor::splitPatch(core::ObjectId patch, core::ParamDir dir,
                                                double t) {
    const auto found = requirePatch(patch, tr("Select a patch to split"));
    if (!found)
        return found.error();
    const core::PatchObject& p = **found;
    if (!p.trims.empty())
        return refuse(tr("Refused: %1 is trimmed; splitting would have to cut its loops, which "
                         "Patchwork does not do yet (remove the loops first)")
                          .arg(nameOf(p)))
            .error();
    try {
        auto [lower, upper] = modeling::split(p.surface, dir, t);
        PatchEdit edit;
        core::PatchObject first = p, second = p;
        first.surface = std::move(lower);
        second.surface = std::move(upper);
        second.id = 0;
        second.name += " 2";
        edit.replaced.push_back(std::move(first));
        edit.added.push_back(std::move(second));
        auto* command = new PatchEditCommand(
            m_document, std::move(edit),
            tr("Split %1 at %2 = %3").arg(nameOf(p), axisName(dir)).arg(t));
        m_document->push(command);
        return command->added().front().id;
    } catch (const core::Error& e) {
        return refuse(tr("Refused: %1").arg(QString::fromStdString(e.message()))).error();
    }
}

core::Status Editor::joinPatches(core::ObjectId a, core::ObjectId b) {
    const auto pa = requirePatch(a, tr("Select two patches to join"));
    if (!pa)
        return pa.error();
    const auto pb = requirePatch(b, tr("Select a second patch to join"));
    if (!pb)
        return pb.error();
    if (a == b)
        return refuse(tr("Refused: a patch cannot be joined to itself"));
    if (!(*pa)->trims.empty() || !(*pb)->trims.empty())
        return refuse(tr("Refused: trimmed patches are not joined (their loops would have to be "
                         "merged)"));
    try {
        core::PatchObject joined = **pa;
        joined.surface = modeling::joinAnyEdge((*pa)->surface, (*pb)->surface);
        PatchEdit edit;
        edit.replaced.push_back(std::move(joined));
        edit.removed.push_back(b);
        m_document->push(new PatchEditCommand(
            m_document, std::move(edit), tr("Join %1 and %2").arg(nameOf(**pa), nameOf(**pb))));
        return {};
    } catch (const core::Error& e) {
        return refuse(tr("Refused to join %1 and %2: %3")
                          .arg(nameOf(**pa), nameOf(**pb), QString::fromStdString(e.message())));
    }
}

core::Status Editor::reversePatch(core::ObjectId patch, core::ParamDir dir) {
    const auto found = requirePatch(patch, tr("Select a patch to reverse"));
    if (!found)
        return found.error();
    core::PatchObject p = **found;
    p.trims = modeling::reversedTrims(p.trims, dir, p.surface.domain(dir));
    p.surface = modeling::reversed(p.surface, dir);
    PatchEdit edit;
    edit.replaced.push_back(std::move(p));
    m_document->push(new PatchEditCommand(m_document, std::move(edit),
                                          tr("Reverse %1 of %2").arg(axisName(dir), nameOf(**found))));
    return {};
}

core::Status Editor::swapPatchDirections(core::ObjectId patch) {
    const auto found = requirePatch(patch, tr("Select a patch to swap"));
    if (!found)
        return found.error();
    core::PatchObject p = **found;
    p.trims = modeling::swappedTrims(p.trims);
    p.surface = modeling::swapped(p.surface);
    PatchEdit edit;
    edit.replaced.push_back(std::move(p));
    m_document->push(new PatchEditCommand(m_document, std::move(edit),
                                          tr("Swap u and v of %1").arg(nameOf(**found))));
    return {};
}

core::Status Editor::refinePatch(core::ObjectId patch, int divisionsU, int divisionsV) {
    const auto found = requirePatch(patch, tr("Select a patch to refine"));
    if (!found)
        return found.error();
    try {
        core::PatchObject p = **found;
        p.surface = modeling::refined(p.surface, divisionsU, divisionsV);
        PatchEdit edit;
        edit.replaced.push_back(std::move(p));
        m_document->push(new PatchEditCommand(
            m_document, std::move(edit),
            tr("Refine %1 (%2 x %3 per span)").arg(nameOf(**found)).arg(divisionsU).arg(divisionsV)));
        return {};
    } catch (const core::Error& e) {
        return refuse(tr("Refused: %1").arg(QString::fromStdString(e.message())));
    }
}

core::Result<core::EdgeContinuity> Editor::matchEdge(core::ObjectId patch, int edge,
                                                     core::ObjectId target, int targetEdge,
                                                     int level) {
    const auto a = requirePatch(patch, tr("Select the patch to match"));
    if (!a)
        return a.error();
    const auto b = requirePatch(target, tr("Pick the patch to match to"));
    if (!b)
        return b.error();
    if (patch == target)
        return refuse(tr("Refused: a patch is matched to another patch")).error();
    try {
        const modeling::MatchedEdge m =
            modeling::matchEdge((*a)->surface, edge, (*b)->surface, targetEdge, level);
        core::PatchObject changed = **a;
        changed.surface = m.surface;
        if (!changed.trims.empty())
            if (const QString problem = trimProblem(changed.trims, changed.surface); !problem.isEmpty())
                return refuse(tr("Refused: %1").arg(problem), "trims").error();
        PatchEdit e;
        e.replaced.push_back(std::move(changed));
        m_document->push(new PatchEditCommand(
            m_document, std::move(e),
            tr("Match %1 of %2 to %3 (G%4)")
                .arg(QString::fromStdString(core::edgeName(edge)), nameOf(**a), nameOf(**b))
                .arg(level)));
        return m.measured;
    } catch (const core::Error& err) {
        return refuse(tr("Refused: %1").arg(QString::fromStdString(err.message()))).error();
    }
}

core::Result<double> Editor::rebuildPatch(core::ObjectId patch, int degreeU, int degreeV,
                                          int countU, int countV) {
    const auto found = requirePatch(patch, tr("Select a patch to rebuild"));
    if (!found)
        return found.error();
    try {
        const modeling::Rebuilt r =
            modeling::rebuild((*found)->surface, degreeU, degreeV, countU, countV);
        core::PatchObject p = **found; // the domain is kept, so trim loops stay valid
        p.surface = r.surface;
        PatchEdit edit;
        edit.replaced.push_back(std::move(p));
        m_document->push(new PatchEditCommand(
            m_document, std::move(edit),
            tr("Rebuild %1 (degree %2 x %3, %4 x %5 points, deviation %6)")
                .arg(nameOf(**found))
                .arg(degreeU)
                .arg(degreeV)
                .arg(countU)
                .arg(countV)
                .arg(r.maxDeviation, 0, 'g', 3)));
        return r.maxDeviation;
    } catch (const core::Error& e) {
        return refuse(tr("Refused: %1").arg(QString::fromStdString(e.message()))).error();
    }
}

} // namespace editor
