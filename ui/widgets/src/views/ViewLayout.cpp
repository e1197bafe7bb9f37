#include "patchwork/ui/views/ViewLayout.h"

#include "patchwork/ui/views/DisplayMeshCache.h"
#include "patchwork/ui/views/Viewport.h"

#include <QGridLayout>

namespace ui {

using editor::StandardView;

ViewLayout::ViewLayout(editor::Editor* editor, QWidget* parent) : QWidget(parent) {
    setObjectName("ViewLayout");
    auto cache = std::make_shared<DisplayMeshCache>();
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setSpacing(2);
    const std::array<StandardView, 4> kinds{StandardView::Top, StandardView::Perspective,
                                            StandardView::Front, StandardView::Right};
    for (int k = 0; k < 4; ++k) {
        auto* v = new Viewport(editor, cache, kinds[size_t(k)], this);
        v->setMinimumSize(160, 120);
        m_views[size_t(kinds[size_t(k)])] = v;
        grid->addWidget(v, k / 2, k % 2);
        connect(v, &Viewport::activated, this, [this, v] { setActiveView(v); });
        connect(v, &Viewport::cameraChanged, this, [this, v] {
            if (v == m_active)
                emit activeCameraChanged();
        });
    }
    setActiveView(view(StandardView::Perspective));
}

Viewport* ViewLayout::view(StandardView kind) const {
    return m_views[size_t(kind)];
}

void ViewLayout::forEachView(const std::function<void(Viewport&)>& f) const {
    for (Viewport* v : m_views)
        f(*v);
}

void ViewLayout::setActiveView(Viewport* active) {
    if (active == m_active)
        return;
    m_active = active;
    for (Viewport* v : m_views)
        v->setActive(v == active);
    if (m_maximized) // the maximised one is the active one
        for (Viewport* v : m_views)
            v->setVisible(v == active);
    emit activeViewChanged(active);
    emit activeCameraChanged();
}

void ViewLayout::setMaximized(bool maximized) {
    if (maximized == m_maximized)
        return;
    m_maximized = maximized;
    for (Viewport* v : m_views)
        v->setVisible(!maximized || v == m_active);
    m_active->setFocus();
    emit maximizedChanged(maximized);
}

} // namespace ui
