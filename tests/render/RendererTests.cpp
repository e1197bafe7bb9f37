// Threads, tiles, passes, cancellation, and well-defined pixels.
#include "RenderTestSupport.h"

#include "TempDir.h"

#include "patchwork/io/ImageFile.h"
#include "patchwork/render/ProgressiveRenderer.h"
#include "patchwork/render/TileSchedule.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

using namespace render;
using namespace render_test;

namespace {

RenderJob smallJob(const core::Scene& scene, int spp = 1) {
    RenderJob job;
    job.width = 96;
    job.height = 72;
    job.settings.samplesPerPixel = spp;
    job.camera = scene.effectiveCamera(double(job.width) / job.height);
    return job;
}

bool sameFilm(const Film& a, const Film& b) {
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if (a.pixel(x, y) != b.pixel(x, y))
                return false;
    return true;
}

} // namespace

TEST(Tiles, EveryPixelBelongsToExactlyOneTile) {
    for (auto [w, h, threads] : {std::tuple{800, 600, 2}, {97, 33, 8}, {1, 1, 1}, {33, 400, 4}}) {
        std::vector<int> covered(size_t(w) * h, 0);
        const auto tiles = makeTiles(w, h, threads);
        for (const Tile& t : tiles) {
            EXPECT_GE(t.width, 1);
            EXPECT_LE(t.width, 32);
            for (int y = t.y; y < t.y + t.height; ++y)
                for (int x = t.x; x < t.x + t.width; ++x)
                    ++covered[size_t(y) * w + x];
        }
        for (int c : covered)
            ASSERT_EQ(c, 1);
        if (w * h >= 800 * 600) {
            EXPECT_GE(tiles.size(), 8u * threads);
        }
        // Centre first.
        const Tile& first = tiles.front();
        EXPECT_LE(std::abs(first.x + first.width / 2 - w / 2), 32);
    }
}

TEST(Passes, SamplesAddUpToTheTargetExactlyOnce) {
    for (int spp : {1, 2, 3, 7, 16}) {
        const auto passes = makePasses(spp, true);
        EXPECT_EQ(passes.front().blockSize, 8);
        int next = 0;
        for (size_t i = 1; i < passes.size(); ++i) {
            EXPECT_EQ(passes[i].firstSample, next);
            next += passes[i].sampleCount;
        }
        EXPECT_EQ(next, spp);
    }
}

TEST(BlockingRender, EveryPixelGetsExactlyTheRequestedSamples) {
    const auto scene = loadScene("two-patches.s3d");
    const RenderScene rs(scene, {});
    const RenderJob job = smallJob(*scene, 3);
    const RenderResult r = renderBlocking(rs, job);
    for (int y = 0; y < job.height; ++y)
        for (int x = 0; x < job.width; ++x)
            ASSERT_EQ(r.film.samples(x, y), 3u);
}

TEST(BlockingRender, OneAndTwoThreadsGiveIdenticalImages) {
    for (const char* name : {"two-patches.s3d", "bezier-vase.s3d"}) {
        const auto scene = loadScene(name);
        for (Method method : {Method::Direct, Method::Tessellated}) {
            GeometrySettings g;
            g.method = method;
            RenderJob job = smallJob(*scene, 2);
            // Fresh scenes: the direct method's refinement is made during the frame, by
            // whichever thread needs it first.
            job.settings.threads = 1;
            const RenderResult one = renderBlocking(RenderScene(scene, g), job);
            job.settings.threads = 2;
            const RenderScene shared(scene, g);
            const RenderResult two = renderBlocking(shared, job);
            EXPECT_TRUE(sameFilm(one.film, two.film)) << name << " " << toString(method);
            // A second frame finds the refinement made: the same image.
            EXPECT_TRUE(sameFilm(two.film, renderBlocking(shared, job).film)) << name;
        }
    }
}

TEST(BlockingRender, NoNanPixelAtThePolesOfTheSphere) {
    // Look straight at the north pole, where a whole edge of the patch collapses to a point.
    auto scene = std::make_shared<core::Scene>(*loadScene("rational-sphere.s3d"));
    scene->camera = core::Camera{{0.2, 0.1, 4}, {0, 0, 0}, {0, 1, 0}, 30};
    const auto snapshot = std::shared_ptr<const core::Scene>(scene);
    for (Method method : {Method::Direct, Method::Tessellated})
        for (core::EvaluatorKind e : {core::EvaluatorKind::DeBoor, core::EvaluatorKind::Basis}) {
            GeometrySettings g;
            g.method = method;
            g.evaluator = e;
            const RenderScene rs(snapshot, g);
            const RenderResult r = renderBlocking(rs, smallJob(*snapshot));
            int lit = 0;
            for (int y = 0; y < r.film.height(); ++y)
                for (int x = 0; x < r.film.width(); ++x) {
                    const glm::vec3 c = r.film.pixel(x, y);
                    ASSERT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z));
                    lit += c.x > 0.2f;
                }
            EXPECT_GT(lit, 500) << "the pole region renders lit, not black";
        }
}

TEST(ProgressiveRenderer, ACancelledRenderDeliversNoStaleTile) {
    int argc = 1;
    char name[] = "render_tests";
    char* argv[] = {name};
    QCoreApplication app(argc, argv);
    const auto first = loadScene("two-patches.s3d");
    const auto second = loadScene("rational-sphere.s3d");
    ProgressiveRenderer renderer;
    std::vector<quint64> generations;
    bool done = false;
    QObject::connect(&renderer, &ProgressiveRenderer::tileFinished,
                     [&](quint64 g, int, int, int, int, int) { generations.push_back(g); });
    QObject::connect(&renderer, &ProgressiveRenderer::finished, [&](quint64) { done = true; });
    RenderJob job = smallJob(*first, 2);
    renderer.start(first, job);
    const quint64 stale = renderer.generation();
    // Let a few tiles of the first render arrive, then restart on another scene.
    QElapsedTimer timer;
    timer.start();
    while (generations.empty() && timer.elapsed() < 20000)
        app.processEvents(QEventLoop::AllEvents, 5);
    const size_t before = generations.size();
    job.camera = second->effectiveCamera(double(job.width) / job.height);
    renderer.start(second, job);
    const quint64 current = renderer.generation();
    while (!done && timer.elapsed() < 60000)
        app.processEvents(QEventLoop::AllEvents, 5);
    ASSERT_TRUE(done);
    for (size_t i = before; i < generations.size(); ++i)
        ASSERT_EQ(generations[i], current) << "a tile of generation " << stale << " came late";
    // The final picture is exactly a fresh render of the second scene.
    const RenderScene rs(second, job.settings.geometry);
    const RenderResult fresh = renderBlocking(rs, job);
    EXPECT_TRUE(sameFilm(*renderer.film(), fresh.film));
}

TEST(ImageOutput, PngExrTiffReadBack) {
    const auto scene = loadScene("two-patches.s3d");
    const RenderScene rs(scene, {});
    const RenderResult r = renderBlocking(rs, smallJob(*scene));
    const test_support::TempDir dir;
    const auto expected = io::toSrgb8(toImage(r.film));
    for (const char* name : {"out.png", "out.exr", "out.tif"}) {
        const std::string path = dir.file(name);
        io::writeImage(path, toImage(r.film));
        auto in = OIIO::ImageInput::open(path);
        ASSERT_TRUE(in) << path;
        const OIIO::ImageSpec& spec = in->spec();
        EXPECT_EQ(spec.width, r.film.width());
        EXPECT_EQ(spec.height, r.film.height());
        std::vector<float> pixels(size_t(spec.width) * spec.height * spec.nchannels);
        ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, pixels.data()));
        double worst = 0;
        for (size_t i = 0; i < expected.size(); ++i) {
            const double value = std::string(name).ends_with(".exr")
                                     ? core::linearToSrgb(pixels[i]) * 255.0
                                     : pixels[i] * 255.0;
            worst = std::max(worst, std::abs(value - expected[i]));
        }
        EXPECT_LT(worst, 1.0) << name; // EXR is half precision; PNG/TIFF are exact to rounding
    }
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"out.exr", "out.png", "out.tif"}));
}

TEST(ImageOutput, UnwritablePathIsReportedAndLeavesNothing) {
    const auto scene = loadScene("two-patches.s3d");
    const RenderScene rs(scene, {});
    const RenderResult r = renderBlocking(rs, smallJob(*scene));
    const test_support::TempDir dir;
    // The target exists as a directory: the rename fails after the image was written.
    std::filesystem::create_directory(dir.file("out.png"));
    try {
        io::writeImage(dir.file("out.png"), toImage(r.film));
        FAIL() << "no error";
    } catch (const core::Error& e) {
        EXPECT_EQ(e.file(), dir.file("out.png"));
    }
    EXPECT_THROW(io::writeImage(dir.file("missing/out.png"), toImage(r.film)), core::Error);
    EXPECT_THROW(io::writeImage(dir.file("out.bmpx"), toImage(r.film)), core::Error);
    // Only the directory we made: no temporary, no partial image.
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"});
}

TEST(ProgressiveRenderer, ThousandEditsWhileRenderingShowOnlyCurrentTiles) {
    // Edits arrive faster than renders finish: each restarts the render from a new snapshot.
    // No tile of an older generation may ever be reported, and the last picture must equal a
    // fresh render of the last scene.
    int argc = 1;
    char name[] = "render_tests";
    char* argv[] = {name};
    QCoreApplication app(argc, argv);
    auto scene = std::make_shared<core::Scene>(*loadScene("two-patches.s3d"));
    ProgressiveRenderer renderer;
    size_t staleTiles = 0, tiles = 0;
    QObject::connect(&renderer, &ProgressiveRenderer::tileFinished,
                     [&](quint64 g, int, int, int, int, int) {
                         ++tiles;
                         staleTiles += g != renderer.generation();
                     });
    bool finished = false;
    QObject::connect(&renderer, &ProgressiveRenderer::finished,
                     [&](quint64 g) { finished = g == renderer.generation(); });
    RenderJob job = smallJob(*scene, 2);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> dz(-0.02, 0.02);
    std::shared_ptr<const core::Scene> snapshot;
    for (int edit = 0; edit < 1000; ++edit) {
        auto& s = scene->patches[edit % 2].surface;
        const int i = int(rng() % s.count(core::ParamDir::U)),
                  j = int(rng() % s.count(core::ParamDir::V));
        s.setPoint(i, j, s.point(i, j) + glm::dvec3(0, 0, dz(rng)));
        snapshot = std::make_shared<const core::Scene>(*scene); // what the document hands out
        finished = false;
        renderer.start(snapshot, job);
        if (edit % 3 == 0) // let some tiles through now and then
            app.processEvents(QEventLoop::AllEvents, 2);
    }
    QElapsedTimer timer;
    timer.start();
    while (!finished && timer.elapsed() < 60000)
        app.processEvents(QEventLoop::AllEvents, 5);
    ASSERT_TRUE(finished);
    EXPECT_EQ(staleTiles, 0u);
    EXPECT_GT(tiles, 0u);
    const RenderScene fresh(snapshot, job.settings.geometry);
    EXPECT_TRUE(sameFilm(*renderer.film(), renderBlocking(fresh, job).film));
}
