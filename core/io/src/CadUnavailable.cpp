// Built without Open CASCADE (-DPATCHWORK_WITH_OPENCASCADE=OFF): STEP and IGES are still
// recognised by name, so a user learns why they do not open instead of "unknown format".
#include "patchwork/io/CadExport.h"
#include "patchwork/io/CadImport.h"

#include "patchwork/core/Error.h"

namespace io {

namespace {
[[noreturn]] void unavailable(const std::string& path) {
    throw core::Error::badInput("this Patchwork was built without Open CASCADE, so it cannot read "
                                "or write STEP and IGES (rebuild with PATCHWORK_WITH_OPENCASCADE=ON)",
                                path);
}
} // namespace

bool hasOpenCascade() {
    return false;
}

CadImportResult importCad(const std::string& path, const std::function<void(double)>&,
                          const std::atomic<bool>*, const CadReadOptions&) {
    unavailable(path);
}

CadExportReport exportCad(const core::Scene&, const std::string& path, const CadExportOptions&) {
    unavailable(path);
}

} // namespace io
