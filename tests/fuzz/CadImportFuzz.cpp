// libFuzzer target for the STEP and IGES import (a stranger's file), driven by mutations of the
// corpus's real files: any input either imports or is refused with a core::Error, every face
// is accounted for (patches + mesh fallbacks + lost = faces read), and what imports is a valid
// scene (patches evaluate, trims pass the s3d rules, written as s3d it reads back the same).
// Open CASCADE's own crashes on malformed files are what the import helper process isolates in
// the program; scripts/fuzz-cad.sh tells them from ours by the crashing frame.
#include "patchwork/io/CadImport.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Evaluator.h"
#include "patchwork/core/S3dReader.h"
#include "patchwork/core/S3dWriter.h"
#include "patchwork/core/Trim.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

// Open CASCADE reads files by name: one temporary per process, the extension telling the format
// (IGES inputs start with the column-73 section letter of a start line).
std::string inputFile(const uint8_t* data, size_t size) {
    const bool iges = size >= 73 && data[72] == 'S';
    static const std::string stem = "/tmp/patchwork-cad-fuzz-" + std::to_string(getpid());
    const std::string path = stem + (iges ? ".igs" : ".stp");
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f)
        std::abort();
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    return path;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = inputFile(data, size);
    try {
        const io::CadImportResult r = io::importCad(path);
        const io::CadImportReport& report = r.report;
        if (report.patches + report.meshFallbacks + report.lost != report.faces ||
            r.scene.patches.size() != report.patches || r.scene.meshes.size() != report.meshFallbacks)
            std::abort(); // a face unaccounted for
        for (const core::PatchObject& p : r.scene.patches) {
            const auto [u0, u1] = p.surface.domain(core::ParamDir::U);
            const auto [v0, v1] = p.surface.domain(core::ParamDir::V);
            if (core::trimLoopsProblem(p.trims, u0, u1, v0, v1))
                std::abort(); // trims the s3d reader would refuse
            for (double u : {0.0, 0.5, 1.0})
                for (double v : {0.0, 0.5, 1.0})
                    (void)core::evaluateDeBoor(p.surface, u0 + u * (u1 - u0), v0 + v * (v1 - v0));
        }
        const core::S3dReadResult again = core::readS3d(core::writeS3d(r.scene), "written.s3d");
        if (!(again.scene == r.scene))
            std::abort(); // the import made a scene its own format cannot hold
    } catch (const core::Error&) {
        // refused with a message: fine
    }
    return 0;
}
