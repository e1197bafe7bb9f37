#pragma once
// The real CAD files of tests/data/cad/corpus (writers and sources in its README), for the
// tests that check each of them: their names, and each unpacked into a temporary directory.
#include "TempDir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace cad_tests {

// Under the sanitizers the import itself is what is checked (every file converted with ASan and
// UBSan watching, faces counted); what is measured against Open CASCADE (areas, extents, rays)
// the Release suite checks, at a tenth of the time: measured to convergence under ASan the
// areas alone cost 25 minutes of CPU.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kMeasure = false;
#else
inline constexpr bool kMeasure = true;
#endif

inline const std::filesystem::path kCorpus =
    std::filesystem::path(PATCHWORK_SOURCE_DIR) / "tests/data/cad/corpus";

inline std::vector<std::string> corpusFiles() {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(kCorpus))
        if (entry.path().extension() == ".gz")
            names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

// The corpus is kept gzipped (a fifth of the size); Open CASCADE reads plain files.
inline std::string unpacked(const std::string& name, const test_support::TempDir& dir) {
    const std::string out = (dir.path() / name).string();
    const std::string command =
        "gzip -dc '" + (kCorpus / (name + ".gz")).string() + "' > '" + out + "'";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return out;
}

} // namespace cad_tests
