#include "patchwork/ui/tools/ToolChain.h"

#include "patchwork/ui/tools/GizmoTool.h"
#include "patchwork/ui/tools/NavigationTool.h"
#include "patchwork/ui/tools/RubberBandTool.h"
#include "patchwork/ui/tools/SelectTool.h"

#include <QKeyEvent>

namespace ui {

ToolChain::ToolChain(ToolHost& host)
    : m_host(host), m_navigation(std::make_unique<NavigationTool>(host)),
      m_gizmo(std::make_unique<GizmoTool>(host)), m_select(std::make_unique<SelectTool>(host)),
      m_rubberBand(std::make_unique<RubberBandTool>(host)) {}

ToolChain::~ToolChain() = default;

void ToolChain::setTool(std::unique_ptr<ViewportTool> tool) {
    if (m_tool) {
        if (m_captured == m_tool.get())
            m_captured = nullptr;
        m_tool->cancel();
    }
    m_tool = std::move(tool);
    if (!m_tool)
        m_host.setToolCursor(Qt::ArrowCursor);
}

void ToolChain::dropFinished() {
    if (m_tool && m_tool->finished() && m_captured != m_tool.get()) {
        m_tool.reset();
        m_host.setToolCursor(Qt::ArrowCursor);
    }
}

void ToolChain::press(const ToolInput& in) {
    if (m_captured) // a second button during a drag: the first one's tool keeps the mouse
        return;
    for (ViewportTool* t : {static_cast<ViewportTool*>(m_navigation.get()), m_tool.get(),
                            static_cast<ViewportTool*>(m_gizmo.get()),
                            static_cast<ViewportTool*>(m_select.get()),
                            static_cast<ViewportTool*>(m_rubberBand.get())}) {
        if (!t)
            continue;
        if (t->press(in)) {
            m_captured = t;
            break;
        }
        if (t == m_tool.get() && in.button == Qt::LeftButton)
            break; // a tool in charge has the left button, taken or not
    }
    dropFinished();
}

void ToolChain::move(const ToolInput& in) {
    if (m_captured) {
        m_captured->move(in);
        return;
    }
    for (ViewportTool* t : {m_tool.get(), static_cast<ViewportTool*>(m_gizmo.get()),
                            static_cast<ViewportTool*>(m_select.get())})
        if (t && t->hover(in))
            return;
}

void ToolChain::release(const ToolInput& in) {
    ViewportTool* captured = m_captured;
    m_captured = nullptr;
    if (captured)
        captured->release(in);
    dropFinished();
}

bool ToolChain::key(QKeyEvent* event) {
    bool taken = m_captured && m_captured->key(event);
    if (!taken && m_tool && m_tool.get() != m_captured)
        taken = m_tool->key(event);
    if (!taken && !event->isAutoRepeat() && m_captured != m_select.get())
        taken = m_select->key(event); // X, Y, Z hold an axis for the next drag too
    dropFinished();
    return taken;
}

bool ToolChain::keyRelease(QKeyEvent* event) {
    if (m_captured && m_captured->keyRelease(event))
        return true;
    return m_captured != m_select.get() && m_select->keyRelease(event);
}

bool ToolChain::wheel(const QPointF& position, double steps) {
    return m_navigation->wheel(position, steps);
}

void ToolChain::drawOverlay(ToolOverlay& out) const {
    m_gizmo->drawOverlay(out);
    m_select->drawOverlay(out);
    if (m_tool)
        m_tool->drawOverlay(out);
}

std::optional<Gizmo> ToolChain::gizmo() const {
    return m_gizmo->gizmo();
}

} // namespace ui
