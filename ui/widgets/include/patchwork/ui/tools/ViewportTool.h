#pragma once
// The viewport's interaction modes as tools. A viewport forwards its mouse, key and wheel events
// to its tools in turn (docs/architecture.md says in which order); a tool that takes a press
// gets the moves and the release until that release. Tools see the view only through
// ToolHost, so each is tested on its own with a host that has no GL.
#include "patchwork/ui/views/Overlays.h"

#include "patchwork/editor/CameraControl.h"

#include "patchwork/core/Camera.h"
#include "patchwork/core/Scene.h"
#include "patchwork/core/Tessellator.h"

#include <QPointF>
#include <QSize>
#include <QString>
#include <Qt>

#include <map>

class QKeyEvent;
class QWidget;

namespace editor {
class Document;
class Editor;
} // namespace editor

namespace ui {

// The tools' messages, translated in one context ("ui::ViewportTool"); %n takes `n`.
QString toolText(const char* text, int n = -1);

// What a tool may ask of and do to the view it works in.
class ToolHost {
public:
    virtual ~ToolHost() = default;
    virtual editor::Editor& toolEditor() = 0;
    virtual editor::Document& toolDocument() = 0;
    virtual editor::StandardView kind() const = 0;
    virtual const core::Camera& camera() const = 0;
    virtual void setCamera(const core::Camera& camera) = 0;
    virtual QSize viewSize() const = 0;
    virtual core::Ray cursorRay(const QPointF& position) const = 0;
    // The display tessellation of every visible patch (what picking hits).
    virtual const std::map<core::ObjectId, core::TriangleMesh>& displayMeshes() = 0;
    virtual bool snapToGrid() const = 0;
    virtual bool snapToPoints() const = 0;
    virtual QWidget* toolWidget() = 0; // the parent of a tool's widgets (a rubber band)
    virtual void setToolCursor(Qt::CursorShape shape) = 0;
    virtual void showStatus(const QString& text) = 0;
    virtual void showHover(const QString& text) = 0;
    virtual void redraw() = 0;
};

// A mouse event as the tools see it: where, which button (for presses and releases), which
// modifiers, and the last position the view saw (moves' deltas).
struct ToolInput {
    QPointF position;
    QPointF previous;
    Qt::MouseButton button = Qt::NoButton;
    Qt::KeyboardModifiers modifiers;
    bool shift() const { return modifiers & Qt::ShiftModifier; }
    bool alt() const { return modifiers & Qt::AltModifier; }
};

// What a tool draws over the view: lines among the geometry (depth-tested, a hole's outline on
// its patch) and handles over everything (the gizmo, a snap cue, a curve being drawn).
struct ToolOverlay {
    LineList scene;
    LineList handles;
};

class ViewportTool {
public:
    explicit ViewportTool(ToolHost& host) : m_host(host) {}
    virtual ~ViewportTool() = default;
    ViewportTool(const ViewportTool&) = delete;
    ViewportTool& operator=(const ViewportTool&) = delete;

    // A press the tool takes (true) makes it the view's until the release.
    virtual bool press(const ToolInput&) { return false; }
    virtual void move(const ToolInput&) {}
    virtual void release(const ToolInput&) {}
    // The cursor moving with no button down; true: the tool used it, later tools do not see it.
    virtual bool hover(const ToolInput&) { return false; }
    // A key pressed or released; true: taken.
    virtual bool key(QKeyEvent*) { return false; }
    virtual bool keyRelease(QKeyEvent*) { return false; }
    // The wheel turned by `steps` notches at `position`; true: taken.
    virtual bool wheel(const QPointF& /*position*/, double /*steps*/) { return false; }
    // Esc from outside, or the tool replaced: whatever it was doing is undone.
    virtual void cancel() {}
    virtual void drawOverlay(ToolOverlay&) const {}
    // A one-use tool (a hole, a curve) says it is done; the view then drops it.
    virtual bool finished() const { return false; }

protected:
    ToolHost& host() const { return m_host; }

private:
    ToolHost& m_host;
};

} // namespace ui
