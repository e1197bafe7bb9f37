#include "patchwork/render/Comparison.h"

#include "patchwork/render/BlockingRender.h"
#include "patchwork/io/AtomicFile.h"
#include "patchwork/io/ImageFile.h"
#include "patchwork/render/RenderScene.h"

#include "patchwork/core/Text.h"

#include <QByteArray>
#include <QFile>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <sstream>

namespace render {

namespace {

ComparisonVariant variant(const std::string& name, const std::string& label, Method method,
                          core::EvaluatorKind evaluator, int level, int spp, int threads) {
    ComparisonVariant v{name, label, {}};
    v.settings.geometry.method = method;
    v.settings.geometry.evaluator = evaluator;
    v.settings.geometry.tessellationLevel = level;
    v.settings.samplesPerPixel = spp;
    v.settings.threads = threads;
    return v;
}

std::vector<uint8_t> coverage(const RenderScene& scene, const core::Camera& camera, int w, int h) {
    std::vector<uint8_t> mask(size_t(w) * h);
    RayStats stats;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            mask[size_t(y) * w + x] = scene
                                          .intersect(camera.ray(x + 0.5, y + 0.5, w, h), 0,
                                                     std::numeric_limits<double>::infinity(), stats)
                                          .has_value();
    return mask;
}


std::string number(double v, int precision = 4) {
    if (std::isinf(v))
        return "inf";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
    return buffer;
}

std::string dataUri(const std::string& path) {
    QFile f(QString::fromStdString(path));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return "data:image/png;base64," + f.readAll().toBase64().toStdString();
}

std::string csvReport(const ComparisonResult& r) {
    std::ostringstream out;
    out << "variant,method,evaluator,spp,seconds,rays_per_second,rmse,psnr_db,visible_percent,"
           "silhouette_mismatch_pixels,newton_failures\n";
    auto row = [&](const ComparisonRow& c) {
        const auto& g = c.variant.settings.geometry;
        out << c.variant.name << ',' << toString(g.method) << ',' << core::toString(g.evaluator)
            << ',' << c.variant.settings.samplesPerPixel << ',' << number(c.stats.seconds, 6) << ','
            << number(c.stats.raysPerSecond(), 6) << ',' << number(c.difference.rmse, 6) << ','
            << number(c.difference.psnr, 6) << ',' << number(c.difference.visiblePercent, 6) << ','
            << c.silhouetteMismatch << ',' << c.stats.rays.newtonFailures << '\n';
    };
    for (const auto& c : r.rows)
        row(c);
    row(r.reference);
    return out.str();
}

std::string analysisCsvReport(const ComparisonResult& r) {
    std::ostringstream out;
    out << "curvature,tessellation_steps,range,rmse,relative_rmse,largest_error,pixels,"
           "coverage_mismatch_pixels\n";
    for (const AnalysisRow& a : r.analysis)
        out << toString(a.mode) << ',' << a.tessellationLevel << ',' << number(a.range, 6) << ','
            << number(a.difference.rmse, 6) << ',' << number(a.difference.rmse / a.range, 6) << ','
            << number(a.difference.largest, 6) << ',' << a.difference.pixels << ','
            << a.difference.coverageMismatch << '\n';
    return out.str();
}

void htmlAnalysis(std::ostringstream& h, const ComparisonResult& r, const std::string& folder) {
    if (r.analysis.empty())
        return;
    h << "<h2>Curvature analysis: tessellated against exact</h2><p>The direct method computes "
         "curvature exactly at every hit from the patch's second derivatives. A mesh knows it at "
         "its vertices only (here even exact there) and blends it across each triangle, as mesh "
         "viewers do. Errors in curvature units (1 / scene length) over the pixels both maps "
         "cover; relative to the exact map's colour range (its 98th percentile of |value|).</p>"
         "<table><tr><th class=l>curvature</th><th>steps/span</th><th>range</th><th>RMSE</th>"
         "<th>RMSE / range</th><th>largest</th><th>pixels</th><th>coverage px</th></tr>";
    for (const AnalysisRow& a : r.analysis)
        h << "<tr><td class=l>" << toString(a.mode) << "</td><td>" << a.tessellationLevel
          << "</td><td>" << number(a.range) << "</td><td>" << number(a.difference.rmse)
          << "</td><td>" << number(100 * a.difference.rmse / a.range) << " %</td><td>"
          << number(a.difference.largest) << "</td><td>" << a.difference.pixels << "</td><td>"
          << a.difference.coverageMismatch << "</td></tr>";
    h << "</table>";
    const int shown = std::min(r.width, 300);
    auto figure = [&](const std::string& file, const std::string& caption) {
        h << "<figure><img src=\"" << dataUri(pathInFolder(folder, file)) << "\" width=\"" << shown
          << "\"><figcaption>" << caption << "</figcaption></figure>";
    };
    for (size_t i = 0; i < r.analysis.size(); ++i) {
        const AnalysisRow& a = r.analysis[i];
        h << "<div>";
        if (i == 0 || r.analysis[i - 1].exactImage != a.exactImage)
            figure(a.exactImage, core::cat("exact ", toString(a.mode), " (blue -", number(a.range),
                                           ", white 0, red +", number(a.range), ")"));
        figure(a.image, core::cat("tessellated ", a.tessellationLevel, "/span"));
        figure(a.heatMap, "difference (black = equal, white &ge; 10% of the range)");
        h << "</div>";
    }
}

std::string htmlReport(const ComparisonResult& r, const std::string& folder) {
    std::ostringstream h;
    h << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>Patchwork method "
         "comparison</title><style>body{font-family:sans-serif;background:#1e1f22;color:#ddd;"
         "margin:2em}table{border-collapse:collapse}td,th{padding:4px 8px;border-bottom:1px "
         "solid #444;text-align:right}th{color:#aaa}td.l{text-align:left}img{image-rendering:"
         "pixelated}figure{display:inline-block;margin:6px}figcaption{font-size:12px}</style>"
         "</head><body><h1>Method comparison</h1><p>"
      << r.width << " x " << r.height
      << " pixels. Differences are measured in sRGB against the reference: an independent "
         "intersector (recursive Bezier subdivision of every patch, certified nearest root "
         "within 1e-9 of the scene size, no Newton iteration of the methods compared), 16 "
         "samples per pixel. A pixel differs visibly when a channel differs by more than "
      << kVisibleDifference << ".</p>";
    h << "<table><tr><th class=l>variant</th><th>spp</th><th>seconds</th><th>Mrays/s</th>"
         "<th>RMSE</th><th>PSNR dB</th><th>visible %</th><th>silhouette px</th><th>Newton "
         "failures</th></tr>";
    auto row = [&](const ComparisonRow& c) {
        h << "<tr><td class=l>" << c.variant.label << "</td><td>"
          << c.variant.settings.samplesPerPixel << "</td><td>" << number(c.stats.seconds)
          << "</td><td>" << number(c.stats.raysPerSecond() * 1e-6) << "</td><td>"
          << number(c.difference.rmse) << "</td><td>"
          << (std::isinf(c.difference.psnr) ? "&infin;" : number(c.difference.psnr)) << "</td><td>"
          << number(c.difference.visiblePercent) << "</td><td>" << c.silhouetteMismatch
          << "</td><td>" << c.stats.rays.newtonFailures << "</td></tr>";
    };
    for (const auto& c : r.rows)
        row(c);
    row(r.reference);
    h << "</table><h2>Render time</h2>";
    // Bar chart of seconds, inline SVG.
    double longest = r.reference.stats.seconds;
    for (const auto& c : r.rows)
        longest = std::max(longest, c.stats.seconds);
    const int barHeight = 22, labelWidth = 260, chartWidth = 420;
    const size_t n = r.rows.size() + 1;
    h << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << labelWidth + chartWidth + 80
      << "\" height=\"" << n * barHeight + 10 << "\" font-size=\"12\" font-family=\"sans-serif\">";
    size_t k = 0;
    auto bar = [&](const ComparisonRow& c) {
        const double w = longest > 0 ? chartWidth * c.stats.seconds / longest : 0;
        const size_t y = k++ * barHeight;
        h << "<text x=\"" << labelWidth - 6 << "\" y=\"" << y + 15
          << "\" text-anchor=\"end\" "
             "fill=\"#ddd\">"
          << c.variant.label << "</text><rect x=\"" << labelWidth << "\" y=\"" << y + 3
          << "\" width=\"" << w << "\" height=\"" << barHeight - 6
          << "\" fill=\"#4a90d9\"/><text x=\"" << labelWidth + w + 6 << "\" y=\"" << y + 15
          << "\" fill=\"#ddd\">" << number(c.stats.seconds, 3) << " s</text>";
    };
    for (const auto& c : r.rows)
        bar(c);
    bar(r.reference);
    h << "</svg><h2>Images and differences</h2>";
    auto figures = [&](const ComparisonRow& c) {
        h << "<div><figure><img src=\"" << dataUri(pathInFolder(folder, c.image)) << "\" width=\""
          << std::min(r.width, 400) << "\"><figcaption>" << c.variant.label
          << "</figcaption></figure>";
        if (!c.heatMap.empty())
            h << "<figure><img src=\"" << dataUri(pathInFolder(folder, c.heatMap)) << "\" width=\""
              << std::min(r.width, 400)
              << "\"><figcaption>difference (black = equal, white "
                 "&ge; 0.1)</figcaption></figure>";
        h << "</div>";
    };
    figures(r.reference);
    for (const auto& c : r.rows)
        figures(c);
    htmlAnalysis(h, r, folder);
    h << "</body></html>\n";
    return h.str();
}

} // namespace

std::vector<ComparisonVariant> standardVariants(int threads) {
    using core::EvaluatorKind;
    std::vector<ComparisonVariant> v;
    for (auto [e, en, el] : {std::tuple{EvaluatorKind::Basis, "basis", "basis functions"},
                             std::tuple{EvaluatorKind::DeBoor, "deboor", "de Boor"}}) {
        const std::string ename = en, elabel = el;
        v.push_back(variant("tessellated-4-" + ename, "tessellated 4/span, " + elabel,
                            Method::Tessellated, e, 4, 1, threads));
        v.push_back(variant("tessellated-16-" + ename, "tessellated 16/span, " + elabel,
                            Method::Tessellated, e, 16, 1, threads));
        v.push_back(
            variant("direct-" + ename, "direct, " + elabel, Method::Direct, e, 8, 1, threads));
        v.push_back(variant("direct-4spp-" + ename, "direct 4 spp, " + elabel, Method::Direct, e, 8,
                            4, threads));
    }
    return v;
}

ComparisonVariant referenceVariant(int threads) {
    // The independent intersector (Bezier subdivision, not the direct method's Newton), so
    // the direct method's own errors show in the report too.
    return variant("reference",
                   "reference (independent subdivision, within 1e-9 of the scene size, 16 spp)",
                   Method::Reference, core::EvaluatorKind::DeBoor, 8, 16, threads);
}

std::string pathInFolder(const std::string& folder, const std::string& name) {
    return folder.empty() || folder.back() == '/' ? folder + name : folder + "/" + name;
}

std::vector<uint8_t> differenceHeatMap(const std::vector<float>& error, double full) {
    std::vector<uint8_t> rgb(error.size() * 3);
    for (size_t i = 0; i < error.size(); ++i) {
        const double t = std::clamp(error[i] / full, 0.0, 1.0);
        rgb[3 * i] = uint8_t(std::lround(255 * std::min(1.0, 3 * t)));
        rgb[3 * i + 1] = uint8_t(std::lround(255 * std::clamp(3 * t - 1, 0.0, 1.0)));
        rgb[3 * i + 2] = uint8_t(std::lround(255 * std::clamp(3 * t - 2, 0.0, 1.0)));
    }
    return rgb;
}

ImageDifference compareImages(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    ImageDifference d;
    const size_t pixels = a.size() / 3;
    d.error.resize(pixels);
    double sum = 0;
    size_t visible = 0;
    for (size_t p = 0; p < pixels; ++p) {
        double worst = 0;
        for (int c = 0; c < 3; ++c) {
            const double e = (double(a[3 * p + c]) - double(b[3 * p + c])) / 255.0;
            sum += e * e;
            worst = std::max(worst, std::abs(e));
        }
        d.error[p] = float(worst);
        visible += worst > kVisibleDifference;
    }
    d.rmse = pixels ? std::sqrt(sum / (3.0 * pixels)) : 0;
    d.psnr = d.rmse > 0 ? 20.0 * std::log10(1.0 / d.rmse) : std::numeric_limits<double>::infinity();
    d.visiblePercent = pixels ? 100.0 * visible / pixels : 0;
    return d;
}

namespace {

ComparisonResult compare(std::shared_ptr<const core::Scene> scene, const core::Camera& camera,
                         int width, int height, int threads, const std::string& folder,
                         const ComparisonProgress& progress, const std::atomic<bool>& cancel) {
    ComparisonResult result;
    result.width = width;
    result.height = height;
    const std::vector<ComparisonVariant> variants = standardVariants(threads);
    const ComparisonVariant reference = referenceVariant(threads);
    // The reference costs about as much as all the others together: weight progress so.
    const double analysisSteps = std::size(kAnalysisModes) * (1 + std::size(kAnalysisLevels));
    const double total = double(variants.size()) + 4.0 + 0.5 * analysisSteps;
    double done = 0;
    auto step = [&](const ComparisonVariant& v, double weight, ComparisonRow& row) {
        if (progress)
            progress(done / total, "rendering " + v.label);
        RenderJob job{camera, width, height, v.settings};
        auto built = RenderScene::build(scene, v.settings.geometry, nullptr, cancel);
        if (!built)
            throw built.error();
        const RenderScene& rs = **built;
        auto rendered = renderBlocking(rs, job, {}, cancel);
        if (!rendered)
            throw rendered.error();
        RenderResult& r = *rendered;
        r.stats.buildSeconds = rs.buildSeconds();
        row.variant = v;
        row.stats = r.stats;
        row.image = v.name + ".png";
        const io::RgbImage image = toImage(r.film);
        io::writeImage(pathInFolder(folder, row.image), image);
        done += weight;
        return std::make_pair(io::toSrgb8(image), coverage(rs, camera, width, height));
    };
    const auto [referencePixels, referenceCoverage] = step(reference, 4.0, result.reference);
    for (const ComparisonVariant& v : variants) {
        if (cancel.load())
            throw core::Error::cancelled();
        ComparisonRow row;
        const auto [pixels, cover] = step(v, 1.0, row);
        row.difference = compareImages(pixels, referencePixels);
        for (size_t i = 0; i < cover.size(); ++i)
            row.silhouetteMismatch += cover[i] != referenceCoverage[i];
        row.heatMap = v.name + "-difference.png";
        io::writeRgb8(pathInFolder(folder, row.heatMap), width, height, differenceHeatMap(row.difference.error, 0.1));
        row.difference.error.clear();
        result.rows.push_back(std::move(row));
    }
    result.analysis = compareAnalysis(scene, camera, width, height, folder,
                                      [&](const std::string& what) {
                                          if (progress)
                                              progress(done / total, what);
                                          done += 0.5;
                                      },
                                      cancel);
    result.csv = "report.csv";
    result.analysisCsv = "analysis.csv";
    result.html = "report.html";
    io::writeFileAtomically(pathInFolder(folder, result.csv), csvReport(result));
    io::writeFileAtomically(pathInFolder(folder, result.analysisCsv), analysisCsvReport(result));
    io::writeFileAtomically(pathInFolder(folder, result.html), htmlReport(result, folder));
    if (progress)
        progress(1.0, "done");
    return result;
}

} // namespace

core::Result<ComparisonResult> runComparison(std::shared_ptr<const core::Scene> scene,
                                             const core::Camera& camera, int width, int height,
                                             int threads, const std::string& folder,
                                             const ComparisonProgress& progress,
                                             const std::atomic<bool>* cancel) {
    const std::atomic<bool> never{false};
    try {
        return compare(std::move(scene), camera, width, height, threads, folder, progress,
                       cancel ? *cancel : never);
    } catch (const core::Error& e) {
        if (e.kind() == core::ErrorKind::Cancelled)
            return e;
        throw;
    }
}

} // namespace render
