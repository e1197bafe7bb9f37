// The read position of a file another library reads (see FileReadWatch.h).
#include "FileReadWatch.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <system_error>

namespace io::detail {
namespace {

namespace fs = std::filesystem;

// This process's descriptor open on `file`, if any.
std::optional<std::string> descriptorOn(const fs::path& file) {
    std::error_code error;
    for (const fs::directory_entry& entry : fs::directory_iterator("/proc/self/fd", error)) {
        std::error_code linkError;
        const fs::path target = fs::read_symlink(entry.path(), linkError);
        if (!linkError && target == file)
            return entry.path().filename().string();
    }
    return std::nullopt;
}

std::optional<long long> positionOf(const std::string& descriptor) {
    std::ifstream info("/proc/self/fdinfo/" + descriptor);
    std::string key;
    long long value = 0;
    while (info >> key >> value)
        if (key == "pos:")
            return value;
    return std::nullopt;
}

// Open CASCADE's STEP parser reads the file (lexing), then builds its entities from what it read
// without reading more: about half as long again for a 100 MB assembly. The reading is the first
// 60% of the fraction reported, the building's estimate the rest.
constexpr double kReadShare = 0.6, kBuildPerRead = 0.5;

} // namespace

FileReadWatch::FileReadWatch(const std::string& path, std::function<void(double)> report) {
    std::error_code error;
    const fs::path file = fs::canonical(path, error);
    const auto size = fs::file_size(path, error);
    if (error || size == 0 || !report)
        return;
    m_thread = std::jthread([file, size, report = std::move(report)](std::stop_token stop) {
        using Clock = std::chrono::steady_clock;
        const Clock::time_point start = Clock::now();
        std::optional<Clock::time_point> readAll; // when the last byte was read
        double reported = 0;
        std::optional<std::string> descriptor;
        while (!stop.stop_requested()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            double fraction = reported;
            if (!readAll) {
                if (!descriptor)
                    descriptor = descriptorOn(file);
                const std::optional<long long> at = descriptor ? positionOf(*descriptor) : std::nullopt;
                if (at && *at < static_cast<long long>(size))
                    fraction = kReadShare * double(*at) / double(size);
                else if (at || reported > 0)
                    readAll = Clock::now(); // at the end, or closed after reading
            }
            if (readAll) { // building from what was read: an estimate, that moves and never ends
                const double readFor = std::chrono::duration<double>(*readAll - start).count();
                const double since = std::chrono::duration<double>(Clock::now() - *readAll).count();
                fraction = kReadShare + (1 - kReadShare) *
                                            (1 - std::exp(-since / (kBuildPerRead * readFor + 0.1)));
            }
            if (fraction > reported)
                report(reported = fraction);
        }
    });
}

FileReadWatch::~FileReadWatch() {
    if (m_thread.joinable()) {
        m_thread.request_stop();
        m_thread.join();
    }
}

} // namespace io::detail
