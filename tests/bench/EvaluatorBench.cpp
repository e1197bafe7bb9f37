// ns per evaluation of point + both partials: de Boor vs basis functions (vs Open CASCADE's
// Geom_BSplineSurface::D1 when installed), bicubic and degree 5 on an 8 x 8 net with
// non-uniform knots, for random and for coherent (scan-line) parameters; and on one Bezier
// piece of that surface, the scalar Bezier evaluator and the SIMD batch (items = points).
#include "patchwork/core/BezierPatch.h"
#include "patchwork/core/Curvature.h"
#include "patchwork/core/Evaluator.h"
#include "patchwork/render/BezierBatch.h"

#include <benchmark/benchmark.h>

#ifdef PATCHWORK_HAVE_OCCT
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#endif

#include <cmath>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace {

// Clamped, non-uniform interior knots for 8 control points.
std::vector<double> nonUniformKnots(int degree) {
    std::vector<double> interior = {0.13, 0.29, 0.41, 0.67, 0.78, 0.9};
    interior.resize(8 - degree - 1);
    std::vector<double> k(degree + 1, 0.0);
    k.insert(k.end(), interior.begin(), interior.end());
    k.insert(k.end(), degree + 1, 1.0);
    return k;
}

core::BSplineSurface makeSurface(int degree) {
    core::SurfaceData d;
    d.degree[0] = d.degree[1] = degree;
    d.count[0] = d.count[1] = 8;
    d.knots[0] = d.knots[1] = nonUniformKnots(degree);
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i)
            d.points.push_back({i * 0.5, j * 0.5, std::sin(i * 0.7) * std::cos(j * 0.9)});
    return core::BSplineSurface(std::move(d));
}

constexpr int kSamples = 4096;

std::vector<std::pair<double, double>> parameters(bool coherent) {
    std::vector<std::pair<double, double>> uv;
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> r(0.0, 1.0);
    for (int k = 0; k < kSamples; ++k) {
        if (coherent) // a 64 x 64 scan-line grid, as a tessellator or a tile of rays walks it
            uv.push_back({(k % 64 + 0.5) / 64.0, (k / 64 + 0.5) / 64.0});
        else
            uv.push_back({r(rng), r(rng)});
    }
    return uv;
}

template <core::EvaluatorKind Kind> void BM_Patchwork(benchmark::State& state) {
    const auto surface = makeSurface(static_cast<int>(state.range(0)));
    const auto uv = parameters(state.range(1) != 0);
    size_t k = 0;
    for (auto _ : state) {
        const auto [u, v] = uv[k++ % uv.size()];
        benchmark::DoNotOptimize(core::evaluate(Kind, surface, u, v));
    }
    state.SetLabel(state.range(1) ? "coherent" : "random");
}

// A piece from the middle of the surface, as the direct method's Newton iteration sees it.
core::BezierPatch middlePiece(int degree) {
    const auto pieces = core::bezierPatches(makeSurface(degree));
    return pieces[pieces.size() / 2];
}

void BM_BezierScalar(benchmark::State& state) {
    const core::BezierPatch piece = middlePiece(static_cast<int>(state.range(0)));
    const auto st = parameters(state.range(1) != 0);
    size_t k = 0;
    for (auto _ : state) {
        const auto [s, t] = st[k++ % st.size()];
        benchmark::DoNotOptimize(core::evaluateBezier(piece.view(), s, t));
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(state.range(1) ? "coherent" : "random");
}

// Batches of `range(2)` points, as a packet of rays' Newton steps would ask for them.
void BM_BezierBatch(benchmark::State& state) {
    const core::BezierPatch piece = middlePiece(static_cast<int>(state.range(0)));
    const auto st = parameters(state.range(1) != 0);
    const size_t batch = static_cast<size_t>(state.range(2));
    std::vector<double> s(st.size()), t(st.size());
    for (size_t k = 0; k < st.size(); ++k)
        std::tie(s[k], t[k]) = st[k];
    std::vector<double> out[9];
    for (auto& o : out)
        o.resize(batch);
    const render::PointBatch into{out[0].data(), out[1].data(), out[2].data(),
                                  out[3].data(), out[4].data(), out[5].data(),
                                  out[6].data(), out[7].data(), out[8].data()};
    size_t k = 0;
    for (auto _ : state) {
        render::evaluateBezierBatch(piece.view(), s.data() + k, t.data() + k, batch, into);
        benchmark::DoNotOptimize(out[0].data());
        k = (k + batch) % (st.size() - batch);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(batch));
    state.SetLabel(std::string(state.range(1) ? "coherent " : "random ") +
                   render::bezierBatchTarget());
}

// The same with the second partials (analysis per pixel, curvature at Newton's hits), beside
// the scalar second-derivative evaluators on the whole surface.
void BM_BezierBatchSecond(benchmark::State& state) {
    const core::BezierPatch piece = middlePiece(static_cast<int>(state.range(0)));
    const auto st = parameters(false);
    const size_t batch = static_cast<size_t>(state.range(1));
    std::vector<double> s(st.size()), t(st.size());
    for (size_t k = 0; k < st.size(); ++k)
        std::tie(s[k], t[k]) = st[k];
    std::vector<double> out[18];
    for (auto& o : out)
        o.resize(batch);
    const render::PointBatch into{out[0].data(), out[1].data(), out[2].data(),
                                  out[3].data(), out[4].data(), out[5].data(),
                                  out[6].data(), out[7].data(), out[8].data()};
    const render::SecondPartialsBatch second{{out[9].data(), out[10].data(), out[11].data()},
                                             {out[12].data(), out[13].data(), out[14].data()},
                                             {out[15].data(), out[16].data(), out[17].data()}};
    size_t k = 0;
    for (auto _ : state) {
        render::evaluateBezierBatch(piece.view(), s.data() + k, t.data() + k, batch, into, second);
        benchmark::DoNotOptimize(out[9].data());
        k = (k + batch) % (st.size() - batch);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(batch));
    state.SetLabel(render::bezierBatchTarget());
}

template <core::EvaluatorKind Kind> void BM_SecondDerivatives(benchmark::State& state) {
    const auto surface = makeSurface(static_cast<int>(state.range(0)));
    const auto uv = parameters(false);
    size_t k = 0;
    for (auto _ : state) {
        const auto [u, v] = uv[k++ % uv.size()];
        benchmark::DoNotOptimize(core::evaluateDerivatives(Kind, surface, u, v));
    }
    state.SetItemsProcessed(state.iterations());
}

} // namespace

BENCHMARK(BM_BezierBatchSecond)->ArgNames({"degree", "batch"})->ArgsProduct({{3, 5}, {8, 64}});
BENCHMARK(BM_SecondDerivatives<core::EvaluatorKind::DeBoor>)->ArgNames({"degree"})->Arg(3)->Arg(5);
BENCHMARK(BM_SecondDerivatives<core::EvaluatorKind::Basis>)->ArgNames({"degree"})->Arg(3)->Arg(5);

BENCHMARK(BM_BezierScalar)->ArgNames({"degree", "coherent"})->ArgsProduct({{3, 5}, {0, 1}});
BENCHMARK(BM_BezierBatch)
    ->ArgNames({"degree", "coherent", "batch"})
    ->ArgsProduct({{3, 5}, {0}, {4, 8, 16, 64}});

BENCHMARK(BM_Patchwork<core::EvaluatorKind::DeBoor>)
    ->ArgNames({"degree", "coherent"})
    ->ArgsProduct({{3, 5}, {0, 1}});
BENCHMARK(BM_Patchwork<core::EvaluatorKind::Basis>)
    ->ArgNames({"degree", "coherent"})
    ->ArgsProduct({{3, 5}, {0, 1}});

#ifdef PATCHWORK_HAVE_OCCT
namespace {

Handle(Geom_BSplineSurface) makeOcctSurface(const core::BSplineSurface& s) {
    const int n = s.count(core::ParamDir::U), m = s.count(core::ParamDir::V);
    TColgp_Array2OfPnt poles(1, n, 1, m);
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
            const auto& p = s.point(i, j);
            poles.SetValue(i + 1, j + 1, gp_Pnt(p.x, p.y, p.z));
        }
    auto toOcct = [](const std::vector<double>& knots, TColStd_Array1OfReal*& values,
                     TColStd_Array1OfInteger*& mults) {
        const auto runs = core::knotRuns(knots);
        values = new TColStd_Array1OfReal(1, static_cast<int>(runs.size()));
        mults = new TColStd_Array1OfInteger(1, static_cast<int>(runs.size()));
        for (size_t r = 0; r < runs.size(); ++r) {
            values->SetValue(static_cast<int>(r) + 1, runs[r].value);
            mults->SetValue(static_cast<int>(r) + 1, runs[r].multiplicity);
        }
    };
    TColStd_Array1OfReal *uk, *vk;
    TColStd_Array1OfInteger *um, *vm;
    toOcct(s.knots(core::ParamDir::U), uk, um);
    toOcct(s.knots(core::ParamDir::V), vk, vm);
    Handle(Geom_BSplineSurface) surface = new Geom_BSplineSurface(
        poles, *uk, *vk, *um, *vm, s.degree(core::ParamDir::U), s.degree(core::ParamDir::V));
    delete uk;
    delete vk;
    delete um;
    delete vm;
    return surface;
}

void BM_OpenCascadeD1(benchmark::State& state) {
    const auto surface = makeSurface(static_cast<int>(state.range(0)));
    const Handle(Geom_BSplineSurface) occt = makeOcctSurface(surface);
    const auto uv = parameters(state.range(1) != 0);
    // Same surface: check once that OCCT agrees with us, so the comparison is fair.
    for (int k = 0; k < 16; ++k) {
        gp_Pnt p;
        gp_Vec du, dv;
        occt->D1(uv[k].first, uv[k].second, p, du, dv);
        const auto ours = core::evaluateDeBoor(surface, uv[k].first, uv[k].second);
        if (std::abs(p.X() - ours.position.x) + std::abs(du.Z() - ours.du.z) > 1e-9) {
            state.SkipWithError("Open CASCADE and Patchwork disagree on the test surface");
            return;
        }
    }
    size_t k = 0;
    for (auto _ : state) {
        const auto [u, v] = uv[k++ % uv.size()];
        gp_Pnt p;
        gp_Vec du, dv;
        occt->D1(u, v, p, du, dv);
        benchmark::DoNotOptimize(p);
        benchmark::DoNotOptimize(du);
        benchmark::DoNotOptimize(dv);
    }
    state.SetLabel(state.range(1) ? "coherent" : "random");
}

} // namespace

BENCHMARK(BM_OpenCascadeD1)->ArgNames({"degree", "coherent"})->ArgsProduct({{3, 5}, {0, 1}});
#endif
