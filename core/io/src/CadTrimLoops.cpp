// Trim loops from a face's wires (see CadTrimLoops.h).
#include "CadTrimLoops.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/Text.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepBndLib.hxx>
#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Geom2dConvert.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_TrimmedCurve.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Wire.hxx>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace io::detail {

std::vector<double> flatKnots(const TColStd_Array1OfReal& sequence) {
    std::vector<double> knots;
    for (int i = sequence.Lower(); i <= sequence.Upper(); ++i)
        knots.push_back(sequence(i));
    return knots;
}


namespace {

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


} // namespace

bool fitsEdges(const Geom_BSplineSurface& surface, const std::vector<EdgeSample>& samples,
               glm::dvec2 by, double size) {
    for (const EdgeSample& e : samples) {
        const glm::dvec2 uv = e.uv + by; // outside the domain: the boundary spans continued
        if (surface.Value(uv.x, uv.y).Distance(e.point) > std::max(10 * e.tolerance, 1e-7 * size))
            return false;
    }
    return true;
}

Box boxOf(const std::vector<core::TrimLoop>& loops) {
    Box box;
    for (const auto& loop : loops)
        for (const auto& c : loop.curves) {
            const auto [lo, hi] = c.domain();
            for (size_t k = size_t(c.degree); k + 1 < c.knots.size(); ++k) {
                const double a = std::max(lo, c.knots[k]), b = std::min(hi, c.knots[k + 1]);
                for (int s = 0; a < b && s <= 32; ++s) {
                    const glm::dvec2 p = c.evaluate(a + (b - a) * s / 32.0);
                    box.lo = glm::min(box.lo, p);
                    box.hi = glm::max(box.hi, p);
                }
            }
        }
    return box;
}


namespace {

bool inside(const Box& box, glm::dvec2 by, double u0, double u1, double v0, double v1) {
    const double slack = 1e-9 * std::hypot(u1 - u0, v1 - v0);
    return box.lo.x + by.x >= u0 - slack && box.hi.x + by.x <= u1 + slack &&
           box.lo.y + by.y >= v0 - slack && box.hi.y + by.y <= v1 + slack;
}

// Where a loop's pcurves sit outside the domain (seen in files of several writers: trims one
// domain width away from a surface that is not closed), the shift that puts them where their
// edges are on the surface: from the first edge's point projected onto the surface, kept only
// when it puts every edge of the loop in place and the loop inside the domain.
std::optional<glm::dvec2> realigned(const Geom_BSplineSurface& surface,
                                    const std::vector<EdgeSample>& samples, const Box& box,
                                    glm::dvec2 shift, double size) {
    double u0, u1, v0, v1;
    surface.Bounds(u0, u1, v0, v1);
    if (samples.empty() || inside(box, shift, u0, u1, v0, v1))
        return std::nullopt;
    GeomAPI_ProjectPointOnSurf projection(samples.front().point, new Geom_BSplineSurface(surface));
    if (!projection.IsDone() || projection.NbPoints() == 0)
        return std::nullopt;
    double u, v;
    projection.LowerDistanceParameters(u, v);
    const glm::dvec2 moved = glm::dvec2(u, v) - samples.front().uv;
    if (glm::length(moved - shift) < 1e-9 * std::hypot(u1 - u0, v1 - v0) ||
        !fitsEdges(surface, samples, moved, size) || !inside(box, moved, u0, u1, v0, v1))
        return std::nullopt;
    return moved;
}

} // namespace

double faceSize(const TopoDS_Face& face) {
    Bnd_Box extent;
    BRepBndLib::Add(face, extent);
    return extent.IsVoid() ? 1.0 : std::sqrt(extent.SquareExtent());
}

std::vector<core::TrimLoop> loopsOf(const TopoDS_Face& face, double size,
                                    const Geom_BSplineSurface& surface,
                                    double uStart, double uPeriod, double vStart, double vPeriod,
                                    std::vector<std::string>& healed,
                                    std::vector<EdgeSample>& placed) {
    std::vector<core::TrimLoop> loops;
    const TopoDS_Wire outer = BRepTools::OuterWire(face);
    for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next()) {
        const TopoDS_Wire wire = TopoDS::Wire(w.Current());
        core::TrimLoop loop;
        loop.kind = wire.IsSame(outer) ? core::TrimLoop::Kind::Outer : core::TrimLoop::Kind::Hole;
        std::vector<EdgeSample> samples;
        for (BRepTools_WireExplorer e(wire, face); e.More(); e.Next()) {
            const TopoDS_Edge& edge = e.Current();
            double first = 0, last = 0;
            const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, face, first, last);
            if (pcurve.IsNull())
                throw core::Error::badInput("an edge has no curve on the face's surface");
            if (!BRep_Tool::Degenerated(edge) && BRep_Tool::SameParameter(edge)) {
                const BRepAdaptor_Curve inSpace(edge);
                for (double at : {0.5, 0.25, 0.75}) {
                    const double t = first + at * (last - first);
                    const gp_Pnt2d uv = pcurve->Value(t);
                    samples.push_back({{uv.X(), uv.Y()}, inSpace.Value(t), BRep_Tool::Tolerance(edge)});
                }
            }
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
        const Box box = boxOf({loop});
        glm::dvec2 shift(0.0);
        if (uPeriod > 0)
            shift.x = -uPeriod * std::floor((0.5 * (box.lo.x + box.hi.x) - uStart) / uPeriod);
        if (vPeriod > 0)
            shift.y = -vPeriod * std::floor((0.5 * (box.lo.y + box.hi.y) - vStart) / vPeriod);
        if (const auto moved = realigned(surface, samples, box, shift, size)) {
            shift = *moved;
            healed.push_back(core::cat("trim loop ", loops.size() + 1, " moved by (", shift.x, ", ",
                                       shift.y, ") to where its edges are on the surface"));
        } else if (shift != glm::dvec2(0.0)) {
            healed.push_back(core::cat("trim loop ", loops.size() + 1, " moved by (", shift.x, ", ",
                                       shift.y, "), whole periods, into the surface's domain"));
        }
        for (auto& c : loop.curves)
            for (auto& p : c.points)
                p += shift;
        for (EdgeSample e : samples) {
            e.uv += shift;
            placed.push_back(e);
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

} // namespace io::detail
