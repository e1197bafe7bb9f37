// The parent's side of patchwork-import (see CadImportProcess.h): spawn, limits, progress over a
// pipe, the scene back through an s3d file written atomically in a private temporary folder.
#include "patchwork/io/CadImportProcess.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/S3dReader.h"
#include "patchwork/core/Text.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

extern char** environ;

namespace io {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// A folder only this import uses, removed with everything in it.
class PrivateFolder {
public:
    PrivateFolder() {
        std::string pattern = (fs::temp_directory_path() / "patchwork-import-XXXXXX").string();
        if (!mkdtemp(pattern.data()))
            throw core::Error::io(core::cat("cannot make a temporary folder: ", std::strerror(errno)),
                                  pattern);
        m_path = pattern;
    }
    ~PrivateFolder() {
        std::error_code ignored;
        fs::remove_all(m_path, ignored);
    }
    const fs::path& path() const { return m_path; }

private:
    fs::path m_path;
};

struct Child {
    pid_t pid = -1;
    int output = -1; // its stdout
};

Child spawnHelper(const std::string& helper, const std::string& in, const fs::path& out,
                  const fs::path& errors, long memoryMegabytes, bool faceNames) {
    int pipeFds[2];
    if (pipe2(pipeFds, O_CLOEXEC) != 0)
        throw core::Error::io(core::cat("cannot make a pipe: ", std::strerror(errno)));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, errors.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const std::string memory = std::to_string(memoryMegabytes);
    std::vector<std::string> args{helper, in, out.string()};
    if (memoryMegabytes > 0)
        args.insert(args.end(), {"--memory-mb", memory});
    if (!faceNames)
        args.emplace_back("--no-face-names");
    std::vector<char*> argv;
    for (std::string& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    Child child;
    const int spawned = posix_spawn(&child.pid, helper.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(pipeFds[1]);
    if (spawned != 0) {
        close(pipeFds[0]);
        throw core::Error::io(core::cat("cannot start ", helper, ": ", std::strerror(spawned)));
    }
    child.output = pipeFds[0];
    return child;
}

int killAndWait(pid_t pid) {
    kill(pid, SIGKILL);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
}

// Reads the helper's progress lines until it closes its output; false when stopped (cancel or
// the time limit), the helper then killed.
enum class Ending { Finished, Cancelled, TimedOut };

Ending follow(const Child& child, const std::function<void(double)>& progress,
              const std::atomic<bool>* cancel, double timeoutSeconds) {
    const auto start = std::chrono::steady_clock::now();
    std::string pending;
    char buffer[4096];
    for (;;) {
        if (cancel && cancel->load())
            return Ending::Cancelled;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (timeoutSeconds > 0 && elapsed > timeoutSeconds)
            return Ending::TimedOut;
        pollfd fd{child.output, POLLIN, 0};
        const int ready = poll(&fd, 1, 50);
        if (ready < 0 && errno == EINTR)
            continue;
        if (ready <= 0)
            continue;
        const ssize_t n = read(child.output, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return Ending::Finished;
        pending.append(buffer, static_cast<size_t>(n));
        for (size_t end; (end = pending.find('\n')) != std::string::npos; pending.erase(0, end + 1)) {
            const std::string line = pending.substr(0, end);
            if (progress && line.rfind("progress ", 0) == 0)
                progress(std::atof(line.c_str() + 9));
        }
    }
}

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' '))
        s.pop_back();
    return s;
}

} // namespace

CadIsolation defaultIsolation() {
    CadIsolation isolation;
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
    isolation.memoryMegabytes = pages > 0 && pageSize > 0 ? pages / 1024 * pageSize / 1024 * 3 / 4 : 0;
    isolation.timeoutSeconds = 600;
    if (const char* mb = std::getenv("PATCHWORK_IMPORT_MEMORY_MB"))
        isolation.memoryMegabytes = std::atol(mb);
    if (const char* s = std::getenv("PATCHWORK_IMPORT_TIMEOUT_S"))
        isolation.timeoutSeconds = std::atof(s);
    return isolation;
}

std::string importHelperPath() {
    std::vector<fs::path> candidates;
    if (const char* named = std::getenv("PATCHWORK_IMPORT_HELPER"))
        candidates.emplace_back(named);
    std::error_code error;
    const fs::path self = fs::read_symlink("/proc/self/exe", error);
    if (!error)
        candidates.push_back(self.parent_path() / "patchwork-import");
    candidates.emplace_back(PATCHWORK_IMPORT_BUILD_PATH);
    for (const fs::path& c : candidates)
        if (access(c.c_str(), X_OK) == 0)
            return c.string();
    throw core::Error::io("patchwork-import, the helper that reads STEP and IGES files, is missing "
                          "(install it beside patchwork-cli, or set PATCHWORK_IMPORT_HELPER)");
}

namespace {

// A sanitizer's report (the tests' ASan build) is a crash all the same: its first line says what.
std::optional<std::string> sanitizerReport(const std::string& said) {
    for (const char* marker : {"ERROR: AddressSanitizer", "ERROR: ThreadSanitizer", "runtime error:"}) {
        const size_t at = said.find(marker);
        if (at != std::string::npos)
            return said.substr(at, said.find('\n', at) - at);
    }
    return std::nullopt;
}

struct Crash {
    std::string what;
};

CadImportResult attempt(const std::string& path, const std::string& helper,
                        const std::function<void(double)>& progress, const std::atomic<bool>* cancel,
                        const CadIsolation& isolation, bool faceNames) {
    const PrivateFolder folder;
    const fs::path out = folder.path() / "scene.s3d", errors = folder.path() / "errors.txt";
    const Child child = spawnHelper(helper, path, out, errors, // it runs where we do
                                    isolation.memoryMegabytes, faceNames);
    const Ending ending = follow(child, progress, cancel, isolation.timeoutSeconds);
    close(child.output);
    int status = 0;
    if (ending != Ending::Finished) {
        killAndWait(child.pid);
        if (ending == Ending::Cancelled)
            throw core::Error::cancelled();
        throw core::Error::badInput(core::cat("reading it took longer than ", isolation.timeoutSeconds,
                                              " s: stopped; nothing was changed"),
                                    path);
    }
    while (waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
    }
    const std::string said = trimmed(slurp(errors));
    if (WIFSIGNALED(status)) {
        const int signal = WTERMSIG(status);
        throw Crash{core::cat("signal ", signal, ", ", strsignal(signal))};
    }
    if (const auto report = sanitizerReport(said))
        throw Crash{*report};
    switch (WEXITSTATUS(status)) {
    case 0:
        break;
    case 1:
        throw core::Error::badInput(said.empty() ? "the file could not be read" : said);
    case 3:
        throw core::Error::io(said);
    case 4:
        throw core::Error::badInput(core::cat("reading it needed more than its memory limit (",
                                              isolation.memoryMegabytes, " MB); nothing was changed"),
                                    path);
    default:
        throw core::Error::badInput(core::cat("the import helper failed (exit status ",
                                              WEXITSTATUS(status), "): ", said),
                                    path);
    }
    CadImportResult result;
    result.scene = core::readS3dFile(out.string()).scene;
    result.report = detail::parseReport(slurp(out.string() + ".report"));
    return result;
}

} // namespace

CadImportResult importCadIsolated(const std::string& path, const std::function<void(double)>& progress,
                                  const std::atomic<bool>* cancel, const CadIsolation& isolation) {
    if (!fs::exists(path))
        throw core::Error::io("no such file", path);
    const std::string helper = importHelperPath();
    try {
        return attempt(path, helper, progress, cancel, isolation, true);
    } catch (const Crash& first) {
        // Open CASCADE's walk for face names crashes on some files its reader otherwise reads.
        try {
            CadImportResult result = attempt(path, helper, progress, cancel, isolation, false);
            result.report.warnings.insert(
                result.report.warnings.begin(),
                core::cat("faces are unnamed: Open CASCADE crashed collecting their names (",
                          first.what, "), so the file was read again without them"));
            return result;
        } catch (const Crash& again) {
            throw core::Error::badInput(core::cat("Open CASCADE crashed reading it (", again.what,
                                                  "); nothing was changed"),
                                        path);
        }
    }
}

namespace detail {

std::string reportText(const CadImportReport& r) {
    auto oneLine = [](std::string s) {
        for (char& c : s)
            if (c == '\n' || c == '\r')
                c = ' ';
        return s;
    };
    std::string text = core::cat("format ", r.format, "\nlengthUnit ", r.lengthUnit, "\nfaces ",
                                 r.faces, "\npatches ", r.patches, "\nhealed ", r.healed,
                                 "\nmeshFallbacks ", r.meshFallbacks, "\nlost ", r.lost, "\n");
    for (const std::string& h : r.healing)
        text += "healing " + oneLine(h) + "\n";
    for (const std::string& w : r.warnings)
        text += "warning " + oneLine(w) + "\n";
    return text;
}

CadImportReport parseReport(const std::string& text) {
    CadImportReport r;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        const size_t space = line.find(' ');
        const std::string key = line.substr(0, space);
        const std::string value = space == std::string::npos ? std::string() : line.substr(space + 1);
        auto count = [&] { return static_cast<size_t>(std::strtoull(value.c_str(), nullptr, 10)); };
        if (key == "format") r.format = value;
        else if (key == "lengthUnit") r.lengthUnit = value;
        else if (key == "faces") r.faces = count();
        else if (key == "patches") r.patches = count();
        else if (key == "healed") r.healed = count();
        else if (key == "meshFallbacks") r.meshFallbacks = count();
        else if (key == "lost") r.lost = count();
        else if (key == "healing") r.healing.push_back(value);
        else if (key == "warning") r.warnings.push_back(value);
    }
    return r;
}

} // namespace detail

} // namespace io
