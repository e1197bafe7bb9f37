// The render window renders what a user asks for: a size of its own saved with the scene (the
// command line renders the saved file to the same pixels), a region re-rendered alone through the
// crop path (bit for bit the whole frame's), the viewport's render frame covering what the render
// shows, and a picture that fits, zooms and pans while the film keeps its size.
#include "GuiFixture.h"

#include "patchwork/ui/windows/ImageView.h"
#include "patchwork/ui/windows/RenderSizeBox.h"

#include <QComboBox>
#include <QProcess>
#include <QSpinBox>
#include <QTemporaryDir>

using namespace gui_tests;
using namespace ui;

class RenderWindowTest : public GuiFixture {
    Q_OBJECT

    // PATCHWORK_SHOTS=DIR: the windows as a user sees them, for looking at (not compared).
    static void shoot(QWidget* w, const QString& name) {
        if (qEnvironmentVariableIsSet("PATCHWORK_SHOTS"))
            w->grab().save(qEnvironmentVariable("PATCHWORK_SHOTS") + "/" + name + ".png");
    }

    void renderAndWait(RenderWindow* rw) {
        QSignalSpy done(rw, &RenderWindow::renderFinished);
        rw->startRender();
        QVERIFY(done.wait(120000));
    }

private slots:
    void aSizedRenderEqualsTheCommandLinesRenderOfTheSavedScenePixelForPixel() {
        openDemo("rational-sphere.s3d");
        RenderWindow* rw = m_window->renderWindow();
        rw->show();
        // Full HD from the presets: the scene's size, one undo step.
        QComboBox* preset = rw->sizeBox()->presetBox();
        preset->setCurrentIndex(preset->findText("1920 x 1080 (Full HD)"));
        QVERIFY(doc()->scene().renderSize == (core::ImageSize{1920, 1080}));
        QVERIFY(doc()->undoText().contains("1920"));
        renderAndWait(rw);
        QCOMPARE(rw->renderer().film()->width(), 1920);
        QCOMPARE(rw->frame().width, 1920);
        QCOMPARE(rw->frame().height, 1080);
        QTemporaryDir dir;
        const QString scene = dir.filePath("sphere.s3d");
        QVERIFY(m_window->saveTo(scene));
        // The command line, without --size, at the size the scene was saved with.
        QProcess cli;
        cli.start(QStringLiteral(PATCHWORK_CLI), {"render", scene, "-o", dir.filePath("cli.png")});
        QVERIFY(cli.waitForFinished(120000));
        QCOMPARE(cli.exitCode(), 0);
        const io::Rgb8Image theirs = io::readRgb8(dir.filePath("cli.png").toStdString());
        QCOMPARE(theirs.width, 1920);
        QCOMPARE(theirs.height, 1080);
        const std::vector<uint8_t> ours = io::toSrgb8(rw->frame());
        QVERIFY(ours == theirs.rgb);
        // Undo takes the size back: the view's again.
        doc()->undo();
        QVERIFY(!doc()->scene().renderSize);
        QCOMPARE(preset->currentIndex(), 0);
    }

    void aRegionReRendersAloneAndEqualsTheWholeFramesPixelsBitForBit() {
        openDemo("trimmed-sphere.s3d");
        RenderWindow* rw = m_window->renderWindow();
        rw->show();
        QVERIFY(edits()->setRenderSize(core::ImageSize{320, 240}));
        renderAndWait(rw);
        const io::RgbImage whole = rw->frame();
        // Scribble over the frame, then re-render a region: only it is traced, as before.
        const QRect region(97, 61, 83, 58);
        std::fill(const_cast<io::RgbImage&>(rw->frame()).linear.begin(),
                  const_cast<io::RgbImage&>(rw->frame()).linear.end(), -1.0f);
        QSignalSpy done(rw, &RenderWindow::renderFinished);
        rw->imageView()->setRegion(region); // what a drag on the picture ends with
        QVERIFY(done.wait(60000));
        const render::Film* film = rw->renderer().film();
        QCOMPARE(film->width(), region.width());
        QCOMPARE(film->height(), region.height());
        QCOMPARE(film->originX(), region.x());
        size_t outside = 0;
        for (int y = 0; y < 240; ++y)
            for (int x = 0; x < 320; ++x)
                for (int k = 0; k < 3; ++k) {
                    const size_t i = 3 * (size_t(y) * 320 + x) + k;
                    if (region.contains(x, y))
                        QCOMPARE(rw->frame().linear[i], whole.linear[i]); // bit for bit
                    else
                        outside += rw->frame().linear[i] != -1.0f;
                }
        QCOMPARE(outside, size_t(0)); // nothing else traced
        // Esc clears the region: the next render is the whole frame again.
        rw->imageView()->setFocus();
        QTest::keyClick(rw->imageView(), Qt::Key_Escape);
        QVERIFY(rw->imageView()->region().isEmpty());
        renderAndWait(rw);
        QCOMPARE(rw->renderer().film()->width(), 320);
        QVERIFY(rw->frame().linear == whole.linear);
    }

    void theRenderFrameInTheViewportCoversWhatTheRenderShows() {
        openDemo("rational-sphere.s3d");
        Viewport* v = view();
        v->setShowControlNet(false);
        v->setShowGrid(false);
        v->setShowTitle(false);
        v->setDisplayTessellation(32);
        // A render narrower than the view (1:2): the frame is the view's height tall, centred.
        constexpr int kW = 150, kH = 300;
        QVERIFY(edits()->setRenderSize(core::ImageSize{kW, kH}));
        const auto frame = v->renderFrame();
        QVERIFY(frame);
        QVERIFY(std::abs(frame->height() - v->height()) < 1e-9);
        QVERIFY(std::abs(frame->width() - v->height() * 0.5) < 1e-9);
        QVERIFY2(frame->width() < v->width(), "the view is narrower than half its height");
        if (qEnvironmentVariableIsSet("PATCHWORK_SHOTS")) // a GL view grabs its own frame
            v->grabFramebuffer().save(qEnvironmentVariable("PATCHWORK_SHOTS") + "/viewport-render-frame.png");
        // Outside the frame is dimmed: darker than the background.
        const QRgb side = v->grabFramebuffer().pixel(1, v->height() / 2);
        QVERIFY(qGray(side) < qGray(backgroundPixel()));
        v->setShowRenderFrame(false); // its outline and size label are not the scene
        const QImage shown = v->grabFramebuffer();
        RenderWindow* rw = m_window->renderWindow(); // the active view: the perspective one
        renderAndWait(rw);
        QCOMPARE(rw->frame().width, kW);
        QCOMPARE(rw->frame().height, kH);
        // Each viewport pixel inside the frame against the render's ray through the same place
        // of its film (the render camera at kW x kH, where the frame maps the pixel).
        const render::RenderScene scene(doc()->snapshot(), rw->settings().geometry);
        const core::Camera& camera = rw->renderer().job()->camera;
        render::RayStats stats;
        size_t both = 0, either = 0;
        for (int py = 0; py < v->height(); ++py)
            for (int px = int(std::ceil(frame->left())); px < int(frame->right()); ++px) {
                const double fx = (px + 0.5 - frame->x()) / frame->width() * kW;
                const double fy = (py + 0.5 - frame->y()) / frame->height() * kH;
                const bool traced =
                    scene.intersect(camera.ray(fx, fy, kW, kH), 0, std::numeric_limits<double>::infinity(), stats)
                        .has_value();
                const bool onScreen = !isBackground(shown.pixel(px, py));
                both += traced && onScreen;
                either += traced || onScreen;
            }
        QVERIFY(both > 1000); // the sphere is in the picture
        const double iou = double(both) / double(either);
        QVERIFY2(iou >= 0.995, qPrintable(QString("IoU %1").arg(iou)));
    }

    void thePictureFitsZoomsAndPansWhileTheFilmKeepsItsSize() {
        openDemo("rational-sphere.s3d");
        RenderWindow* rw = m_window->renderWindow();
        rw->show();
        rw->resize(900, 600);
        QVERIFY(edits()->setRenderSize(core::ImageSize{1920, 1080}));
        renderAndWait(rw);
        shoot(rw, "render-window-1920x1080-fitted");
        ImageView* iv = rw->imageView();
        QVERIFY(iv->fitted());
        QVERIFY(iv->zoom() < 1); // a 1920-wide film in a smaller window: all of it, reduced
        QVERIFY(std::abs(iv->zoom() * 1920 - std::min(iv->width(), int(iv->height() * 1920.0 / 1080))) <= 1);
        // The wheel zooms about the cursor: the film point under it stays.
        const QPointF cursor(iv->width() * 0.3, iv->height() * 0.6);
        const QPointF before = iv->toFilm(cursor);
        QWheelEvent wheel(cursor, iv->mapToGlobal(cursor), {}, {0, 240}, Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(iv, &wheel);
        QVERIFY(!iv->fitted());
        const QPointF after = iv->toFilm(cursor);
        QVERIFY(std::hypot(after.x() - before.x(), after.y() - before.y()) < 1e-6);
        // 1 shows a film pixel a screen pixel; F fits again. Saving writes the whole film.
        iv->setFocus();
        QTest::keyClick(iv, Qt::Key_1);
        QCOMPARE(iv->zoom(), 1.0);
        QTest::keyClick(iv, Qt::Key_F);
        QVERIFY(iv->fitted());
        QCOMPARE(rw->frame().width, 1920);
        QCOMPARE(int(rw->frame().linear.size()), 1920 * 1080 * 3);
    }
};

QTEST_MAIN(RenderWindowTest)
#include "RenderWindowTests.moc"
