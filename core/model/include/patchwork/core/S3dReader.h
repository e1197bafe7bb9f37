#pragma once
// Reads s3d scenes (docs/s3d.md). Either the whole scene loads
// or a core::Error names the file, line and field; nothing is half loaded.
#include "patchwork/core/Error.h"
#include "patchwork/core/Scene.h"

#include <string>
#include <string_view>
#include <vector>

namespace core {

// Resource limits: inputs beyond these are reported, not allocated.
inline constexpr size_t kMaxLineLength = 1 << 20;
inline constexpr size_t kMaxFileSize = size_t{1} << 30;
inline constexpr size_t kMaxControlPoints = 1'000'000; // per patch
inline constexpr size_t kMaxMeshVertices = 50'000'000; // per M block

struct S3dReadResult {
    Scene scene;
    std::vector<std::string> warnings; // "FILE:LINE: ..." for skipped, unsupported blocks
};

S3dReadResult readS3d(std::string_view text, const std::string& fileName);

// A block name as the file keeps it: one line, control characters as spaces, no surrounding
// spaces. Reader and writer both apply it, so names round-trip.
std::string normalizedName(std::string_view name);
S3dReadResult readS3dFile(const std::string& path); // throws core::Error also when unreadable

} // namespace core
