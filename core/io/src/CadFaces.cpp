// Open CASCADE faces as Patchwork patches (see CadFaces.h).
#include "CadFaces.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/SurfaceEdits.h"
#include "patchwork/core/Text.h"

#include "CadTrimLoops.h"

#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GeomConvert.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TopoDS.hxx>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace io::detail {
namespace {

struct Domain {
    double u0, u1, v0, v1;
};

// A face whose one loop runs along the domain's edges is the untrimmed surface: each curve on
// one edge line all along (sampled: a circle's control points lie on its bounding square's edges
// too, and a disc is not its square).
bool naturalBoundary(const core::TrimLoop& loop, const Domain& d) {
    const double eps = 1e-9 * std::max(d.u1 - d.u0, d.v1 - d.v0);
    for (const core::TrimCurve& c : loop.curves) {
        bool onU0 = true, onU1 = true, onV0 = true, onV1 = true;
        const auto [lo, hi] = c.domain();
        for (int s = 0; s <= 64; ++s) {
            const glm::dvec2 p = c.evaluate(lo + (hi - lo) * s / 64.0);
            onU0 = onU0 && std::abs(p.x - d.u0) < eps;
            onU1 = onU1 && std::abs(p.x - d.u1) < eps;
            onV0 = onV0 && std::abs(p.y - d.v0) < eps;
            onV1 = onV1 && std::abs(p.y - d.v1) < eps;
        }
        if (!onU0 && !onU1 && !onV0 && !onV1)
            return false;
    }
    return true;
}

core::BSplineSurface toSurface(const Handle(Geom_BSplineSurface)& surface) {
    core::SurfaceData d;
    const int nu = surface->NbUPoles(), nv = surface->NbVPoles();
    d.degree[0] = surface->UDegree();
    d.degree[1] = surface->VDegree();
    d.count[0] = nu;
    d.count[1] = nv;
    TColStd_Array1OfReal uk(1, nu + d.degree[0] + 1), vk(1, nv + d.degree[1] + 1);
    surface->UKnotSequence(uk);
    surface->VKnotSequence(vk);
    d.knots[0] = flatKnots(uk);
    d.knots[1] = flatKnots(vk);
    const bool rational = surface->IsURational() || surface->IsVRational();
    for (int j = 1; j <= nv; ++j)
        for (int i = 1; i <= nu; ++i) {
            const gp_Pnt p = surface->Pole(i, j);
            d.points.push_back({p.X(), p.Y(), p.Z()});
            if (rational)
                d.weights.push_back(surface->Weight(i, j));
        }
    return core::BSplineSurface(std::move(d));
}

// A reversed face: u mirrored, so the normal (Su x Sv) points out of the solid.
FacePatch mirroredInU(const core::BSplineSurface& surface, std::vector<core::TrimLoop> loops) {
    core::SurfaceData d = surface.data();
    const int nu = d.count[0], nv = d.count[1];
    std::vector<double> mirrored(d.knots[0].rbegin(), d.knots[0].rend());
    const double sum = d.knots[0].front() + d.knots[0].back();
    for (double& k : mirrored) // u -> first + last - u
        k = sum - k;
    d.knots[0] = mirrored;
    for (int j = 0; j < nv; ++j) {
        std::reverse(d.points.begin() + j * nu, d.points.begin() + (j + 1) * nu);
        if (!d.weights.empty())
            std::reverse(d.weights.begin() + j * nu, d.weights.begin() + (j + 1) * nu);
    }
    for (auto& loop : loops)
        for (auto& c : loop.curves)
            for (auto& p : c.points)
                p.x = sum - p.x;
    return {core::BSplineSurface(std::move(d)), std::move(loops), {}};
}

// Whether the surface's two edges across `inU` are one curve (a closed surface that is not
// flagged periodic repeats every domain width all the same: files place its trims a width away).
bool closedAcross(const Geom_BSplineSurface& surface, bool inU) {
    double u0, u1, v0, v1;
    surface.Bounds(u0, u1, v0, v1);
    Bnd_Box extent;
    for (int i = 1; i <= surface.NbUPoles(); ++i)
        for (int j = 1; j <= surface.NbVPoles(); ++j)
            extent.Add(surface.Pole(i, j));
    const double close = 1e-7 * std::sqrt(extent.SquareExtent());
    for (int k = 0; k <= 8; ++k) {
        const double t = k / 8.0;
        const gp_Pnt a = inU ? surface.Value(u0, v0 + t * (v1 - v0)) : surface.Value(u0 + t * (u1 - u0), v0);
        const gp_Pnt b = inU ? surface.Value(u1, v0 + t * (v1 - v0)) : surface.Value(u0 + t * (u1 - u0), v1);
        if (a.Distance(b) > close)
            return false;
    }
    return true;
}

// A periodic surface is cut out of its periodic form over the loops' range (at most a period):
// exact, and it keeps the parametrisation the pcurves are in. Open CASCADE's SetUNotPeriodic
// may not, and Segment moves a range starting a rounding error below the period's start by a
// whole period: the offset it moved by is returned, for the knots to be moved back.
struct PeriodicCut {
    bool acrossSeam = false;
    glm::dvec2 offset{0.0};
};

PeriodicCut cutPeriodic(Handle(Geom_BSplineSurface)& surface, const std::vector<core::TrimLoop>& loops) {
    if (!surface->IsUPeriodic() && !surface->IsVPeriodic())
        return {};
    double u0, u1, v0, v1;
    surface->Bounds(u0, u1, v0, v1);
    const Box box = boxOf(loops);
    auto window = [&](bool periodic, double lo, double hi, double a, double b, double period) {
        if (!periodic || loops.empty() || hi - lo > period * (1 + 1e-12) || !(lo < hi))
            return std::pair{a, b};
        return std::pair{lo, hi};
    };
    const auto [a, b] = window(surface->IsUPeriodic(), box.lo.x, box.hi.x, u0, u1,
                               surface->IsUPeriodic() ? surface->UPeriod() : 0);
    const auto [c, d] = window(surface->IsVPeriodic(), box.lo.y, box.hi.y, v0, v1,
                               surface->IsVPeriodic() ? surface->VPeriod() : 0);
    const double slack = 1e-9 * std::hypot(u1 - u0, v1 - v0);
    PeriodicCut cut;
    cut.acrossSeam = a < u0 - slack || b > u1 + slack || c < v0 - slack || d > v1 + slack;
    surface->Segment(a, b, c, d);
    if (surface->IsUPeriodic())
        surface->SetUNotPeriodic();
    if (surface->IsVPeriodic())
        surface->SetVNotPeriodic();
    double e0, e1, f0, f1;
    surface->Bounds(e0, e1, f0, f1);
    cut.offset = {e0 - a, f0 - c};
    return cut;
}

// The same surface with its parameters moved by `by` (knots translated: exact).
core::BSplineSurface translated(const core::BSplineSurface& surface, glm::dvec2 by) {
    core::SurfaceData d = surface.data();
    for (double& k : d.knots[0])
        k += by.x;
    for (double& k : d.knots[1])
        k += by.y;
    return core::BSplineSurface(std::move(d));
}

// The face on a B-spline surface. One already on a B-spline or Bezier surface is taken as it is:
// its pcurves are in that surface's parameters, and BRepBuilderAPI_NurbsConvert would spend
// milliseconds a face re-approximating them (95% of an assembly's conversion). Analytic and swept
// surfaces are converted, their pcurves mapped into the new parametrisation.
TopoDS_Face nurbsFace(const TopoDS_Face& face) {
    Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
    while (const auto trimmed = Handle(Geom_RectangularTrimmedSurface)::DownCast(surface))
        surface = trimmed->BasisSurface();
    if (surface->IsKind(STANDARD_TYPE(Geom_BSplineSurface)) ||
        surface->IsKind(STANDARD_TYPE(Geom_BezierSurface)))
        return face;
    BRepBuilderAPI_NurbsConvert convert(face, true);
    return TopoDS::Face(convert.Shape());
}

// How far past the domain's edges a file's trims may reach and be met by continuing the surface
// without more ado (pcurves overshoot by 1e-6 to 1e-4 of it in real files), and how far when the
// edges in space lie on the continued surface (a plane, or trims a width away on a surface whose
// pieces continue exactly). Past that a pcurve is broken: the mesh fallback is the honest answer.
constexpr double kContinuedReach = 0.05;
constexpr double kCheckedReach = 1.0;

} // namespace

FacePatch convertFace(const TopoDS_Face& original) {
    const TopoDS_Face face = nurbsFace(original);
    Handle(Geom_BSplineSurface) surface =
        GeomConvert::SurfaceToBSplineSurface(BRep_Tool::Surface(face)); // located
    surface = Handle(Geom_BSplineSurface)::DownCast(surface->Copy());
    double bu0, bu1, bv0, bv1;
    surface->Bounds(bu0, bu1, bv0, bv1);
    const double uPeriod = surface->IsUPeriodic() ? surface->UPeriod()
                           : closedAcross(*surface, true) ? bu1 - bu0 : 0;
    const double vPeriod = surface->IsVPeriodic() ? surface->VPeriod()
                           : closedAcross(*surface, false) ? bv1 - bv0 : 0;
    FacePatch out{core::BSplineSurface(), {}, {}};
    const double size = faceSize(face);
    std::vector<EdgeSample> edges;
    std::vector<core::TrimLoop> loops =
        loopsOf(face, size, *surface, bu0, uPeriod, bv0, vPeriod, out.healed, edges);
    const Box reach = boxOf(loops);
    const PeriodicCut cut = cutPeriodic(surface, loops);
    if (cut.acrossSeam)
        out.healed.push_back("its periodic surface cut at the trims' range, across the seam");

    core::BSplineSurface patch = toSurface(surface);
    if (cut.offset != glm::dvec2(0.0))
        patch = translated(patch, -cut.offset);
    // Plain names, not structured bindings: the lambda below captures them (clang 14 cannot).
    const double u0 = patch.domain(core::ParamDir::U).first, u1 = patch.domain(core::ParamDir::U).second;
    const double v0 = patch.domain(core::ParamDir::V).first, v1 = patch.domain(core::ParamDir::V).second;
    const double du = u1 - u0, dv = v1 - v0;
    const double rounding = 1e-9 * std::hypot(du, dv); // what core::trimLoopProblem lets pass
    if (!loops.empty() && (reach.lo.x < u0 - rounding || reach.hi.x > u1 + rounding ||
                           reach.lo.y < v0 - rounding || reach.hi.y > v1 + rounding)) {
        auto within = [&](double r) {
            return reach.lo.x >= u0 - r * du && reach.hi.x <= u1 + r * du &&
                   reach.lo.y >= v0 - r * dv && reach.hi.y <= v1 + r * dv;
        };
        if (!within(kContinuedReach) &&
            !(within(kCheckedReach) && fitsEdges(*surface, edges, cut.offset, size)))
            throw core::Error::badInput(core::cat(
                "its trims reach [", reach.lo.x, ", ", reach.hi.x, "] x [", reach.lo.y, ", ",
                reach.hi.y, "], far outside the surface's domain [", u0, ", ", u1, "] x [", v0,
                ", ", v1, "]"));
        // A hair past the samples, so the curve between them stays on the surface too.
        const double hair = 1e-7 * std::max(du, dv);
        const glm::dvec2 lo(std::min(u0, reach.lo.x - hair), std::min(v0, reach.lo.y - hair));
        const glm::dvec2 hi(std::max(u1, reach.hi.x + hair), std::max(v1, reach.hi.y + hair));
        patch = core::extendedDomain(
            patch, reach.lo.x < u0 - rounding ? lo.x : u0, reach.hi.x > u1 + rounding ? hi.x : u1,
            reach.lo.y < v0 - rounding ? lo.y : v0, reach.hi.y > v1 + rounding ? hi.y : v1);
        out.healed.push_back(core::cat(
            "its trims reach past the surface's domain by up to ",
            std::max({u0 - reach.lo.x, reach.hi.x - u1, 0.0}) / du * 100, "% in u and ",
            std::max({v0 - reach.lo.y, reach.hi.y - v1, 0.0}) / dv * 100,
            "% in v: the surface continued exactly to meet them"));
    }
    const auto [e0, e1] = patch.domain(core::ParamDir::U);
    const auto [f0, f1] = patch.domain(core::ParamDir::V);
    const Domain domain{e0, e1, f0, f1};
    if (loops.size() == 1 && naturalBoundary(loops[0], domain))
        loops.clear();
    if (face.Orientation() == TopAbs_REVERSED) {
        FacePatch mirrored = mirroredInU(patch, std::move(loops));
        mirrored.healed = std::move(out.healed);
        return mirrored;
    }
    out.surface = std::move(patch);
    out.trims = std::move(loops);
    return out;
}

} // namespace io::detail
