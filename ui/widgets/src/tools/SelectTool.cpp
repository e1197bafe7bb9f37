#include "patchwork/ui/tools/SelectTool.h"

#include "patchwork/editor/Document.h"


#include <algorithm>

namespace ui {

std::optional<editor::ControlPointRef> SelectTool::pointUnder(const QPointF& p) const {
    const QSize size = host().viewSize();
    return editor::pickControlPoint(host().toolDocument(), host().camera(), {p.x(), p.y()},
                                    size.width(), size.height(), kPickRadiusPixels);
}

bool SelectTool::press(const ToolInput& in) {
    if (in.button != Qt::LeftButton)
        return false;
    editor::Document& document = host().toolDocument();
    if (const auto hit = pointUnder(in.position)) {
        auto selection = document.selectedPoints();
        const auto found = std::find(selection.begin(), selection.end(), *hit);
        if (in.shift()) {
            if (found != selection.end())
                selection.erase(found);
            else
                selection.push_back(*hit);
        } else if (found == selection.end()) {
            selection = {*hit};
        }
        document.setSelectedPoints(selection); // makes its patch or curve the current one
        if (std::find(selection.begin(), selection.end(), *hit) != selection.end())
            m_drag.arm(in.position, *document.pointPosition(*hit));
        return true;
    }
    if (const auto pick = editor::pickSurface(host().displayMeshes(), host().cursorRay(in.position))) {
        document.setCurrentPatch(pick->patch);
        if (!in.shift())
            document.setSelectedPoints({});
        return true;
    }
    return false;
}

bool SelectTool::hover(const ToolInput& in) {
    editor::Document& document = host().toolDocument();
    if (const auto hit = pointUnder(in.position)) {
        const glm::dvec3 q = *document.pointPosition(*hit);
        const auto* p = document.patch(hit->patch);
        const auto* c = document.curve(hit->patch);
        host().showHover(toolText("%1 · control point %2 at (%3, %4, %5)")
                             .arg(QString::fromStdString(p ? p->name : c->name))
                             .arg(p ? QStringLiteral("(%1, %2)").arg(hit->i).arg(hit->j)
                                    : QString::number(hit->i))
                             .arg(q.x, 0, 'g', 5)
                             .arg(q.y, 0, 'g', 5)
                             .arg(q.z, 0, 'g', 5));
        return true;
    }
    if (const auto pick = editor::pickSurface(host().displayMeshes(), host().cursorRay(in.position))) {
        host().showHover(toolText("%1 · (u, v) = (%2, %3)")
                             .arg(QString::fromStdString(document.patch(pick->patch)->name))
                             .arg(pick->u, 0, 'f', 4)
                             .arg(pick->v, 0, 'f', 4));
        return true;
    }
    host().showHover(QString());
    return true;
}

} // namespace ui
