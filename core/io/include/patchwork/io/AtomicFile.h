#pragma once
// Writing files so that a failure (or a kill) never leaves a half-written file in place of a
// good one: the one way every Patchwork writer (scenes, recovery, reports, images, meshes)
// puts a file on disk. Failures throw core::Error (kind Io) naming the path.
#include <functional>
#include <string>
#include <string_view>

namespace io {

// Writes `data` to `path` atomically (QSaveFile).
void writeFileAtomically(const std::string& path, std::string_view data);

// For libraries that write by file name (OpenImageIO, OpenMesh): `write` is given a unique
// temporary name beside `path`, with the same extension, and throws core::Error or returns
// false (with `problem` set) when it fails. On success the temporary replaces `path` in one
// rename; on failure it is removed, so nothing is left either way.
using WriteToPath = std::function<bool(const std::string& temporary, std::string& problem)>;
void writeThroughTemporary(const std::string& path, const WriteToPath& write);

// The path's extension in lower case, with its dot (".png"), or "".
std::string lowercaseExtension(const std::string& path);

} // namespace io
