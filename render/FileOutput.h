#pragma once
// Writing files so that a failure (or a kill) never leaves a half-written file in place of a
// good one; shared by the scene, report, recovery and command-line writers.
#include <string>
#include <string_view>

namespace render {

// Writes `data` to `path` atomically (QSaveFile). Returns "" on success, otherwise the reason,
// naming the path.
std::string writeFileAtomically(const std::string& path, std::string_view data);

// The path's extension in lower case, with its dot (".png"), or "".
std::string lowercaseExtension(const std::string& path);

} // namespace render
