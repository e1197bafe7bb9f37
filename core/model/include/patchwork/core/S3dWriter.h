#pragma once
// Writes a scene as s3d text that reads back to the same scene, bit for bit (%.17g numbers).
// Atomic saving to disk lives with the callers that have QSaveFile (ui, app).
#include "patchwork/core/Scene.h"

#include <string>

namespace core {

std::string writeS3d(const Scene& scene);

// Shortest-exact formatting is not needed: %.17g always reads back to the same double.
std::string formatExact(double value);

} // namespace core
