#pragma once
// The modelling workspace's views: top, front and right orthographic beside the perspective
// one (Rhino's arrangement: top | perspective over front | right), sharing one display
// tessellation. One view is active (outlined; pressed or focused last): the render window
// traces it, Frame Selection frames it, and Space maximises it and brings the four back.
#include "patchwork/editor/CameraControl.h"

#include <QWidget>

#include <array>
#include <functional>

namespace editor {
class Editor;
}

namespace ui {

class Viewport;

class ViewLayout : public QWidget {
    Q_OBJECT
public:
    explicit ViewLayout(editor::Editor* editor, QWidget* parent = nullptr);

    Viewport* view(editor::StandardView kind) const;
    Viewport* activeView() const { return m_active; }
    void setActiveView(Viewport* view);
    const std::array<Viewport*, 4>& views() const { return m_views; }
    void forEachView(const std::function<void(Viewport&)>& f) const;

    // Only the active view, filling the layout; and back to four.
    void setMaximized(bool maximized);
    bool isMaximized() const { return m_maximized; }
    void toggleMaximized() { setMaximized(!m_maximized); }

signals:
    void activeViewChanged(Viewport* view);
    void activeCameraChanged(); // the active view's camera moved, or another view became active
    void maximizedChanged(bool maximized);

private:
    std::array<Viewport*, 4> m_views{};
    Viewport* m_active = nullptr;
    bool m_maximized = false;
};

} // namespace ui
