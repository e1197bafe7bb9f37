#pragma once
// A fresh directory per test, removed afterwards: unique names, so tests run in parallel
// (ctest -j) never share a file.
#include <atomic>
#include <algorithm>
#include <filesystem>
#include <vector>
#include <random>
#include <string>
#include <system_error>
#include <unistd.h>

namespace test_support {

class TempDir {
public:
    TempDir() {
        static std::atomic<int> counter{0};
        std::random_device random;
        for (;;) {
            m_path = std::filesystem::temp_directory_path() /
                     ("patchwork-test-" + std::to_string(getpid()) + "-" +
                      std::to_string(counter++) + "-" + std::to_string(random()));
            std::error_code error;
            if (std::filesystem::create_directory(m_path, error))
                break;
        }
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(m_path, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return m_path; }
    std::string file(const std::string& name) const { return (m_path / name).string(); }
    // Names of everything inside, sorted (to assert that nothing was left behind).
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : std::filesystem::directory_iterator(m_path))
            names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

private:
    std::filesystem::path m_path;
};

} // namespace test_support
