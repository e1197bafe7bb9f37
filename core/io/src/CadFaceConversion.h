#pragma once
// Every face of a file converted on all cores (convertFace is read-only on the shapes it is
// given: faces share edges, and nothing here writes to them; the mesh fallback does, so it runs
// after, on one thread). Internal to io.
#include "CadFaces.h"

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace io::detail {

struct FaceOutcome {
    std::optional<FacePatch> patch; // with trims core accepts
    std::string why;                // why not, when not
};

// `progress` gets the fraction of faces done, from the calling thread only. Throws
// core::Error::cancelled() when `cancel` is set.
std::vector<FaceOutcome> convertFaces(const std::vector<TopoDS_Face>& faces,
                                      const std::function<void(double)>& progress,
                                      const std::atomic<bool>* cancel);

} // namespace io::detail
