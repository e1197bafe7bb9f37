#include "patchwork/io/AtomicFile.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Text.h"

#include <QSaveFile>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <filesystem>
#include <random>
#include <unistd.h>

namespace io {

void writeFileAtomically(const std::string& path, std::string_view data) {
    QSaveFile file(QString::fromStdString(path));
    if (file.open(QIODevice::WriteOnly) &&
        file.write(data.data(), qint64(data.size())) == qint64(data.size()) && file.commit())
        return;
    throw core::Error::io(file.errorString().toStdString(), path);
}

namespace {

// Unique among processes (pid), threads and calls (counter), and across reuse of pids
// (random): two writers of one target never share a temporary.
std::string temporaryBeside(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    thread_local std::mt19937 random{std::random_device{}()};
    const std::filesystem::path target(path);
    const std::string name = core::cat(".", target.stem().string(), ".", getpid(), "-",
                                       counter++, "-", random(), ".part",
                                       target.extension().string());
    return (target.parent_path() / name).string();
}

} // namespace

void writeThroughTemporary(const std::string& path, const WriteToPath& write) {
    const std::string temporary = temporaryBeside(path);
    auto discard = [&] {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
    };
    std::string problem;
    try {
        if (!write(temporary, problem)) {
            discard();
            throw core::Error::io(problem.empty() ? "writing failed" : problem, path);
        }
    } catch (...) {
        discard();
        throw;
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        discard();
        throw core::Error::io(ec.message(), path);
    }
}

} // namespace io
