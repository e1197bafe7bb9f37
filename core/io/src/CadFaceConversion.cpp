// Faces converted in parallel (see CadFaceConversion.h).
#include "CadFaceConversion.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Text.h"
#include "patchwork/core/Trim.h"

#include <BRep_Tool.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <algorithm>
#include <exception>
#include <thread>

namespace io::detail {
namespace {

FaceOutcome convertOne(const TopoDS_Face& face) {
    FaceOutcome outcome;
    try {
        FacePatch patch = convertFace(face);
        for (TopExp_Explorer e(face, TopAbs_EDGE); e.More(); e.Next())
            patch.edgeTolerance = std::max(patch.edgeTolerance, BRep_Tool::Tolerance(TopoDS::Edge(e.Current())));
        const auto [u0, u1] = patch.surface.domain(core::ParamDir::U);
        const auto [v0, v1] = patch.surface.domain(core::ParamDir::V);
        if (const auto problem = core::trimLoopsProblem(patch.trims, u0, u1, v0, v1))
            outcome.why = core::cat("trim loop ", problem->loop + 1,
                                    problem->curve ? core::cat(", curve ", *problem->curve + 1) : "",
                                    ": ", problem->message);
        else
            outcome.patch = std::move(patch);
    } catch (const core::Error& e) {
        outcome.why = e.message();
    } catch (const Standard_Failure& failure) {
        outcome.why = core::cat("Open CASCADE: ", failure.GetMessageString());
    } catch (const std::exception& e) {
        outcome.why = e.what();
    }
    return outcome;
}

} // namespace

std::vector<FaceOutcome> convertFaces(const std::vector<TopoDS_Face>& faces,
                                      const std::function<void(double)>& progress,
                                      const std::atomic<bool>* cancel) {
    std::vector<FaceOutcome> outcomes(faces.size());
    std::atomic<size_t> next{0}, done{0};
    auto stopped = [&] { return cancel && cancel->load(); };
    auto work = [&](bool reports) {
        for (size_t i = next++; i < faces.size() && !stopped(); i = next++) {
            outcomes[i] = convertOne(faces[i]);
            const size_t count = ++done;
            if (reports && progress)
                progress(double(count) / double(faces.size()));
        }
    };
    const size_t threads =
        std::clamp<size_t>(std::thread::hardware_concurrency(), 1, std::max<size_t>(1, faces.size() / 8));
    std::vector<std::jthread> helpers;
    for (size_t k = 1; k < threads; ++k)
        helpers.emplace_back(work, false);
    work(true); // this thread works too, and alone reports
    helpers.clear(); // joined
    if (stopped())
        throw core::Error::cancelled();
    return outcomes;
}

} // namespace io::detail
