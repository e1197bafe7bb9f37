// Rays per second of the direct and tessellated methods on scenes/two-patches.s3d at 800x600
// with shadows, 1 and 2 threads, and the time to build the Embree scene for each method.
#include "patchwork/core/S3dReader.h"
#include "patchwork/render/BlockingRender.h"
#include "patchwork/render/RenderScene.h"

#include <benchmark/benchmark.h>

#include <memory>

namespace {

std::shared_ptr<const core::Scene> demoScene() {
    static const auto scene = std::make_shared<const core::Scene>(
        core::readS3dFile(PATCHWORK_SCENES_DIR "/two-patches.s3d").scene);
    return scene;
}

render::GeometrySettings geometryFor(int method) {
    render::GeometrySettings g;
    g.method = method == 0 ? render::Method::Direct : render::Method::Tessellated;
    g.tessellationLevel = 16;
    return g;
}

void BM_Render(benchmark::State& state) {
    const auto scene = demoScene();
    const render::RenderScene rs(scene, geometryFor(static_cast<int>(state.range(0))));
    render::RenderJob job;
    job.width = 800;
    job.height = 600;
    job.settings.threads = static_cast<int>(state.range(1));
    job.camera = scene->effectiveCamera(800.0 / 600.0);
    double rays = 0, seconds = 0;
    for (auto _ : state) {
        const render::RenderResult r = render::renderBlocking(rs, job);
        rays += r.stats.rays.rays;
        seconds += r.stats.seconds;
        state.SetIterationTime(r.stats.seconds);
    }
    state.counters["Mrays_per_s"] = rays / seconds * 1e-6;
    state.SetLabel(state.range(0) == 0 ? "direct" : "tessellated-16");
}

void BM_BuildScene(benchmark::State& state) {
    const auto scene = demoScene();
    const render::GeometrySettings g = geometryFor(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        const render::RenderScene rs(scene, g);
        benchmark::DoNotOptimize(rs.boxCount());
    }
    state.SetLabel(state.range(0) == 0 ? "direct" : "tessellated-16");
}

} // namespace

BENCHMARK(BM_Render)
    ->ArgNames({"method", "threads"})
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildScene)->ArgNames({"method"})->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
