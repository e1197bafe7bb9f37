// Open CASCADE faces as Patchwork patches (see CadFaces.h).
#include "CadFaces.h"

#include "patchwork/core/Error.h"

#include <BRep_Tool.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_TrimmedCurve.hxx>
#include <Geom2dConvert.hxx>
#include <Geom_BSplineSurface.hxx>
#include <GeomConvert.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Wire.hxx>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace io::detail {
namespace {

std::vector<double> flatKnots(const TColStd_Array1OfReal& sequence) {
    std::vector<double> knots;
    for (int i = sequence.Lower(); i <= sequence.Upper(); ++i)
        knots.push_back(sequence(i));
    return knots;
}

core::TrimCurve toTrimCurve(const Handle(Geom2d_BSplineCurve)& c) {
    core::TrimCurve t;
    t.degree = c->Degree();
    TColStd_Array1OfReal knots(1, c->NbPoles() + c->Degree() + 1);
    c->KnotSequence(knots);
    t.knots = flatKnots(knots);
    for (int i = 1; i <= c->NbPoles(); ++i) {
        const gp_Pnt2d p = c->Pole(i);
        t.points.push_back({p.X(), p.Y()});
        if (c->IsRational())
            t.weights.push_back(c->Weight(i));
    }
    return t;
}

void reverse(core::TrimCurve& c) {
    const auto [a, b] = std::pair{c.knots.front(), c.knots.back()};
    std::reverse(c.points.begin(), c.points.end());
    std::reverse(c.weights.begin(), c.weights.end());
    std::reverse(c.knots.begin(), c.knots.end());
    for (double& k : c.knots)
        k = a + b - k;
}

// Chains the loop's curves head to tail (Open CASCADE's edge orientations are honoured where
// they agree; where not, the curve that fits is taken) and closes the joints exactly: the gaps
// are within the edges' tolerances, the s3d rule is 1e-9 of the domain.
void chain(std::vector<core::TrimCurve>& curves) {
    if (curves.size() < 2)
        return;
    auto gap = [](glm::dvec2 a, glm::dvec2 b) { return glm::length(a - b); };
    {
        core::TrimCurve& first = curves[0];
        const core::TrimCurve& second = curves[1];
        const double keep = std::min(gap(first.points.back(), second.points.front()),
                                     gap(first.points.back(), second.points.back()));
        const double flip = std::min(gap(first.points.front(), second.points.front()),
                                     gap(first.points.front(), second.points.back()));
        if (flip < keep)
            reverse(first);
    }
    for (size_t k = 1; k < curves.size(); ++k) {
        const glm::dvec2 end = curves[k - 1].points.back();
        if (gap(curves[k].points.back(), end) < gap(curves[k].points.front(), end))
            reverse(curves[k]);
        curves[k].points.front() = end;
    }
    curves.back().points.back() = curves.front().points.front();
}

struct Domain {
    double u0, u1, v0, v1;
};

// A face whose one loop runs along the domain's edges is the untrimmed surface.
bool naturalBoundary(const core::TrimLoop& loop, const Domain& d) {
    const double eps = 1e-9 * std::max(d.u1 - d.u0, d.v1 - d.v0);
    for (const core::TrimCurve& c : loop.curves)
        for (const glm::dvec2& p : c.points) {
            const bool onU = std::abs(p.x - d.u0) < eps || std::abs(p.x - d.u1) < eps;
            const bool onV = std::abs(p.y - d.v0) < eps || std::abs(p.y - d.v1) < eps;
            if (!onU && !onV)
                return false;
        }
    return true;
}

} // namespace

FacePatch convertFace(const TopoDS_Face& original) {
    BRepBuilderAPI_NurbsConvert convert(original, true);
    const TopoDS_Face face = TopoDS::Face(convert.Shape());
    Handle(Geom_BSplineSurface) surface =
        GeomConvert::SurfaceToBSplineSurface(BRep_Tool::Surface(face)); // located
    surface = Handle(Geom_BSplineSurface)::DownCast(surface->Copy());
    const double uPeriod = surface->IsUPeriodic() ? surface->UPeriod() : 0;
    const double vPeriod = surface->IsVPeriodic() ? surface->VPeriod() : 0;
    if (surface->IsUPeriodic())
        surface->SetUNotPeriodic();
    if (surface->IsVPeriodic())
        surface->SetVNotPeriodic();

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
    Domain domain{d.knots[0][size_t(d.degree[0])], d.knots[0][size_t(nu)],
                  d.knots[1][size_t(d.degree[1])], d.knots[1][size_t(nv)]};

    std::vector<core::TrimLoop> loops;
    const TopoDS_Wire outer = BRepTools::OuterWire(face);
    for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next()) {
        const TopoDS_Wire wire = TopoDS::Wire(w.Current());
        core::TrimLoop loop;
        loop.kind = wire.IsSame(outer) ? core::TrimLoop::Kind::Outer : core::TrimLoop::Kind::Hole;
        for (BRepTools_WireExplorer e(wire, face); e.More(); e.Next()) {
            const TopoDS_Edge& edge = e.Current();
            double first = 0, last = 0;
            const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, face, first, last);
            if (pcurve.IsNull())
                throw core::Error::badInput("an edge has no curve on the face's surface");
            Handle(Geom2d_BSplineCurve) b =
                Geom2dConvert::CurveToBSplineCurve(new Geom2d_TrimmedCurve(pcurve, first, last));
            if (b->IsPeriodic())
                b->SetNotPeriodic();
            core::TrimCurve curve = toTrimCurve(b);
            if (edge.Orientation() == TopAbs_REVERSED)
                reverse(curve);
            loop.curves.push_back(std::move(curve));
        }
        if (loop.curves.empty())
            continue;
        chain(loop.curves);
        // A periodic surface's curves may lie a period away from its domain.
        glm::dvec2 lo(1e300), hi(-1e300);
        for (const auto& c : loop.curves)
            for (const auto& p : c.points) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
        glm::dvec2 shift(0.0);
        if (uPeriod > 0)
            shift.x = -uPeriod * std::floor((0.5 * (lo.x + hi.x) - domain.u0) / uPeriod);
        if (vPeriod > 0)
            shift.y = -vPeriod * std::floor((0.5 * (lo.y + hi.y) - domain.v0) / vPeriod);
        // Within the edges' tolerances outside the domain: onto its edge.
        const double slack = 1e-6 * std::max(domain.u1 - domain.u0, domain.v1 - domain.v0);
        for (auto& c : loop.curves)
            for (auto& p : c.points) {
                p += shift;
                if (p.x < domain.u0 && p.x > domain.u0 - slack)
                    p.x = domain.u0;
                if (p.x > domain.u1 && p.x < domain.u1 + slack)
                    p.x = domain.u1;
                if (p.y < domain.v0 && p.y > domain.v0 - slack)
                    p.y = domain.v0;
                if (p.y > domain.v1 && p.y < domain.v1 + slack)
                    p.y = domain.v1;
            }
        loops.push_back(std::move(loop));
    }
    if (loops.size() == 1 && naturalBoundary(loops[0], domain))
        loops.clear();

    // Reversed faces: mirror u, so the normal (Su x Sv) points out of the solid.
    if (face.Orientation() == TopAbs_REVERSED) {
        std::vector<double> mirrored(d.knots[0].rbegin(), d.knots[0].rend());
        for (double& k : mirrored) // u -> first + last - u
            k = d.knots[0].front() + d.knots[0].back() - k;
        d.knots[0] = mirrored;
        for (int j = 0; j < nv; ++j) {
            std::reverse(d.points.begin() + j * nu, d.points.begin() + (j + 1) * nu);
            if (rational)
                std::reverse(d.weights.begin() + j * nu, d.weights.begin() + (j + 1) * nu);
        }
        const double sum = d.knots[0].front() + d.knots[0].back();
        for (auto& loop : loops)
            for (auto& c : loop.curves)
                for (auto& p : c.points)
                    p.x = sum - p.x;
    }
    return {core::BSplineSurface(std::move(d)), std::move(loops)};
}


} // namespace io::detail
