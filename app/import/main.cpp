// patchwork-import: reads one STEP or IGES file in a process of its own, so that a file that
// crashes Open CASCADE (or us), hangs or eats memory takes down only this helper and never the
// editor's open document or the CLI (core/io/src/CadImportProcess.cpp starts it).
//   patchwork-import IN OUT.s3d [--memory-mb N] [--no-face-names]
// Writes the scene to OUT.s3d and the import's report to OUT.s3d.report (both atomically),
// progress as "progress P" lines on stdout. Exit: 0 done, 1 the file is bad (stderr says why),
// 2 bad usage, 3 a file could not be read or written, 4 out of memory.
#include "patchwork/io/AtomicFile.h"
#include "patchwork/io/CadImport.h"
#include "patchwork/io/CadImportProcess.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/S3dWriter.h"

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true; // their shadow memory is terabytes of address space
#else
constexpr bool kSanitized = false;
#endif

void limitMemory(long megabytes) {
    if (megabytes <= 0 || kSanitized)
        return;
    const rlim_t bytes = static_cast<rlim_t>(megabytes) * 1024 * 1024;
    const rlimit limit{bytes, bytes};
    setrlimit(RLIMIT_AS, &limit);
}

} // namespace

int main(int argc, char** argv) {
    io::CadReadOptions options;
    for (int i = 3; i < argc; ++i) {
        if (std::strcmp(argv[i], "--memory-mb") == 0 && i + 1 < argc) {
            limitMemory(std::atol(argv[++i]));
        } else if (std::strcmp(argv[i], "--no-face-names") == 0) {
            options.faceNames = false;
        } else {
            argc = 0; // usage
        }
    }
    if (argc < 3) {
        std::fprintf(stderr, "usage: patchwork-import IN OUT.s3d [--memory-mb N] [--no-face-names]\n");
        return 2;
    }
    const std::string in = argv[1], out = argv[2];
    try {
        const auto progress = [](double p) {
            std::printf("progress %.4f\n", p);
            std::fflush(stdout);
        };
        const io::CadImportResult result = io::importCad(in, progress, nullptr, options);
        io::writeFileAtomically(out, core::writeS3d(result.scene));
        io::writeFileAtomically(out + ".report", io::detail::reportText(result.report));
        return 0;
    } catch (const core::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return e.kind() == core::ErrorKind::Io ? 3 : 1;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "out of memory\n");
        return 4;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}
