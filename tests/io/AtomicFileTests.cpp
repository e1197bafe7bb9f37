// The one atomic writer: whole files or none, the old file kept on failure, and no shared
// temporary between writers of one target.
#include "TempDir.h"

#include "patchwork/core/Error.h"
#include "patchwork/io/AtomicFile.h"
#include "patchwork/io/ImageFile.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <thread>

using test_support::TempDir;

namespace {

std::string contents(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

TEST(AtomicFile, WritesAndReplacesWholeFiles) {
    const TempDir dir;
    const std::string path = dir.file("scene.s3d");
    io::writeFileAtomically(path, "first");
    EXPECT_EQ(contents(path), "first");
    io::writeFileAtomically(path, std::string(100000, 'x'));
    EXPECT_EQ(contents(path), std::string(100000, 'x'));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"scene.s3d"});
}

TEST(AtomicFile, UnwritablePathThrowsNamingItAndKeepsTheOldFile) {
    const TempDir dir;
    try {
        io::writeFileAtomically(dir.file("missing/scene.s3d"), "data");
        FAIL() << "no error";
    } catch (const core::Error& e) {
        EXPECT_EQ(e.kind(), core::ErrorKind::Io);
        EXPECT_EQ(e.file(), dir.file("missing/scene.s3d"));
        EXPECT_NE(std::string(e.what()).find("missing/scene.s3d"), std::string::npos);
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFile, FailingLibraryWriteLeavesNothingAndKeepsTheOldFile) {
    const TempDir dir;
    const std::string path = dir.file("mesh.obj");
    io::writeFileAtomically(path, "good");
    std::string seen;
    EXPECT_THROW(io::writeThroughTemporary(path,
                                           [&](const std::string& temporary, std::string& problem) {
                                               seen = temporary;
                                               std::ofstream(temporary) << "half";
                                               problem = "disk full";
                                               return false;
                                           }),
                 core::Error);
    EXPECT_NE(seen, path);
    EXPECT_EQ(std::filesystem::path(seen).extension(), ".obj"); // libraries pick the format by it
    EXPECT_EQ(contents(path), "good");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"mesh.obj"});
}

TEST(AtomicFile, ConcurrentWritersOfOneTargetNeverShareATemporary) {
    const TempDir dir;
    const std::string path = dir.file("image.png");
    std::vector<std::string> temporaries(8);
    std::vector<std::thread> writers;
    for (size_t k = 0; k < temporaries.size(); ++k)
        writers.emplace_back([&, k] {
            io::writeThroughTemporary(path, [&](const std::string& temporary, std::string&) {
                temporaries[k] = temporary;
                std::ofstream(temporary) << std::string(10000, char('a' + k));
                return bool(std::ofstream(temporary, std::ios::app));
            });
        });
    for (auto& w : writers)
        w.join();
    std::sort(temporaries.begin(), temporaries.end());
    EXPECT_EQ(std::unique(temporaries.begin(), temporaries.end()), temporaries.end());
    // One writer's whole file won; nothing else is left.
    const std::string result = contents(path);
    ASSERT_EQ(result.size(), 10000u);
    EXPECT_EQ(result, std::string(10000, result[0]));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"image.png"});
}

TEST(ImageFile, PngRoundTripsExactlyAndBadNamesAreRefused) {
    const TempDir dir;
    io::RgbImage image{3, 2, {}};
    for (int i = 0; i < 6; ++i)
        image.linear.insert(image.linear.end(), {i / 5.0f, 1.0f - i / 5.0f, 0.25f});
    io::writeImage(dir.file("a.png"), image);
    const io::Rgb8Image back = io::readRgb8(dir.file("a.png"));
    EXPECT_EQ(back.width, 3);
    EXPECT_EQ(back.height, 2);
    EXPECT_EQ(back.rgb, io::toSrgb8(image));
    EXPECT_THROW(io::writeImage(dir.file("a.bmpx"), image), core::Error);
    EXPECT_THROW(io::writeImage(dir.file("no/a.png"), image), core::Error);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"a.png"});
}
