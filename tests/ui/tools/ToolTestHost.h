#pragma once
// A view for the tools with no window and no GL: a document with one flat patch, a camera, a
// size, snapping switches, and a record of what the tools said and did. Pixel positions of
// world points come from the camera's own frame, checked against Camera::ray.
#include "patchwork/ui/tools/ViewportTool.h"
#include "patchwork/ui/views/DisplayMeshCache.h"

#include "patchwork/editor/Document.h"
#include "patchwork/editor/Editor.h"

#include "patchwork/modeling/Primitives.h"

#include <QKeyEvent>
#include <QWidget>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace tool_tests {

// The patch every test starts with: the square [-2, 2]^2 in z = 0, (u, v) = ((x + 2) / 4, (y + 2) / 4).
inline glm::dvec2 uvOnSquare(const glm::dvec3& p) { return {(p.x + 2) / 4, (p.y + 2) / 4}; }

class Host : public ui::ToolHost {
public:
    explicit Host(editor::StandardView kind = editor::StandardView::Perspective) : m_kind(kind) {
        // Added and then made the document's starting state: every undo step is a tool's.
        m_patch = *m_editor.addPatch(modeling::plane({-2, -2, 0}, {4, 0, 0}, {0, 4, 0}), "Square");
        m_document.reset(m_document.scene());
        m_document.setCurrentPatch(0);
        m_camera = core::Camera{{0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 40};
        if (kind == editor::StandardView::Front) // looking along +y at the XZ plane
            m_camera = core::Camera{{0, -10, 0}, {0, 0, 0}, {0, 0, 1}, 40, 8};
    }
    core::ObjectId patch() const { return m_patch; }

    editor::Editor& toolEditor() override { return m_editor; }
    editor::Document& toolDocument() override { return m_document; }
    editor::StandardView kind() const override { return m_kind; }
    const core::Camera& camera() const override { return m_camera; }
    void setCamera(const core::Camera& camera) override { m_camera = camera, ++cameraMoves; }
    QSize viewSize() const override { return {kWidth, kHeight}; }
    core::Ray cursorRay(const QPointF& p) const override { return m_camera.ray(p.x(), p.y(), kWidth, kHeight); }
    const std::map<core::ObjectId, core::TriangleMesh>& displayMeshes() override {
        m_cache.invalidateAll(); // edits since the last call: the view's document signals do this
        return m_cache.meshes(m_document);
    }
    bool snapToGrid() const override { return gridSnap; }
    bool snapToPoints() const override { return pointSnap; }
    QWidget* toolWidget() override { return &m_widget; }
    void setToolCursor(Qt::CursorShape shape) override { cursor = shape; }
    void showStatus(const QString& text) override { status = text; }
    void showHover(const QString& text) override { hover = text; }
    void redraw() override { ++redraws; }

    // Where world point p appears, in pixels (x right, y down), by the camera's frame.
    QPointF pixelOf(const glm::dvec3& p) const {
        const glm::dvec3 f = m_camera.forward(), r = m_camera.right(), u = m_camera.trueUp();
        const glm::dvec3 d = p - m_camera.eye;
        const double h = m_camera.orthographic() ? 0.5 * m_camera.orthographicHeight
                                                 : std::tan(glm::radians(m_camera.fovyDegrees) / 2);
        const double depth = m_camera.orthographic() ? 1.0 : glm::dot(d, f);
        const double aspect = double(kWidth) / kHeight;
        const double sx = glm::dot(d, r) / depth, sy = glm::dot(d, u) / depth;
        const QPointF pixel((sx / (aspect * h) + 1) * kWidth / 2, (1 - sy / h) * kHeight / 2);
        // The frame read right: the ray through that pixel passes through p.
        const core::Ray ray = cursorRay(pixel);
        const glm::dvec3 off = d - ray.direction * glm::dot(p - ray.origin, ray.direction) - (ray.origin - m_camera.eye);
        EXPECT_LT(glm::length(off), 1e-9);
        return pixel;
    }
    // Where the ray through a pixel meets the plane z = 0 (y = 0 for the front view).
    glm::dvec3 onPlane(const QPointF& pixel, int axis = 2) const {
        const core::Ray ray = cursorRay(pixel);
        return ray.origin + ray.direction * (-ray.origin[axis] / ray.direction[axis]);
    }
    glm::dvec3 point(int i, int j) const { return *m_document.pointPosition({m_patch, i, j}); }

    static constexpr int kWidth = 400, kHeight = 300;
    bool gridSnap = false, pointSnap = false;
    QString status, hover;
    Qt::CursorShape cursor = Qt::ArrowCursor;
    int redraws = 0, cameraMoves = 0;

private:
    editor::Document m_document;
    editor::Editor m_editor{&m_document};
    editor::StandardView m_kind;
    core::Camera m_camera;
    ui::DisplayMeshCache m_cache;
    QWidget m_widget;
    core::ObjectId m_patch = 0;
};

inline ui::ToolInput at(QPointF p, QPointF previous = {}, Qt::MouseButton button = Qt::LeftButton,
                        Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    return {p, previous.isNull() ? p : previous, button, modifiers};
}

// A key press as the view would pass it on ("1" has text, Enter and Esc none).
inline QKeyEvent key(int k, const QString& text = {}) {
    return QKeyEvent(QEvent::KeyPress, k, Qt::NoModifier, text);
}
inline QKeyEvent keyUp(int k) { return QKeyEvent(QEvent::KeyRelease, k, Qt::NoModifier); }

// Types a number and Enter into `take` (a tool's key handler); true when every key was taken.
template <class Take> bool typeNumber(const QString& number, Take take) {
    for (const QChar c : number) {
        QKeyEvent e = key(c == '.' ? Qt::Key_Period : c == '-' ? Qt::Key_Minus : Qt::Key_0 + (c.unicode() - '0'), QString(c));
        if (!take(&e))
            return false;
    }
    QKeyEvent enter = key(Qt::Key_Return);
    return take(&enter);
}

} // namespace tool_tests
