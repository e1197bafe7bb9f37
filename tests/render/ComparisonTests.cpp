#include "RenderTestSupport.h"
#include "TempDir.h"

#include "patchwork/io/ImageFile.h"

#include "patchwork/render/Comparison.h"

#include <gtest/gtest.h>

#include <QFile>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace render;
using namespace render_test;

TEST(Comparison, ReportOnASmallImageHasEveryRowWithFiniteNumbers) {
    const auto scene = loadScene("two-patches.s3d");
    const test_support::TempDir temp;
    const std::filesystem::path dir = temp.path();
    const core::Camera camera = scene->effectiveCamera(64.0 / 48.0);
    std::vector<double> fractions;
    const auto compared =
        runComparison(scene, camera, 64, 48, 2, dir.string(),
                      [&](double f, const std::string&) { fractions.push_back(f); });
    ASSERT_TRUE(compared.ok());
    const ComparisonResult& r = *compared;
    ASSERT_EQ(r.rows.size(), standardVariants(2).size());
    EXPECT_EQ(r.rows.size(), 8u);
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
    EXPECT_EQ(fractions.back(), 1.0);
    for (const ComparisonRow& row : r.rows) {
        SCOPED_TRACE(row.variant.name);
        EXPECT_TRUE(std::isfinite(row.stats.seconds) && row.stats.seconds > 0);
        EXPECT_TRUE(std::isfinite(row.stats.raysPerSecond()) && row.stats.raysPerSecond() > 0);
        EXPECT_TRUE(std::isfinite(row.difference.rmse));
        EXPECT_TRUE(std::isfinite(row.difference.psnr)); // no variant equals the reference
        EXPECT_TRUE(std::isfinite(row.difference.visiblePercent));
        EXPECT_TRUE(std::filesystem::exists(dir / row.image));
        EXPECT_TRUE(std::filesystem::exists(dir / row.heatMap));
    }
    // The numbers in the report are those of the images on disk: read both back and compare.
    const io::Rgb8Image reference = io::readRgb8((dir / r.reference.image).string());
    for (const ComparisonRow& row : r.rows) {
        const io::Rgb8Image image = io::readRgb8((dir / row.image).string());
        ASSERT_EQ(image.rgb.size(), reference.rgb.size());
        EXPECT_DOUBLE_EQ(compareImages(image.rgb, reference.rgb).rmse, row.difference.rmse)
            << row.variant.name;
    }

    // The CSV has a header, one line per variant and the reference; the HTML embeds images.
    std::ifstream csv(dir / "report.csv");
    std::string line;
    int lines = 0;
    while (std::getline(csv, line))
        ++lines;
    EXPECT_EQ(lines, 1 + 8 + 1);
    // Curvature maps: Gaussian and mean, each at 4 and 16 steps, their images on disk.
    ASSERT_EQ(r.analysis.size(), 4u);
    for (const AnalysisRow& a : r.analysis) {
        EXPECT_TRUE(std::isfinite(a.difference.rmse) && a.range > 0);
        EXPECT_GT(a.difference.pixels, 100u);
        for (const std::string& f : {a.exactImage, a.image, a.heatMap})
            EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
    }
    std::ifstream analysisCsv(dir / r.analysisCsv);
    lines = 0;
    while (std::getline(analysisCsv, line))
        ++lines;
    EXPECT_EQ(lines, 1 + 4);
    std::ifstream html(dir / "report.html");
    std::stringstream text;
    text << html.rdbuf();
    EXPECT_NE(text.str().find("<svg"), std::string::npos);
    EXPECT_NE(text.str().find("Curvature analysis"), std::string::npos);
    EXPECT_NE(text.str().find("data:image/png;base64,"), std::string::npos);
    for (const ComparisonRow& row : r.rows)
        EXPECT_NE(text.str().find(row.variant.label), std::string::npos);
}

TEST(Comparison, CancelledRunSaysSoAndWritesNoReport) {
    const auto scene = loadScene("two-patches.s3d");
    const test_support::TempDir dir;
    const std::atomic<bool> cancel{true};
    const auto compared = runComparison(scene, scene->effectiveCamera(4.0 / 3.0), 32, 24, 1,
                                        dir.path().string(), {}, &cancel);
    ASSERT_FALSE(compared.ok());
    EXPECT_EQ(compared.error().kind(), core::ErrorKind::Cancelled);
    for (const auto& name : dir.entries())
        EXPECT_EQ(name.find("report"), std::string::npos) << name;
}

TEST(Comparison, ImageDifferenceMetrics) {
    std::vector<uint8_t> a(30, 100), b = a;
    EXPECT_EQ(compareImages(a, b).rmse, 0.0);
    b[0] = 100 + 51; // one channel of one pixel of ten: 0.2 off
    const ImageDifference d = compareImages(a, b);
    EXPECT_NEAR(d.rmse, std::sqrt(0.2 * 0.2 / 30), 1e-12);
    EXPECT_NEAR(d.psnr, 20 * std::log10(1 / d.rmse), 1e-9);
    EXPECT_NEAR(d.visiblePercent, 10.0, 1e-12);
}
