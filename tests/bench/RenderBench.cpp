// Both methods on the scenes of the real-scale issue: scene build time and memory, rays per
// second at 800 x 600 with shadows on 1 and 2 threads; the speed-up from 1 to 2 threads and
// the direct method's rays/s over tessellation's, from interleaved frames. Compare ratios from
// one run.
#include "BenchScenes.h"

#include "patchwork/render/BlockingRender.h"
#include "patchwork/render/RenderScene.h"

#include <benchmark/benchmark.h>

#include <malloc.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <map>
#include <memory>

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

render::RenderJob benchJob(const core::Scene& s, int threads) {
    render::RenderJob job;
    job.width = 800;
    job.height = 600;
    job.settings.threads = threads;
    job.camera = s.effectiveCamera(800.0 / 600.0);
    return job;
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
    const render::RenderJob job = benchJob(*s, static_cast<int>(state.range(2)));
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

// Ratios from one run: two kinds of frame alternate, in the order A B B A ... (the frame run
// second in a pair is some 10% faster here, whichever it is), and the ratio of their rays per
// second is the geometric mean of the pairs' ratios, which cancels that. Separate runs on this
// shared machine drift by more than the differences being measured.
struct Frame {
    double seconds, rays;
};
template <class A, class B> void interleave(benchmark::State& state, A frameA, B frameB) {
    double logRatios = 0, secondsA = 0, secondsB = 0, raysA = 0, raysB = 0;
    int pairs = 0;
    for (auto _ : state) {
        const bool aFirst = pairs % 2 == 0;
        Frame a{}, b{};
        if (aFirst) {
            a = frameA();
            b = frameB();
        } else {
            b = frameB();
            a = frameA();
        }
        logRatios += std::log((a.rays / a.seconds) / (b.rays / b.seconds));
        secondsA += a.seconds;
        secondsB += b.seconds;
        raysA += a.rays;
        raysB += b.rays;
        ++pairs;
        state.SetIterationTime(a.seconds + b.seconds);
    }
    state.counters["ratio"] = std::exp(logRatios / pairs);
    state.counters["ratio_of_totals"] = (raysA / secondsA) / (raysB / secondsB);
    state.counters["pairs"] = pairs;
}

Frame frameOf(const render::RenderScene& rs, const render::RenderJob& job) {
    const render::RenderResult r = render::renderBlocking(rs, job);
    return {r.stats.seconds, double(r.stats.rays.rays)};
}

// Rays per second on 2 threads over 1 thread, one method.
void BM_ThreadScaling(benchmark::State& state) {
    const int index = static_cast<int>(state.range(0)), method = static_cast<int>(state.range(1));
    const auto s = scene(index);
    const render::RenderScene rs(s, geometryFor(method));
    const render::RenderJob one = benchJob(*s, 1), two = benchJob(*s, 2);
    frameOf(rs, two); // the lazily made refinement belongs to the scene, not to a frame
    interleave(
        state, [&] { return frameOf(rs, two); }, [&] { return frameOf(rs, one); });
    state.SetLabel(label(index, method));
}

// Rays per second of the direct method over tessellated-16's, on 2 threads.
void BM_MethodRatio(benchmark::State& state) {
    const int index = static_cast<int>(state.range(0));
    const auto s = scene(index);
    const render::RenderScene direct(s, geometryFor(0)), tessellated(s, geometryFor(1));
    const render::RenderJob job = benchJob(*s, 2);
    frameOf(direct, job);
    frameOf(tessellated, job);
    interleave(
        state, [&] { return frameOf(direct, job); }, [&] { return frameOf(tessellated, job); });
    state.SetLabel(std::string(bench::kScenes[index].label) + " direct / tessellated-16");
}

// The trimmed scenes with their trims and without them, both methods: what the trim test costs
// the direct method in rays/s, and the trimmed tessellation's build against the grid's.
const char* const kTrimmedScenes[] = {"trimmed-plate.s3d", "trimmed-sphere.s3d",
                                      "trimmed-blob.s3d"};

std::shared_ptr<const core::Scene> trimmedScene(int index, bool trimmed) {
    static std::map<int, std::shared_ptr<const core::Scene>> made;
    auto& s = made[index * 2 + trimmed];
    if (!s) {
        auto scene = std::make_shared<core::Scene>(*bench::bundled(kTrimmedScenes[index]));
        if (!trimmed)
            for (core::PatchObject& p : scene->patches)
                p.trims.clear();
        s = scene;
    }
    return s;
}

void BM_Trims(benchmark::State& state) {
    const int index = int(state.range(0)), method = int(state.range(1));
    const bool trimmed = state.range(2) != 0;
    const auto s = trimmedScene(index, trimmed);
    double buildSeconds = 0;
    int builds = 0;
    auto build = [&] {
        const auto t0 = std::chrono::steady_clock::now();
        auto rs = std::make_unique<render::RenderScene>(s, geometryFor(method));
        buildSeconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++builds;
        return rs;
    };
    const auto rs = build();
    for (int i = 0; i < 4; ++i)
        build();
    const render::RenderJob job = benchJob(*s, 2);
    render::renderBlocking(*rs, job);
    double rays = 0, seconds = 0;
    for (auto _ : state) {
        const render::RenderResult r = render::renderBlocking(*rs, job);
        rays += double(r.stats.rays.rays);
        seconds += r.stats.seconds;
        state.SetIterationTime(r.stats.seconds);
    }
    state.counters["Mrays_per_s"] = rays / seconds * 1e-6;
    state.counters["build_ms"] = buildSeconds / builds * 1e3;
    state.counters["triangles"] = double(rs->triangleCount());
    state.SetLabel(std::string(kTrimmedScenes[index]) +
                   (method == 0 ? " direct" : " tessellated-16") +
                   (trimmed ? " trimmed" : " untrimmed"));
}

// The trim test's own cost: the same rays, those with the same hit on a trimmed patch in both
// scenes (not those through a hole, which must search on), so the trimmed scene's extra work is
// the region test on boundary pieces. Single rays, one thread.
void BM_TrimTest(benchmark::State& state) {
    const int index = int(state.range(0));
    const bool trimmed = state.range(1) != 0;
    const auto withTrims = trimmedScene(index, true);
    const render::RenderScene reference(withTrims, geometryFor(0));
    const render::RenderScene plain(trimmedScene(index, false), geometryFor(0));
    const core::Camera camera = withTrims->effectiveCamera(800.0 / 600.0);
    static std::map<int, std::vector<core::Ray>> chosen;
    auto& rays = chosen[index];
    if (rays.empty()) {
        render::RayStats stats;
        for (int y = 0; y < 600; ++y)
            for (int x = 0; x < 800; ++x) {
                const core::Ray ray = camera.ray(x + 0.5, y + 0.5, 800, 600);
                const auto hit = reference.intersect(ray, 0, 1e30, stats);
                const auto same = plain.intersect(ray, 0, 1e30, stats);
                if (hit && same && hit->patchIndex >= 0 && hit->patchIndex == same->patchIndex &&
                    std::abs(hit->t - same->t) < 1e-9 &&
                    !withTrims->patches[size_t(hit->patchIndex)].trims.empty())
                    rays.push_back(ray);
            }
    }
    const render::RenderScene rs(trimmedScene(index, trimmed), geometryFor(0));
    render::RayStats stats;
    for (const core::Ray& ray : rays) // the untimed pass makes the lazy refinement
        benchmark::DoNotOptimize(rs.intersect(ray, 0, 1e30, stats));
    for (auto _ : state)
        for (const core::Ray& ray : rays)
            benchmark::DoNotOptimize(rs.intersect(ray, 0, 1e30, stats));
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(rays.size()));
    state.counters["rays"] = double(rays.size());
    state.SetLabel(std::string(kTrimmedScenes[index]) + (trimmed ? " trimmed" : " untrimmed"));
}

} // namespace

BENCHMARK(BM_TrimTest)
    ->ArgNames({"scene", "trimmed"})
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Trims)
    ->ArgNames({"scene", "method", "trimmed"})
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {0, 1}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Build)
    ->ArgNames({"scene", "method"})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ThreadScaling)
    ->ArgNames({"scene", "method"})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}})
    ->UseManualTime()
    ->MinTime(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MethodRatio)
    ->ArgNames({"scene"})
    ->DenseRange(0, 4)
    ->UseManualTime()
    ->MinTime(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render)
    ->ArgNames({"scene", "method", "threads"})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}, {1, 2}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
