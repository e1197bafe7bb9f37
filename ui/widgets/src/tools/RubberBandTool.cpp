#include "patchwork/ui/tools/RubberBandTool.h"

#include "patchwork/editor/Document.h"
#include "patchwork/editor/Picking.h"

#include <QRubberBand>

#include <algorithm>

namespace ui {

QRubberBand* RubberBandTool::band() {
    if (!m_band)
        m_band = new QRubberBand(QRubberBand::Rectangle, host().toolWidget());
    return m_band;
}

bool RubberBandTool::press(const ToolInput& in) {
    if (in.button != Qt::LeftButton)
        return false;
    if (!in.shift())
        host().toolDocument().setSelectedPoints({});
    m_press = in.position;
    m_active = true;
    band()->setGeometry(QRect(in.position.toPoint(), QSize()));
    band()->show();
    return true;
}

void RubberBandTool::move(const ToolInput& in) {
    if (m_active)
        band()->setGeometry(QRect(m_press.toPoint(), in.position.toPoint()).normalized());
}

void RubberBandTool::release(const ToolInput& in) {
    if (!m_active)
        return;
    cancel();
    editor::Document& document = host().toolDocument();
    const QSize size = host().viewSize();
    auto selection = in.shift() ? document.selectedPoints() : std::vector<editor::ControlPointRef>{};
    for (const auto& ref : editor::pointsInRectangle(document, host().camera(), {m_press.x(), m_press.y()},
                                                     {in.position.x(), in.position.y()}, size.width(),
                                                     size.height()))
        if (std::find(selection.begin(), selection.end(), ref) == selection.end())
            selection.push_back(ref);
    document.setSelectedPoints(selection);
}

void RubberBandTool::cancel() {
    m_active = false;
    if (m_band)
        m_band->hide();
}

} // namespace ui
