// The OBJ writer (see ObjFile.h): each patch's trim curves as curv2 blocks first (they must
// exist before the surf that trims with them), then its control vertices and the surf block.
#include "patchwork/io/ObjFile.h"

#include "patchwork/core/Text.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace io {
namespace {

class Writer {
public:
    std::string text;

    void line(const char* format, ...) __attribute__((format(printf, 2, 3))) {
        char buffer[512];
        va_list args;
        va_start(args, format);
        const int n = std::vsnprintf(buffer, sizeof buffer, format, args);
        va_end(args);
        text.append(buffer, size_t(std::min(n, int(sizeof buffer) - 1)));
        text += '\n';
    }
    void numbers(const char* keyword, const std::vector<double>& values) {
        text += keyword;
        for (double v : values) {
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, " %.17g", v);
            text += buffer;
        }
        text += '\n';
    }
    void name(const std::string& n) {
        if (!n.empty())
            text += "o " + n + "\n";
    }

    size_t vertices = 0, parameterVertices = 0, curves = 0;
};

void writePatch(Writer& w, const core::PatchObject& patch) {
    // Trim curves: curv2 blocks, referenced below by their number in the file.
    std::vector<std::vector<size_t>> loopCurves;
    for (const core::TrimLoop& loop : patch.trims) {
        loopCurves.emplace_back();
        for (const core::TrimCurve& c : loop.curves) {
            const size_t first = w.parameterVertices + 1;
            for (size_t i = 0; i < c.points.size(); ++i) {
                if (c.weights.empty())
                    w.line("vp %.17g %.17g", c.points[i].x, c.points[i].y);
                else
                    w.line("vp %.17g %.17g %.17g", c.points[i].x, c.points[i].y, c.weights[i]);
            }
            w.parameterVertices += c.points.size();
            w.line("cstype %sbspline", c.weights.empty() ? "" : "rat ");
            w.line("deg %d", c.degree);
            std::string refs = "curv2";
            for (size_t i = 0; i < c.points.size(); ++i)
                refs += core::cat(" ", first + i);
            w.text += refs + "\n";
            w.numbers("parm u", c.knots);
            w.line("end");
            loopCurves.back().push_back(++w.curves);
        }
    }
    w.name(patch.name);
    const core::BSplineSurface& s = patch.surface;
    const size_t first = w.vertices + 1;
    for (size_t i = 0; i < s.points().size(); ++i) {
        const glm::dvec3& p = s.points()[i];
        if (s.isRational())
            w.line("v %.17g %.17g %.17g %.17g", p.x, p.y, p.z, s.weights()[i]);
        else
            w.line("v %.17g %.17g %.17g", p.x, p.y, p.z);
    }
    w.vertices += s.points().size();
    w.line("cstype %sbspline", s.isRational() ? "rat " : "");
    w.line("deg %d %d", s.degree(core::ParamDir::U), s.degree(core::ParamDir::V));
    const auto [u0, u1] = s.domain(core::ParamDir::U);
    const auto [v0, v1] = s.domain(core::ParamDir::V);
    std::string refs;
    for (size_t i = 0; i < s.points().size(); ++i)
        refs += core::cat(" ", first + i);
    char range[128];
    std::snprintf(range, sizeof range, "surf %.17g %.17g %.17g %.17g", u0, u1, v0, v1);
    w.text += range + refs + "\n";
    w.numbers("parm u", s.knots(core::ParamDir::U));
    w.numbers("parm v", s.knots(core::ParamDir::V));
    for (size_t l = 0; l < patch.trims.size(); ++l) {
        std::string loop = patch.trims[l].kind == core::TrimLoop::Kind::Outer ? "trim" : "hole";
        for (size_t c = 0; c < patch.trims[l].curves.size(); ++c) {
            const auto [t0, t1] = patch.trims[l].curves[c].domain();
            char range[80];
            std::snprintf(range, sizeof range, " %.17g %.17g", t0, t1);
            loop += core::cat(range, " ", loopCurves[l][c]);
        }
        w.text += loop + "\n";
    }
    w.line("end");
}

void writeCurve(Writer& w, const core::CurveObject& object) {
    const core::NurbsCurve& c = object.curve;
    w.name(object.name);
    const size_t first = w.vertices + 1;
    for (size_t i = 0; i < c.points().size(); ++i) {
        const glm::dvec3& p = c.points()[i];
        if (c.isRational())
            w.line("v %.17g %.17g %.17g %.17g", p.x, p.y, p.z, c.weight(i));
        else
            w.line("v %.17g %.17g %.17g", p.x, p.y, p.z);
    }
    w.vertices += c.points().size();
    w.line("cstype %sbspline", c.isRational() ? "rat " : "");
    w.line("deg %d", c.degree());
    char range[80];
    std::snprintf(range, sizeof range, "curv %.17g %.17g", c.domain().first, c.domain().second);
    std::string refs = range;
    for (size_t i = 0; i < c.points().size(); ++i)
        refs += core::cat(" ", first + i);
    w.text += refs + "\n";
    w.numbers("parm u", c.knots());
    w.line("end");
}

void writeMesh(Writer& w, const core::MeshObject& object) {
    const core::Mesh& m = object.mesh;
    w.name(object.name);
    const size_t first = w.vertices + 1;
    for (const glm::dvec3& p : m.positions)
        w.line("v %.17g %.17g %.17g", p.x, p.y, p.z);
    w.vertices += m.positions.size();
    if (m.kind == core::Mesh::Kind::Polyline) {
        std::string l = "l";
        for (size_t i = 0; i < m.positions.size(); ++i)
            l += core::cat(" ", first + i);
        w.text += l + "\n";
        return;
    }
    size_t at = 0;
    for (uint32_t size : m.faceSizes) {
        std::string f = "f";
        for (uint32_t k = 0; k < size; ++k)
            f += core::cat(" ", first + m.faceIndices[at + k]);
        at += size;
        w.text += f + "\n";
    }
}

} // namespace

std::string writeObj(const core::Scene& scene, std::vector<std::string>* warnings) {
    Writer w;
    w.text = "# Patchwork: Wavefront OBJ with free-form surfaces (B-spline patches, trim loops)\n";
    for (const core::PatchObject& p : scene.patches)
        writePatch(w, p);
    for (const core::MeshObject& m : scene.meshes)
        writeMesh(w, m);
    for (const core::CurveObject& c : scene.curves)
        writeCurve(w, c);
    if (warnings) {
        if (scene.camera || !scene.lights.empty())
            warnings->push_back("OBJ carries no camera or lights: they stay in s3d");
        const auto custom = [](const auto& objects) {
            return std::any_of(objects.begin(), objects.end(),
                               [](const auto& o) { return !(o.material == core::Material{}); });
        };
        if (custom(scene.patches) || custom(scene.meshes))
            warnings->push_back("OBJ carries no materials here: they stay in s3d");
    }
    return w.text;
}

} // namespace io
