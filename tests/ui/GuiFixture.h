#pragma once
// What the editor's GUI tests share: the main window shown fresh for each test function and
// closed after it, the demo scenes, pixel and geometry helpers, driving menus whose modal
// dialogs are answered on the dialog itself, and mouse drags in whole pixels. Runs under Xvfb
// (xcb), not offscreen (see ecosystem.md).
#include "GuiTestSetup.h"

#include "patchwork/ui/views/Viewport.h"
#include "patchwork/ui/windows/MainWindow.h"
#include "patchwork/ui/windows/RenderWindow.h"

#include "patchwork/editor/Document.h"
#include "patchwork/editor/Editor.h"
#include "patchwork/editor/Picking.h"

#include "patchwork/core/Evaluator.h"
#include "patchwork/core/Lighting.h"
#include "patchwork/io/ImageFile.h"
#include "patchwork/render/Film.h"
#include "patchwork/render/RenderScene.h"

#include <QApplication>
#include <QMouseEvent>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>

#include <glm/geometric.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>

namespace gui_tests {

inline const QString kScenes = QStringLiteral(PATCHWORK_SCENES_DIR);

inline QRgb backgroundPixel() {
    auto channel = [](double linear) { return int(std::lround(core::linearToSrgb(linear) * 255)); };
    return qRgb(channel(core::kBackground.x), channel(core::kBackground.y), channel(core::kBackground.z));
}

inline bool isBackground(QRgb p) {
    const QRgb b = backgroundPixel();
    return std::abs(qRed(p) - qRed(b)) <= 2 && std::abs(qGreen(p) - qGreen(b)) <= 2 &&
           std::abs(qBlue(p) - qBlue(b)) <= 2;
}

// Where the cursor ray meets the plane through `anchor` facing the camera.
inline glm::dvec3 onDragPlane(const core::Camera& c, const QPointF& p, int w, int h,
                              const glm::dvec3& anchor) {
    const core::Ray r = c.ray(p.x(), p.y(), w, h);
    const double t = glm::dot(anchor - r.origin, c.forward()) / glm::dot(r.direction, c.forward());
    return r.origin + t * r.direction;
}

inline glm::dvec3 at(const core::BSplineSurface& s, double u, double v) {
    return core::evaluateDeBoor(s, u, v).position;
}

inline glm::dvec3 normalAt(const core::BSplineSurface& s, double u, double v) {
    const core::SurfacePoint p = core::evaluateDeBoor(s, u, v);
    return glm::normalize(glm::cross(p.du, p.dv));
}

// Max distance between f(u, v) and g(map(u, v)) over an 11 x 11 grid of f's domain.
template <class Map>
double gap(const core::BSplineSurface& f, const core::BSplineSurface& g, Map map) {
    const auto [u0, u1] = f.domain(core::ParamDir::U);
    const auto [v0, v1] = f.domain(core::ParamDir::V);
    double worst = 0;
    for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j) {
            const double u = u0 + (u1 - u0) * i / 10, v = v0 + (v1 - v0) * j / 10;
            worst = std::max(worst, glm::length(map(at(f, u, v)) - at(g, u, v)));
        }
    return worst;
}

// The base of every GUI test class: QTest finds init and cleanup here.
class GuiFixture : public QObject {
    Q_OBJECT
public:
    static void initMain() { setUpApplication(); }

protected:
    std::unique_ptr<ui::MainWindow> m_window;
    editor::Document* doc() { return m_window->document(); }
    editor::Editor* edits() { return m_window->editor(); }
    ui::Viewport* view() { return m_window->viewport(); }
    const core::PatchObject& current() { return *doc()->patch(doc()->currentPatch()); }

    void openDemo(const QString& name = "two-patches.s3d") {
        QVERIFY(m_window->openFile(kScenes + "/" + name, true));
        QTest::qWait(50);
    }
    QPointF windowPosition(const glm::dvec3& p) {
        const auto w = editor::projectToWindow(doc()->viewCamera(), p, view()->width(), view()->height());
        return w ? QPointF(w->x, w->y) : QPointF(-1, -1);
    }
    QAction* action(const QString& text) {
        QAction* a = findAction(*m_window, text);
        if (!a)
            qFatal("no action %s", qPrintable(text));
        return a;
    }
    // Triggers the action and answers the modal dialog it opens with `answer` (then OK).
    template <class Dialog>
    void answer(const QString& text, std::function<void(Dialog&)> fill, bool accept = true) {
        bool seen = false;
        QTimer::singleShot(0, this, [&] {
            auto* d = qobject_cast<Dialog*>(QApplication::activeModalWidget());
            QVERIFY(d);
            seen = true;
            fill(*d);
            accept ? d->accept() : d->reject();
        });
        action(text)->trigger();
        QVERIFY(seen);
    }

    // Whole pixels throughout (QTest presses at integer positions): a drag of 37 pixels is 37.
    void drag(ui::Viewport* v, QPointF from, QPointF to) {
        from = QPointF(from.toPoint()), to = QPointF(to.toPoint());
        QTest::mousePress(v, Qt::LeftButton, {}, from.toPoint());
        for (double f : {0.3, 1.0}) { // past the drag threshold, then to the end
            const QPointF p = from + f * (to - from);
            QMouseEvent move(QEvent::MouseMove, p, v->mapToGlobal(p), Qt::NoButton,
                             Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(v, &move);
        }
    }
    void release(ui::Viewport* v, QPointF at) { QTest::mouseRelease(v, Qt::LeftButton, {}, at.toPoint()); }

    // The ray tracer's coverage against the viewport's silhouette, and the render window
    // showing exactly its film, for the current view.
    void checkCoverageAgainstTheViewport(ui::Viewport* shownView = nullptr) {
        ui::Viewport* v = shownView ? shownView : view();
        v->setShowControlNet(false);
        v->setShowGrid(false);
        v->setShowTitle(false);
        v->setDisplayTessellation(32);
        const QImage frame = v->grabFramebuffer();
        // Ray-trace through the render window, at the viewport's size and camera.
        ui::RenderWindow* rw = m_window->renderWindow();
        QSignalSpy done(rw, &ui::RenderWindow::renderFinished);
        rw->startRender();
        QVERIFY(done.wait(60000));
        const render::Film* film = rw->renderer().film();
        QVERIFY(film);
        QCOMPARE(film->width(), v->width());
        QCOMPARE(film->height(), v->height());
        // Coverage of the ray tracer: a primary ray per pixel centre.
        const render::RenderScene scene(doc()->snapshot(), rw->settings().geometry);
        const core::Camera& cam = v->camera();
        size_t both = 0, either = 0;
        render::RayStats stats;
        for (int y = 0; y < film->height(); ++y)
            for (int x = 0; x < film->width(); ++x) {
                const bool traced =
                    scene
                        .intersect(cam.ray(x + 0.5, y + 0.5, film->width(), film->height()), 0,
                                   std::numeric_limits<double>::infinity(), stats)
                        .has_value();
                const bool shown = !isBackground(frame.pixel(x, y));
                both += traced && shown;
                either += traced || shown;
            }
        const double iou = double(both) / double(either);
        QVERIFY2(iou >= 0.995, qPrintable(QString("IoU %1").arg(iou)));
        // And the render window shows exactly its film (sRGB, 8 bits), pixel for pixel.
        QCOMPARE(rw->image().size(), v->size());
        const std::vector<uint8_t> expected = io::toSrgb8(render::toImage(*film));
        const QImage shown = rw->image().convertToFormat(QImage::Format_RGB888);
        size_t wrong = 0;
        for (int y = 0; y < shown.height(); ++y)
            for (int x = 0; x < shown.width(); ++x) {
                const QRgb p = shown.pixel(x, y);
                const size_t i = (size_t(y) * shown.width() + x) * 3;
                wrong += qRed(p) != expected[i] || qGreen(p) != expected[i + 1] ||
                         qBlue(p) != expected[i + 2];
            }
        QCOMPARE(wrong, size_t(0));
    }


private slots:
    void init() { m_window = showMainWindow(); }
    void cleanup() {
        closeMainWindow(m_window);
        QSettings().remove("snap"); // snapping is remembered: no test leaves it on for others
    }
};

} // namespace gui_tests
