#include "patchwork/render/ProgressiveRenderer.h"

#include <exception>

namespace render {

struct ProgressiveRenderer::Run {
    quint64 generation;
    RenderJob job;
    std::shared_ptr<const core::Scene> snapshot;
    std::shared_ptr<const RenderScene> scene;
    Film film;
    core::Lighting lighting;
    std::vector<Tile> tiles;
    std::vector<Pass> passes;
    int pass = 0;
    size_t tilesDone = 0;
    RenderStats stats;
    QElapsedTimer timer;
    std::atomic<bool> cancelled{false};
    bool finished = false;
};

ProgressiveRenderer::ProgressiveRenderer(QObject* parent) : QObject(parent) {}

ProgressiveRenderer::~ProgressiveRenderer() {
    cancel();
    m_pool.clear();
    m_pool.waitForDone(); // only here: tiles hold pointers into runs we are about to free
}

void ProgressiveRenderer::start(std::shared_ptr<const core::Scene> scene, const RenderJob& job) {
    cancel();
    auto run = std::make_shared<Run>();
    run->generation = ++m_generation;
    run->job = job;
    run->snapshot = std::move(scene);
    const PixelWindow window = job.window(); // a crop renders its pixels as the frame would
    run->film = Film(window.width, window.height, window.x, window.y);
    run->lighting = core::effectiveLighting(*run->snapshot, job.camera);
    const int threads = effectiveThreads(job.settings.threads);
    m_pool.setMaxThreadCount(threads);
    run->tiles = makeTiles(Tile{window.x, window.y, window.width, window.height}, threads);
    run->passes = makePasses(job.settings.samplesPerPixel, true);
    m_run = run;
    std::shared_ptr<const RenderScene> previous = m_lastScene;
    m_pool.start([this, run, previous] {
        std::shared_ptr<const RenderScene> built;
        QString error;
        try {
            auto result = RenderScene::build(run->snapshot, run->job.settings.geometry,
                                             previous.get(), run->cancelled);
            if (!result)
                return; // cancelled: a newer run (or none) takes over
            built = std::move(*result);
        } catch (const std::exception& e) { // core::Error, or out of memory
            error = QString::fromStdString(e.what());
        }
        QMetaObject::invokeMethod(
            this,
            [this, run, built, error] {
                if (run != m_run)
                    return; // stale
                if (!built) {
                    run->finished = true;
                    emit failed(run->generation, error);
                    return;
                }
                onSceneBuilt(run, built);
            },
            Qt::QueuedConnection);
    });
}

void ProgressiveRenderer::cancel() {
    if (m_run) {
        m_run->cancelled = true;
        m_pool.clear(); // queued tiles of the old run never start
        m_run.reset();
    }
}

bool ProgressiveRenderer::isRunning() const {
    return m_run && !m_run->finished;
}
const Film* ProgressiveRenderer::film() const {
    return m_run ? &m_run->film : nullptr;
}
const RenderJob* ProgressiveRenderer::job() const {
    return m_run ? &m_run->job : nullptr;
}
int ProgressiveRenderer::passCount() const {
    return m_run ? static_cast<int>(m_run->passes.size()) : 0;
}

RenderStats ProgressiveRenderer::stats() const {
    if (!m_run)
        return {};
    RenderStats s = m_run->stats;
    if (!m_run->finished && m_run->timer.isValid())
        s.seconds = m_run->timer.nsecsElapsed() * 1e-9;
    return s;
}

void ProgressiveRenderer::onSceneBuilt(const std::shared_ptr<Run>& run,
                                       std::shared_ptr<const RenderScene> scene) {
    run->scene = std::move(scene);
    m_lastScene = run->scene;
    run->stats.buildSeconds = run->scene->buildSeconds();
    run->stats.boxes = run->scene->boxCount();
    run->stats.triangles = run->scene->triangleCount();
    run->timer.start();
    startPass(run);
}

void ProgressiveRenderer::startPass(const std::shared_ptr<Run>& run) {
    run->tilesDone = 0;
    const Pass pass = run->passes[run->pass];
    for (const Tile& tile : run->tiles)
        m_pool.start([this, run, tile, pass] {
            if (run->cancelled)
                return;
            RayStats local;
            const bool complete = renderTile(*run->scene, run->job, run->lighting, tile, pass,
                                             run->film, local, &run->cancelled);
            QMetaObject::invokeMethod(
                this,
                [this, run, tile, local, complete] { onTileDone(run, tile, local, complete); },
                Qt::QueuedConnection);
        });
}

void ProgressiveRenderer::onTileDone(const std::shared_ptr<Run>& run, const Tile& tile,
                                     const RayStats& stats, bool complete) {
    if (run != m_run || !complete)
        return; // stale, or interrupted by a cancel: never shown
    run->stats.rays += stats;
    ++run->tilesDone;
    emit tileFinished(run->generation, run->pass, tile.x, tile.y, tile.width, tile.height);
    const double perPass = 1.0 / run->passes.size();
    emit progressChanged(run->generation,
                         perPass * (run->pass + double(run->tilesDone) / run->tiles.size()));
    if (run->tilesDone < run->tiles.size())
        return;
    const Pass& pass = run->passes[run->pass];
    emit passFinished(run->generation, run->pass, static_cast<int>(run->passes.size()),
                      pass.blockSize > 1 ? 0 : pass.firstSample + pass.sampleCount);
    if (run != m_run)
        return; // a slot restarted or cancelled us
    if (++run->pass < static_cast<int>(run->passes.size())) {
        startPass(run);
        return;
    }
    run->finished = true;
    run->stats.seconds = run->timer.nsecsElapsed() * 1e-9;
    emit finished(run->generation);
}

} // namespace render
