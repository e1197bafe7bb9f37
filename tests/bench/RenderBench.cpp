// Both methods on the scenes of the real-scale issue: scene build time and memory, rays per
// second at 800 x 600 with shadows on 1 and 2 threads. Compare ratios from one run.
#include "BenchScenes.h"

#include "patchwork/render/BlockingRender.h"
#include "patchwork/render/RenderScene.h"

#include <benchmark/benchmark.h>

#include <malloc.h>
#include <sys/resource.h>

#include <map>

namespace {

std::shared_ptr<const core::Scene> scene(int index) {
    static std::map<int, std::shared_ptr<const core::Scene>> made;
    auto& s = made[index];
    if (!s)
        s = bench::kScenes[index].make();
    return s;
}

render::GeometrySettings geometryFor(int method) {
    render::GeometrySettings g;
    g.method = method == 0 ? render::Method::Direct : render::Method::Tessellated;
    g.tessellationLevel = 16;
    return g;
}

std::string label(int sceneIndex, int method) {
    return std::string(bench::kScenes[sceneIndex].label) +
           (method == 0 ? " direct" : " tessellated-16");
}

double heapBytes() {
    const struct mallinfo2 m = mallinfo2();
    return double(m.uordblks + m.hblkhd);
}

double peakRssMegabytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024.0;
}

void BM_Build(benchmark::State& state) {
    const int index = static_cast<int>(state.range(0)), method = static_cast<int>(state.range(1));
    const auto s = scene(index);
    const render::GeometrySettings g = geometryFor(method);
    double held = 0, boxes = 0, triangles = 0;
    for (auto _ : state) {
        const double before = heapBytes();
        const render::RenderScene rs(s, g);
        held = heapBytes() - before;
        boxes = double(rs.boxCount());
        triangles = double(rs.triangleCount());
    }
    state.counters["held_MB"] = held / (1 << 20);
    state.counters["peak_rss_MB"] = peakRssMegabytes(); // the process so far: run one scene alone
    state.counters["boxes"] = boxes;
    state.counters["triangles"] = triangles;
    state.SetLabel(label(index, method));
}

void BM_Render(benchmark::State& state) {
    const int index = static_cast<int>(state.range(0)), method = static_cast<int>(state.range(1));
    const auto s = scene(index);
    const render::RenderScene rs(s, geometryFor(method));
    render::RenderJob job;
    job.width = 800;
    job.height = 600;
    job.settings.threads = static_cast<int>(state.range(2));
    job.camera = s->effectiveCamera(800.0 / 600.0);
    // One untimed frame first: lazily made refinement belongs to the scene, not to a frame.
    render::renderBlocking(rs, job);
    double rays = 0, seconds = 0;
    for (auto _ : state) {
        const render::RenderResult r = render::renderBlocking(rs, job);
        rays += double(r.stats.rays.rays);
        seconds += r.stats.seconds;
        state.SetIterationTime(r.stats.seconds);
    }
    state.counters["Mrays_per_s"] = rays / seconds * 1e-6;
    // Patch pieces' memory once the frames have made the refinement they need.
    double pieceBytes = 0;
    for (const auto& g : rs.patchGeometry())
        pieceBytes += g ? double(g->pieces.memoryBytes()) : 0;
    state.counters["pieces_MB"] = pieceBytes / (1 << 20);
    state.SetLabel(label(index, method));
}

} // namespace

BENCHMARK(BM_Build)
    ->ArgNames({"scene", "method"})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render)
    ->ArgNames({"scene", "method", "threads"})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}, {1, 2}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
