// libFuzzer target for the s3d reader: any input either loads or is reported with an core::Error;
// what loads writes back and reads again to the same scene; loaded patches evaluate.
#include "patchwork/core/Evaluator.h"
#include "patchwork/core/S3dReader.h"
#include "patchwork/core/S3dWriter.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const core::S3dReadResult r =
            core::readS3d(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.s3d");
        const std::string text = core::writeS3d(r.scene);
        const core::S3dReadResult again = core::readS3d(text, "written.s3d");
        if (!(again.scene == r.scene))
            std::abort(); // the writer lost or changed something
        for (const auto& p : r.scene.patches)
            for (double u : {0.0, 0.37, 1.0})
                for (double v : {0.0, 0.61, 1.0}) {
                    const auto [u0, u1] = p.surface.domain(core::ParamDir::U);
                    const auto [v0, v1] = p.surface.domain(core::ParamDir::V);
                    const double uu = u0 + u * (u1 - u0), vv = v0 + v * (v1 - v0);
                    (void)core::evaluateDeBoor(p.surface, uu, vv);
                    (void)core::evaluateBasis(p.surface, uu, vv);
                }
    } catch (const core::Error&) {
        // rejected with a message: fine
    }
    return 0;
}
