// The work of one drag step in the editor on scenes/32-patches.s3d: the move command (merged
// into the drag's undo step) plus bringing the viewport's display tessellation up to date,
// against re-tessellating every patch. Runs without a display (the viewport is never shown).
#include "patchwork/editor/Document.h"
#include "patchwork/ui/Viewport.h"
#include "patchwork/editor/Editor.h"

#include <QApplication>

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

} // namespace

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
