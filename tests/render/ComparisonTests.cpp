#include "RenderTestSupport.h"

#include "render/Comparison.h"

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
    const auto dir = std::filesystem::temp_directory_path() / "patchwork-compare-test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const core::Camera camera = scene->effectiveCamera(64.0 / 48.0);
    std::vector<double> fractions;
    const ComparisonResult r =
        runComparison(scene, camera, 64, 48, 2, dir.string(),
                      [&](double f, const std::string&) { fractions.push_back(f); });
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
    // The reference differs from itself by zero.
    EXPECT_EQ(r.reference.difference.rmse, 0.0);
    EXPECT_EQ(r.reference.difference.visiblePercent, 0.0);
    EXPECT_TRUE(std::isinf(r.reference.difference.psnr));
    // The CSV has a header, one line per variant and the reference; the HTML embeds images.
    std::ifstream csv(dir / "report.csv");
    std::string line;
    int lines = 0;
    while (std::getline(csv, line))
        ++lines;
    EXPECT_EQ(lines, 1 + 8 + 1);
    std::ifstream html(dir / "report.html");
    std::stringstream text;
    text << html.rdbuf();
    EXPECT_NE(text.str().find("<svg"), std::string::npos);
    EXPECT_NE(text.str().find("data:image/png;base64,"), std::string::npos);
    for (const ComparisonRow& row : r.rows)
        EXPECT_NE(text.str().find(row.variant.label), std::string::npos);
    std::filesystem::remove_all(dir);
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
