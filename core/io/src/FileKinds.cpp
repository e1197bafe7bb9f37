// Files told apart by extension (no Qt: the STEP and IGES import's fuzzer links this alone).
#include "patchwork/io/AtomicFile.h"
#include "patchwork/io/CadImport.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace io {

std::string lowercaseExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

bool isStepFile(const std::string& path) {
    const std::string ext = lowercaseExtension(path);
    return ext == ".step" || ext == ".stp";
}

bool isCadFile(const std::string& path) {
    const std::string ext = lowercaseExtension(path);
    return isStepFile(path) || ext == ".iges" || ext == ".igs";
}

} // namespace io
