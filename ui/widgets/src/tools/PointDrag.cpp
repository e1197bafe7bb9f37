#include "patchwork/ui/tools/PointDrag.h"

#include "patchwork/ui/views/Gizmo.h"

#include "patchwork/editor/Editor.h"
#include "patchwork/editor/Picking.h"

#include <QKeyEvent>

#include <glm/geometric.hpp>

namespace ui {

char axisOfKey(int key) {
    switch (key) {
    case Qt::Key_X:
        return 'x';
    case Qt::Key_Y:
        return 'y';
    case Qt::Key_Z:
        return 'z';
    default:
        return 0;
    }
}

void PointDrag::arm(const QPointF& press, const glm::dvec3& grabbed) {
    m_state = State::Pending;
    m_press = m_last = press;
    m_grabbed = grabbed;
}

void PointDrag::move(const QPointF& position) {
    m_last = position;
    if (m_state == State::Pending) {
        if ((position - m_press).manhattanLength() < kDragThresholdPixels)
            return;
        begin();
    }
    if (m_state == State::Dragging)
        dragTo(position);
}

void PointDrag::begin() {
    m_state = State::Dragging;
    m_typed.clear();
    m_snapCue.reset();
    editor::Document& document = m_host.toolDocument();
    // The grid as drawn now: the spacing does not change under the drag as the scene grows.
    const core::Bounds b = document.scene().bounds();
    m_drag.setGridSnap(m_host.snapToGrid() && !b.empty() ? sceneGridStep(b) : 0.0);
    std::vector<glm::dvec3> start;
    for (const auto& ref : document.selectedPoints())
        start.push_back(*document.pointPosition(ref));
    m_drag.begin(document.selectedPoints(), std::move(start), m_grabbed, m_host.cursorRay(m_press));
    m_pushed = false;
}

void PointDrag::dragTo(const QPointF& position) {
    const core::Camera& camera = m_host.camera();
    auto to = m_drag.destination(camera, m_host.cursorRay(position));
    if (!to)
        return;
    QString snapped = m_drag.gridSnap() > 0 ? toolText("grid") : QString();
    const QSize size = m_host.viewSize();
    if (m_host.snapToPoints())
        if (const auto target = editor::pickSnapTarget(m_host.toolDocument(), camera,
                                                       {position.x(), position.y()}, size.width(),
                                                       size.height(), kPickRadiusPixels, m_drag.points())) {
            to = target->position;
            if (const char a = m_drag.axis()) { // held to an axis: only that coordinate moves
                glm::dvec3 held = m_drag.anchor();
                held[a - 'x'] = target->position[a - 'x'];
                to = held;
            }
            snapped = target->what;
        }
    if (snapped.isEmpty())
        m_snapCue.reset();
    else
        m_snapCue = *to;
    const glm::dvec3 delta = *to - m_drag.anchor();
    if (!m_host.toolEditor().moveControlPoints(m_drag.points(), m_drag.start(),
                                               m_drag.positionsWithAnchorAt(*to), m_drag.id()))
        return;
    m_pushed = true;
    const char axis = m_drag.axis();
    m_host.showStatus(toolText("Moving %n point(s) by (%1, %2, %3)%4%5 · type a distance, Enter",
                         int(m_drag.points().size()))
                          .arg(delta.x, 0, 'g', 6)
                          .arg(delta.y, 0, 'g', 6)
                          .arg(delta.z, 0, 'g', 6)
                          .arg(axis ? toolText(" along %1").arg(QChar(axis).toUpper()) : QString())
                          .arg(snapped.isEmpty() ? QString() : toolText(", snapped to %1").arg(snapped)));
}

void PointDrag::release() {
    if (m_state != State::Idle)
        finish();
}

void PointDrag::finish() {
    m_drag.end();
    m_state = State::Idle;
    m_pushed = false;
    m_snapCue.reset();
    m_typed.clear();
    m_host.redraw();
}

bool PointDrag::key(QKeyEvent* event) {
    if (dragging()) {
        switch (m_typed.feed(event)) {
        case TypedNumber::Outcome::Edited:
            m_host.showStatus(m_typed.prompt());
            return true;
        case TypedNumber::Outcome::Enter:
            applyTypedDistance();
            return true;
        case TypedNumber::Outcome::NotMine:
            break;
        }
        if (event->key() == Qt::Key_Escape) { // put everything back where it was
            if (m_pushed)
                m_host.toolEditor().cancelDrag(m_drag.id());
            finish();
            m_host.showStatus(toolText("Drag cancelled"));
            return true;
        }
    }
    const char axis = event->isAutoRepeat() ? 0 : axisOfKey(event->key());
    if (!axis)
        return false;
    m_drag.setAxis(axis);
    if (dragging())
        dragTo(m_last);
    return true;
}

bool PointDrag::keyRelease(QKeyEvent* event) {
    const char axis = axisOfKey(event->key());
    if (event->isAutoRepeat() || !axis || axis != m_drag.axis())
        return false;
    m_drag.setAxis(0);
    if (dragging())
        dragTo(m_last);
    return true;
}

void PointDrag::applyTypedDistance() {
    bool ok = false;
    const double distance = m_typed.text().toDouble(&ok);
    const char axis = m_drag.axis();
    if (!ok || !axis) {
        m_host.showStatus(ok ? toolText("A typed distance needs an axis: hold X, Y or Z, or drag a "
                                  "gizmo arrow")
                             : toolText("Not a number: %1").arg(m_typed.text()));
        m_typed.clear();
        return;
    }
    const glm::dvec3 delta = distance * glm::dvec3(axis == 'x', axis == 'y', axis == 'z');
    if (m_host.toolEditor().moveControlPoints(m_drag.points(), m_drag.start(), m_drag.positions(delta),
                                              m_drag.id()))
        m_host.showStatus(toolText("Moved %n point(s) %1 along %2", int(m_drag.points().size()))
                              .arg(distance)
                              .arg(QChar(axis).toUpper()));
    finish(); // the drag is over; releasing the button changes nothing more
}

void PointDrag::drawOverlay(ToolOverlay& out) const {
    if (!m_snapCue || !dragging())
        return;
    const core::Camera& camera = m_host.camera();
    addSnapCue(out.handles, *m_snapCue, camera,
               4.0 * camera.worldPerPixel(glm::dot(*m_snapCue - camera.eye, camera.forward()),
                                          m_host.viewSize().height()));
}

} // namespace ui
