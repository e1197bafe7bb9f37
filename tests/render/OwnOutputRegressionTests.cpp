// Regression tests of our own output, not of correctness: small renders of a few scenes compared
// with images this renderer made before (tests/data/baselines). They catch a change to the
// pictures that nobody meant; the truth the pictures are held to is in the other tests
// (analytic surfaces, the reference, pixel read-backs). Tolerance: no pixel channel off by more than kMaxLevels, and at
// most kMaxOffFraction of the pixels off at all (room for rounding in another compiler or
// CPU, none for a changed shading rule). scripts/update-baselines.sh regenerates them on
// purpose and shows what changed.
#include "RenderTestSupport.h"

#include "patchwork/io/ImageFile.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

using namespace render;
using namespace render_test;

namespace {

constexpr int kWidth = 96, kHeight = 72;
constexpr int kMaxLevels = 8;              // of 255
constexpr double kMaxOffFraction = 0.005;  // of the pixels

struct Baseline {
    const char* scene;
    Method method;
    int samples;
};

std::string baselineName(const Baseline& b) {
    return std::filesystem::path(b.scene).stem().string() + "-" +
           std::string(toString(b.method)) + ".png";
}

void PrintTo(const Baseline& b, std::ostream* os) {
    *os << baselineName(b);
}

class OwnOutputRegression : public ::testing::TestWithParam<Baseline> {};

} // namespace

TEST_P(OwnOutputRegression, RenderIsTheImageWeCommittedBefore) {
    const Baseline& b = GetParam();
    const auto scene = loadScene(b.scene);
    RenderJob job;
    job.width = kWidth;
    job.height = kHeight;
    job.camera = scene->effectiveCamera(double(kWidth) / kHeight);
    job.settings.geometry.method = b.method;
    job.settings.samplesPerPixel = b.samples;
    job.settings.threads = 2;
    const RenderScene rs(scene, job.settings.geometry);
    const io::RgbImage image = toImage(renderBlocking(rs, job).film);
    const std::vector<uint8_t> rendered = io::toSrgb8(image);

    const std::string path =
        std::string(PATCHWORK_TEST_DATA_DIR) + "/baselines/" + baselineName(b);
    if (std::getenv("PATCHWORK_UPDATE_BASELINES")) { // scripts/update-baselines.sh
        io::writeImage(path, image);
        GTEST_SKIP() << "wrote " << path;
    }
    const io::Rgb8Image baseline = io::readRgb8(path);
    ASSERT_EQ(baseline.width, kWidth);
    ASSERT_EQ(baseline.height, kHeight);
    int worst = 0;
    size_t off = 0;
    for (size_t p = 0; p < size_t(kWidth) * kHeight; ++p) {
        int pixelWorst = 0;
        for (int c = 0; c < 3; ++c)
            pixelWorst = std::max(pixelWorst, std::abs(int(rendered[3 * p + c]) -
                                                       int(baseline.rgb[3 * p + c])));
        worst = std::max(worst, pixelWorst);
        off += pixelWorst > 0;
    }
    if (const char* out = std::getenv("PATCHWORK_BASELINE_OUT"); out && (worst || off))
        io::writeImage(std::string(out) + "/" + baselineName(b), image); // for the script
    EXPECT_LE(worst, kMaxLevels) << baselineName(b);
    EXPECT_LE(double(off) / (kWidth * kHeight), kMaxOffFraction)
        << off << " pixels differ in " << baselineName(b);
}

INSTANTIATE_TEST_SUITE_P(
    Shading, OwnOutputRegression,
    ::testing::Values(Baseline{"two-patches.s3d", Method::Direct, 1},
                      Baseline{"two-patches.s3d", Method::Tessellated, 1},
                      Baseline{"rational-sphere.s3d", Method::Direct, 4},
                      Baseline{"mixed-degrees.s3d", Method::Direct, 1},
                      Baseline{"32-patches.s3d", Method::Tessellated, 1}),
    [](const ::testing::TestParamInfo<Baseline>& info) {
        std::string name = baselineName(info.param);
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c)))
                c = '_';
        return name;
    });
