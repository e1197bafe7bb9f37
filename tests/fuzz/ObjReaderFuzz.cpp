// libFuzzer target for the OBJ free-form reader (a stranger's file): any input either loads or is
// refused with a core::Error; what loads writes back as OBJ and reads again with the same
// surfaces, trims and names (the reader and writer promise that to the bit); loaded patches
// evaluate.
#include "patchwork/io/ObjFile.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Evaluator.h"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const io::ObjReadResult r =
            io::readObj(std::string(reinterpret_cast<const char*>(data), size), "fuzz.obj");
        const io::ObjReadResult again = io::readObj(io::writeObj(r.scene), "written.obj");
        if (again.scene.patches.size() != r.scene.patches.size())
            std::abort(); // the writer lost a surface
        for (size_t i = 0; i < r.scene.patches.size(); ++i) {
            const core::PatchObject& a = r.scene.patches[i];
            const core::PatchObject& b = again.scene.patches[i];
            if (!(a.surface == b.surface) || !(a.trims == b.trims) || a.name != b.name)
                std::abort(); // ... or changed one
            const auto [u0, u1] = a.surface.domain(core::ParamDir::U);
            const auto [v0, v1] = a.surface.domain(core::ParamDir::V);
            for (double u : {0.0, 0.37, 1.0})
                for (double v : {0.0, 0.61, 1.0})
                    (void)core::evaluateDeBoor(a.surface, u0 + u * (u1 - u0), v0 + v * (v1 - v0));
        }
    } catch (const core::Error&) {
        // refused with a message: fine
    }
    return 0;
}
