#include "patchwork/render/Analysis.h"

#include "patchwork/core/Curvature.h"
#include "patchwork/core/Lighting.h"

#include <glm/geometric.hpp>

#include <QThreadPool>

#include <algorithm>
#include <cmath>
#include <limits>

namespace render {

namespace {
const struct {
    AnalysisMode mode;
    const char* name;
} kModes[] = {{AnalysisMode::Gaussian, "gaussian"}, {AnalysisMode::Mean, "mean"},
              {AnalysisMode::MaxPrincipal, "k1"},   {AnalysisMode::MinPrincipal, "k2"},
              {AnalysisMode::Zebra, "zebra"},       {AnalysisMode::Isophote, "isophote"},
              {AnalysisMode::Normal, "normal"}};
} // namespace

std::string_view toString(AnalysisMode mode) {
    for (const auto& m : kModes)
        if (m.mode == mode)
            return m.name;
    return "gaussian";
}

std::optional<AnalysisMode> analysisFromString(std::string_view text) {
    for (const auto& m : kModes)
        if (text == m.name)
            return m.mode;
    return std::nullopt;
}

bool isCurvature(AnalysisMode mode) {
    return mode == AnalysisMode::Gaussian || mode == AnalysisMode::Mean ||
           mode == AnalysisMode::MaxPrincipal || mode == AnalysisMode::MinPrincipal;
}

double curvatureValue(AnalysisMode mode, const core::Curvature& c) {
    switch (mode) {
    case AnalysisMode::Gaussian:
        return c.gaussian;
    case AnalysisMode::Mean:
        return c.mean;
    case AnalysisMode::MaxPrincipal:
        return c.maximum;
    case AnalysisMode::MinPrincipal:
        return c.minimum;
    default:
        return 0;
    }
}

double percentileRange(const std::vector<float>& values) {
    std::vector<float> magnitudes;
    for (float v : values)
        if (std::isfinite(v))
            magnitudes.push_back(std::abs(v));
    if (magnitudes.empty())
        return 1.0;
    const size_t k = std::min(magnitudes.size() - 1, size_t(0.98 * double(magnitudes.size())));
    std::nth_element(magnitudes.begin(), magnitudes.begin() + long(k), magnitudes.end());
    return magnitudes[k] > 0 ? double(magnitudes[k]) : 1.0;
}

glm::dvec3 divergingColour(double t) {
    t = std::clamp(t, -1.0, 1.0);
    const glm::dvec3 white(1.0), blue(0.05, 0.25, 0.9), red(0.9, 0.08, 0.05);
    return t < 0 ? glm::mix(white, blue, -t) : glm::mix(white, red, t);
}

core::Curvature curvatureAt(const RenderScene& scene, const Hit& hit, core::EvaluatorKind kind) {
    if (hit.patchIndex < 0)
        return {};
    const auto& surface = scene.scene().patches[size_t(hit.patchIndex)].surface;
    if (!hit.onTriangle)
        return core::curvature(core::evaluateDerivatives(kind, surface, hit.u, hit.v));
    // A mesh knows curvature at its vertices only: exact there, blended across the triangle
    // (as the viewport shows it, and what the comparison measures against the exact map).
    // A vertex where Su x Sv vanishes (a pole) has no curvature of its own: left out, the
    // others' weights renormalised.
    const double w[3] = {1.0 - hit.b1 - hit.b2, hit.b1, hit.b2};
    core::Curvature blended;
    double weight = 0;
    for (int k = 0; k < 3; ++k) {
        const glm::dvec2 uv = hit.triangleUv[k];
        const core::Curvature c = core::curvature(core::evaluateDerivatives(kind, surface, uv.x, uv.y));
        if (!c.regular)
            continue;
        weight += w[k];
        blended.gaussian += w[k] * c.gaussian;
        blended.mean += w[k] * c.mean;
        blended.maximum += w[k] * c.maximum;
        blended.minimum += w[k] * c.minimum;
        blended.normal += w[k] * c.normal;
    }
    if (!(std::abs(weight) > 1e-12)) // only singular vertices, or weights cancelling: the hit's own
        return core::curvature(core::evaluateDerivatives(kind, surface, hit.u, hit.v));
    blended.gaussian /= weight;
    blended.mean /= weight;
    blended.maximum /= weight;
    blended.minimum /= weight;
    blended.regular = true;
    if (glm::length(blended.normal) > 0)
        blended.normal = glm::normalize(blended.normal);
    return blended;
}

AnalysisImage renderAnalysis(const RenderScene& scene, const RenderJob& job,
                             const AnalysisSettings& settings, const AnalysisControl& control) {
    AnalysisImage out;
    const size_t n = size_t(job.width) * size_t(job.height);
    out.values.assign(n, std::numeric_limits<float>::quiet_NaN());
    std::vector<glm::dvec3> normals(n);
    std::vector<uint8_t> hit(n, 0);
    const core::CameraRays rays(job.camera, job.width, job.height);
    const glm::dvec3 stripeAxis = glm::normalize(settings.stripeAxis);
    auto shadeRow = [&](int y) {
        RayStats stats;
        for (int x = 0; x < job.width; ++x) {
            const size_t i = size_t(y) * size_t(job.width) + size_t(x);
            const core::Ray ray = rays.ray(x + 0.5, y + 0.5);
            const auto h = scene.intersect(ray, 0, std::numeric_limits<double>::infinity(), stats);
            if (!h || h->patchIndex < 0)
                continue;
            hit[i] = 1;
            // The side the viewer sees: normals (and so curvature signs) turned towards the eye.
            const double side = glm::dot(h->normal, ray.direction) > 0 ? -1.0 : 1.0;
            normals[i] = side * h->normal;
            switch (settings.mode) {
            case AnalysisMode::Zebra: { // the reflected direction's angle about the stripe axis
                const glm::dvec3 r = glm::reflect(ray.direction, normals[i]);
                out.values[i] = float(std::acos(std::clamp(glm::dot(r, stripeAxis), -1.0, 1.0)));
                break;
            }
            case AnalysisMode::Isophote:
                out.values[i] = float(glm::dot(normals[i], -ray.direction));
                break;
            case AnalysisMode::Normal:
                out.values[i] = float(h->normal.z);
                break;
            default: {
                out.values[i] = float(curvatureValue(
                    settings.mode, curvatureAt(scene, *h, job.settings.geometry.evaluator)));
                break;
            }
            }
        }
    };
    std::atomic<int> nextRow{0};
    std::atomic<bool> stopped{false};
    auto worker = [&] {
        for (int y = nextRow++; y < job.height; y = nextRow++) {
            if (control.cancel && control.cancel->load(std::memory_order_relaxed)) {
                stopped = true;
                return;
            }
            shadeRow(y);
            if (control.rowsDone)
                ++*control.rowsDone;
        }
    };
    const int threads = std::min(effectiveThreads(job.settings.threads), std::max(1, job.height));
    {
        QThreadPool pool;
        pool.setMaxThreadCount(threads);
        for (int k = 1; k < threads; ++k)
            pool.start(worker);
        worker(); // this thread works too
        pool.waitForDone();
    }
    out.cancelled = stopped;
    out.hits = size_t(std::count(hit.begin(), hit.end(), uint8_t(1)));
    if (isCurvature(settings.mode)) {
        out.range = settings.range > 0 ? settings.range : percentileRange(out.values);
    }
    out.image = {job.width, job.height, {}};
    out.image.linear.reserve(n * 3);
    const double bands = std::max(1, settings.stripes);
    for (size_t i = 0; i < n; ++i) {
        glm::dvec3 colour = core::kBackground;
        const float v = out.values[i];
        if (std::isfinite(v)) {
            switch (settings.mode) {
            case AnalysisMode::Zebra:
                colour = glm::dvec3(std::fmod(v / 3.14159265358979323846 * bands, 2.0) < 1.0 ? 0.9 : 0.02);
                break;
            case AnalysisMode::Isophote: // bands of constant n . l, l towards the viewer
                colour = glm::dvec3(int(std::floor(v * bands)) % 2 == 0 ? 0.85 : 0.1);
                break;
            case AnalysisMode::Normal:
                colour = 0.5 * (normals[i] + 1.0);
                break;
            default:
                colour = divergingColour(v / out.range);
                break;
            }
        }
        out.image.linear.insert(out.image.linear.end(), {float(colour.x), float(colour.y), float(colour.z)});
    }
    return out;
}

} // namespace render
