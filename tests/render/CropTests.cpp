// Renders split for a farm: a crop's pixels are the whole frame's, bit for bit, at any offset
// and size (packets stay aligned to the frame), with any thread count; the seed changes the
// jitter and only the jitter.
#include "RenderTestSupport.h"

#include "patchwork/render/BlockingRender.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace render;
using namespace render_test;

namespace {

RenderJob frame(const core::Scene& scene, int spp, uint32_t seed = 0) {
    RenderJob job;
    job.width = 83; // not a multiple of the 4 x 2 packets nor of the tiles
    job.height = 61;
    job.settings.samplesPerPixel = spp;
    job.settings.seed = seed;
    job.camera = scene.effectiveCamera(double(job.width) / job.height);
    return job;
}

// Bit patterns, not values: -0 and NaN would hide behind ==.
bool samePixel(const glm::vec3& a, const glm::vec3& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

} // namespace

TEST(Crops, AreTheWholeFramesPixelsBitForBit) {
    for (const char* name : {"32-patches.s3d", "bezier-vase.s3d", "trimmed-plate.s3d"})
        for (Method method : {Method::Direct, Method::Tessellated}) {
            SCOPED_TRACE(std::string(name) + " " + std::string(toString(method)));
            const auto scene = loadScene(name);
            GeometrySettings g;
            g.method = method;
            const RenderScene rs(scene, g);
            RenderJob job = frame(*scene, 3, 7);
            const RenderResult whole = renderBlocking(rs, job);
            for (PixelWindow crop : {PixelWindow{0, 0, 83, 61}, PixelWindow{1, 1, 30, 21},
                                     PixelWindow{37, 13, 46, 48}, PixelWindow{82, 60, 1, 1},
                                     PixelWindow{5, 0, 3, 61}, PixelWindow{6, 0, 1, 61}, PixelWindow{0, 30, 83, 1}}) {
                job.crop = crop;
                for (int threads : {1, 2}) {
                    job.settings.threads = threads;
                    const RenderResult part = renderBlocking(rs, job);
                    ASSERT_EQ(part.film.width(), crop.width);
                    ASSERT_EQ(part.film.originX(), crop.x);
                    size_t differ = 0;
                    for (int y = crop.y; y < crop.y + crop.height; ++y)
                        for (int x = crop.x; x < crop.x + crop.width; ++x) {
                            differ += !samePixel(part.film.pixel(x, y), whole.film.pixel(x, y));
                            ASSERT_EQ(part.film.samples(x, y), 3u);
                        }
                    EXPECT_EQ(differ, 0u) << "crop " << crop.x << "," << crop.y << " " << crop.width
                                          << "x" << crop.height << ", " << threads << " thread(s)";
                }
            }
            job.crop.reset();
        }
}

TEST(Crops, TheSeedChangesTheJitterOnly) {
    const auto scene = loadScene("two-patches.s3d");
    const RenderScene rs(scene, GeometrySettings{});
    // One sample per pixel goes through the centre whatever the seed.
    const RenderResult a = renderBlocking(rs, frame(*scene, 1, 1));
    const RenderResult b = renderBlocking(rs, frame(*scene, 1, 2));
    // Several: the same seed, the same image; another seed, another image.
    const RenderResult c = renderBlocking(rs, frame(*scene, 4, 1));
    const RenderResult d = renderBlocking(rs, frame(*scene, 4, 1));
    const RenderResult e = renderBlocking(rs, frame(*scene, 4, 2));
    size_t ab = 0, cd = 0, ce = 0;
    for (int y = 0; y < 61; ++y)
        for (int x = 0; x < 83; ++x) {
            ab += !samePixel(a.film.pixel(x, y), b.film.pixel(x, y));
            cd += !samePixel(c.film.pixel(x, y), d.film.pixel(x, y));
            ce += !samePixel(c.film.pixel(x, y), e.film.pixel(x, y));
        }
    EXPECT_EQ(ab, 0u);
    EXPECT_EQ(cd, 0u);
    EXPECT_GT(ce, 100u) << "edges and highlights move with the jitter";
    for (int s = 0; s < 16; ++s) // still stratified: sample s in its own cell
        for (uint32_t seed : {0u, 1u, 99u}) {
            const glm::dvec2 p = samplePosition(10, 20, s, 16, seed);
            EXPECT_EQ(int(p.x * 4), s % 4);
            EXPECT_EQ(int(p.y * 4), s / 4);
        }
}
