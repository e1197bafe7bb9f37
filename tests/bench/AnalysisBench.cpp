// The continuity analysis the Analysis dock and `patchwork-cli analyze` run, on the benchmark
// scenes: the vase (32 patches), 32 copies (1,024) and 313 copies (10,016); items = patches.
#include "BenchScenes.h"

#include "patchwork/core/Continuity.h"

#include <benchmark/benchmark.h>

namespace {

void BM_Continuity(benchmark::State& state) {
    const bench::BenchScene& which = bench::kScenes[size_t(state.range(0))];
    const auto scene = which.make();
    std::vector<const core::BSplineSurface*> surfaces;
    for (const auto& p : scene->patches)
        surfaces.push_back(&p.surface);
    size_t edges = 0;
    for (auto _ : state) {
        const auto found = core::analyzeContinuity(surfaces);
        edges = found.size();
        benchmark::DoNotOptimize(found.data());
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(surfaces.size()));
    state.counters["shared_edges"] = double(edges);
    state.SetLabel(which.label);
}

} // namespace

BENCHMARK(BM_Continuity)->DenseRange(2, 4)->Unit(benchmark::kMillisecond);
