// The work of one drag step in the editor on scenes/32-patches.s3d: the move command (merged
// into the drag's undo step) plus bringing the viewport's display tessellation up to date,
// against re-tessellating every patch; and live ray tracing after an edit: edit -> scene
// rebuild -> first (coarse) pass -> full 1 spp frame at 800 x 600 on 2 threads, as the render
// window's live mode runs it. Runs without a display (the viewport is never shown).
#include "patchwork/editor/Document.h"
#include "patchwork/editor/Editor.h"
#include "patchwork/render/ProgressiveRenderer.h"
#include "patchwork/ui/views/Viewport.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>

#include <benchmark/benchmark.h>

namespace {

struct Session {
    editor::Document document;
    editor::Editor edits{&document};
    ui::Viewport viewport{&edits};
    Session() {
        if (const core::Status loaded = document.load(PATCHWORK_SCENES_DIR "/32-patches.s3d");
            !loaded)
            throw loaded.error();
        viewport.displayMeshes();
    }
};

void BM_DragStep(benchmark::State& state) {
    Session editor;
    const auto& patch = editor.document.scene().patches[13];
    const editor::ControlPointRef ref{patch.id, 1, 2};
    const glm::dvec3 start = patch.surface.point(1, 2);
    double dz = 0;
    for (auto _ : state) {
        dz += 1e-3;
        (void)editor.edits.moveControlPoints({ref}, {start}, {start + glm::dvec3(0, 0, dz)},
                                             /*dragId=*/7);
        benchmark::DoNotOptimize(editor.viewport.displayMeshes().size());
    }
    state.counters["undo_steps"] = editor.document.historyCount(); // 1: one drag
}

void BM_RetessellateAll(benchmark::State& state) {
    Session editor;
    int steps = 8;
    for (auto _ : state) {
        steps = steps == 8 ? 9 : 8; // a level change marks every patch dirty
        editor.viewport.setDisplayTessellation(steps);
        benchmark::DoNotOptimize(editor.viewport.displayMeshes().size());
    }
}

// Method 0: direct, 1: tessellated (the render window's default level).
void BM_LiveEdit(benchmark::State& state) {
    Session editor;
    render::ProgressiveRenderer renderer;
    render::RenderJob job;
    job.width = 800;
    job.height = 600;
    job.settings.threads = 2;
    job.settings.geometry.method =
        state.range(0) == 0 ? render::Method::Direct : render::Method::Tessellated;
    job.camera = editor.document.scene().effectiveCamera(800.0 / 600.0);
    QEventLoop loop;
    QElapsedTimer clock;
    double firstPass = 0, fullFrame = 0, rebuild = 0;
    QObject::connect(&renderer, &render::ProgressiveRenderer::passFinished, &loop,
                     [&](quint64, int pass) {
                         if (pass == 0)
                             firstPass = clock.nsecsElapsed() * 1e-6;
                     });
    QObject::connect(&renderer, &render::ProgressiveRenderer::finished, &loop, [&] {
        fullFrame = clock.nsecsElapsed() * 1e-6;
        rebuild = renderer.stats().buildSeconds * 1e3;
        loop.quit();
    });
    auto frame = [&] {
        clock.start();
        renderer.start(editor.document.snapshot(), job);
        loop.exec();
    };
    frame(); // the first frame builds every patch; edits rebuild one
    const auto& patch = editor.document.scene().patches[13];
    const editor::ControlPointRef ref{patch.id, 1, 2};
    const glm::dvec3 start = patch.surface.point(1, 2);
    double dz = 0, sumFirst = 0, sumFull = 0, sumRebuild = 0;
    for (auto _ : state) {
        dz += 1e-3;
        clock.start();
        (void)editor.edits.moveControlPoints({ref}, {start}, {start + glm::dvec3(0, 0, dz)},
                                             /*dragId=*/7);
        renderer.start(editor.document.snapshot(), job);
        loop.exec();
        sumFirst += firstPass;
        sumFull += fullFrame;
        sumRebuild += rebuild;
        state.SetIterationTime(fullFrame * 1e-3);
    }
    const double n = double(state.iterations());
    state.counters["rebuild_ms"] = sumRebuild / n;
    state.counters["first_pass_ms"] = sumFirst / n;
    state.counters["full_frame_ms"] = sumFull / n;
    state.SetLabel(state.range(0) == 0 ? "direct" : "tessellated");
}

} // namespace

BENCHMARK(BM_LiveEdit)
    ->ArgName("method")
    ->Arg(0)
    ->Arg(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DragStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RetessellateAll)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
