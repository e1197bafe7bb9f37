#include "patchwork/modeling/SurfaceTools.h"
#include "patchwork/modeling/PatchOperations.h"

#include "patchwork/core/KnotVector.h"
#include "patchwork/core/SurfaceEdits.h"
#include "patchwork/core/Text.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace modeling {

namespace {

// A degree-1 direction between two rows (or columns) of points.
core::BSplineSurface blend(const core::NurbsCurve& first, const core::NurbsCurve& second,
                           core::ParamDir along) {
    core::SurfaceData d;
    const int a = core::index(along), across = 1 - a;
    const size_t n = first.points().size();
    d.degree[a] = first.degree();
    d.degree[across] = 1;
    d.count[a] = int(n);
    d.count[across] = 2;
    d.knots[a] = first.knots();
    d.knots[across] = {0, 0, 1, 1};
    d.points.resize(2 * n);
    for (size_t i = 0; i < n; ++i)
        for (size_t side = 0; side < 2; ++side) {
            const glm::dvec3 p = (side ? second : first).points()[i];
            d.points[along == core::ParamDir::U ? i + side * n : side + i * 2] = p;
        }
    return core::BSplineSurface(std::move(d));
}

} // namespace

core::BSplineSurface coons(const core::NurbsCurve& bottom, const core::NurbsCurve& top,
                           const core::NurbsCurve& left, const core::NurbsCurve& right) {
    for (const core::NurbsCurve* c : {&bottom, &top, &left, &right})
        if (c->isRational())
            throw core::Error::refused("Coons patches take polynomial boundary curves; a rational "
                                       "boundary is not reproduced exactly by this blend");
    const std::vector<core::NurbsCurve> u = makeCompatible({bottom, top});
    const std::vector<core::NurbsCurve> v = makeCompatible({left, right});
    const glm::dvec3 p00 = u[0].evaluate(0), p10 = u[0].evaluate(1);
    const glm::dvec3 p01 = u[1].evaluate(0), p11 = u[1].evaluate(1);
    double size = 0;
    for (const auto* set : {&u, &v})
        for (const core::NurbsCurve& c : *set)
            for (const glm::dvec3& p : c.points())
                size = std::max(size, glm::length(p - p00));
    const double tolerance = 1e-9 * std::max(size, 1.0);
    const std::pair<glm::dvec3, glm::dvec3> corners[] = {
        {p00, v[0].evaluate(0)}, {p10, v[1].evaluate(0)}, {p01, v[0].evaluate(1)}, {p11, v[1].evaluate(1)}};
    const char* names[] = {"bottom-left", "bottom-right", "top-left", "top-right"};
    for (int i = 0; i < 4; ++i)
        if (glm::length(corners[i].first - corners[i].second) > tolerance)
            throw core::Error::refused(core::cat("the boundary curves do not meet at the ", names[i],
                                                 " corner (gap ",
                                                 glm::length(corners[i].first - corners[i].second), ")"));
    const int du = u[0].degree(), dv = v[0].degree();
    const std::vector<double>& uk = u[0].knots();
    const std::vector<double>& vk = v[0].knots();
    const core::BSplineSurface alongU =
        modeling::conformed(blend(u[0], u[1], core::ParamDir::U), core::ParamDir::V, dv, vk);
    const core::BSplineSurface alongV =
        modeling::conformed(blend(v[0], v[1], core::ParamDir::V), core::ParamDir::U, du, uk);
    core::SurfaceData b;
    b.degree[0] = b.degree[1] = 1;
    b.count[0] = b.count[1] = 2;
    b.knots[0] = b.knots[1] = {0, 0, 1, 1};
    b.points = {p00, p10, p01, p11};
    const core::BSplineSurface bilinear = modeling::conformed(
        modeling::conformed(core::BSplineSurface(std::move(b)), core::ParamDir::U, du, uk), core::ParamDir::V, dv, vk);
    core::SurfaceData d = alongU.data();
    for (const core::BSplineSurface* s : {&alongV, &bilinear})
        if (s->knots(core::ParamDir::U) != d.knots[0] || s->knots(core::ParamDir::V) != d.knots[1])
            throw core::Error::refused("the Coons blend's parts did not come out compatible");
    for (size_t i = 0; i < d.points.size(); ++i)
        d.points[i] += alongV.points()[i] - bilinear.points()[i];
    return core::BSplineSurface(std::move(d));
}

} // namespace modeling
