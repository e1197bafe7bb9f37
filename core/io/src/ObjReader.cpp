// The OBJ reader (see ObjFile.h): statements first (comments and '\' continuations resolved),
// then one pass that keeps the free-form state (cstype, deg, name) and builds each curv2 and
// surf at its `end`.
#include "patchwork/io/ObjFile.h"

#include "ObjStatements.h"

#include "patchwork/core/Error.h"
#include "patchwork/core/SurfaceEdits.h"
#include "patchwork/core/Text.h"
#include "patchwork/core/Trim.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace io {
namespace {

enum class Basis { None, Bezier, BSpline, Other };

struct FreeFormType {
    Basis basis = Basis::None;
    std::string name; // as written, for messages
    bool rational = false;
    int degree[2] = {0, 0};
};

struct Element { // a curv2 or surf being read, up to its `end`
    enum class Kind { Curve2, Surface, Curve } kind;
    Statement header;
    FreeFormType type;
    std::vector<size_t> refs;
    double range[4] = {0, 0, 0, 0};
    std::optional<Statement> parm[2];
    std::vector<Statement> loops; // trim and hole statements
};

class Reader {
public:
    explicit Reader(std::string file) : m_file(std::move(file)) {}

    ObjReadResult read(const std::string& text) {
        for (const Statement& s : statementsOf(text))
            statement(s);
        if (m_open)
            fail(m_open->header.line, core::cat("the ", m_open->header.words[0],
                                                " block has no 'end'"));
        flushMesh();
        return std::move(m_result);
    }

private:
    [[noreturn]] void fail(int line, const std::string& message) const {
        throw core::Error::badInput(message, m_file, line);
    }
    void warn(int line, const std::string& message) {
        m_result.warnings.push_back(core::cat(m_file, ":", line, ": ", message));
    }

    double number(const Statement& s, size_t i) const { return objNumber(s, i, m_file); }
    size_t index(const Statement& s, const std::string& word, size_t count, const char* what) const {
        return objIndex(s, word, count, what, m_file);
    }

    void statement(const Statement& s) {
        const std::string& kw = s.words[0];
        if (m_open) {
            body(s);
            return;
        }
        if (kw == "v") {
            m_vertices.push_back({number(s, 1), number(s, 2), number(s, 3)});
            m_weights.push_back(s.words.size() > 4 ? number(s, 4) : 1.0);
        } else if (kw == "vp") {
            m_parameterVertices.push_back({number(s, 1), s.words.size() > 2 ? number(s, 2) : 0.0,
                                           s.words.size() > 3 ? number(s, 3) : 1.0});
        } else if (kw == "cstype") {
            cstype(s);
        } else if (kw == "deg") {
            // Checked as a number first: a double past int's range cast to int is undefined
            // (the OBJ fuzzer's first find, "deg 1e300").
            auto degree = [&](size_t word) {
                const double d = number(s, word);
                if (!(d >= 1 && d <= core::kMaxDegree) || d != std::floor(d))
                    fail(s.line, core::cat("degree must be 1..", core::kMaxDegree));
                return int(d);
            };
            m_type.degree[0] = degree(1);
            m_type.degree[1] = s.words.size() > 2 ? degree(2) : 0;
        } else if (kw == "curv2" || kw == "surf" || kw == "curv") {
            open(s);
        } else if (kw == "f" || kw == "l") {
            polygon(s);
        } else if (kw == "o" || kw == "g") {
            flushMesh();
            m_name.clear();
            for (size_t i = 1; i < s.words.size(); ++i)
                m_name += (i > 1 ? " " : "") + s.words[i];
        } else if (kw == "end" || kw == "parm" || kw == "trim" || kw == "hole" || kw == "scrv" ||
                   kw == "sp") {
            fail(s.line, core::cat("'", kw, "' outside a curv2 or surf block"));
        } else if (!kIgnored.count(kw) && m_warned.insert(kw).second) {
            warn(s.line, core::cat("'", kw, "' statements are not read (left out)"));
        }
    }

    void cstype(const Statement& s) {
        FreeFormType t;
        t.degree[0] = m_type.degree[0];
        t.degree[1] = m_type.degree[1];
        size_t i = 1;
        if (i < s.words.size() && s.words[i] == "rat") {
            t.rational = true;
            ++i;
        }
        if (i >= s.words.size())
            fail(s.line, "cstype needs a type (bezier, bspline)");
        t.name = s.words[i];
        t.basis = t.name == "bezier"    ? Basis::Bezier
                  : t.name == "bspline" ? Basis::BSpline
                  : (t.name == "taylor" || t.name == "bmatrix" || t.name == "cardinal")
                      ? Basis::Other
                      : Basis::None;
        if (t.basis == Basis::None)
            fail(s.line, core::cat("unknown cstype '", t.name, "'"));
        m_type = t;
    }

    void open(const Statement& s) {
        const std::string& kw = s.words[0];
        Element e{kw == "curv2" ? Element::Kind::Curve2
                  : kw == "surf" ? Element::Kind::Surface
                                 : Element::Kind::Curve,
                  s, m_type, {}, {}, {}, {}};
        if (m_type.basis == Basis::None)
            fail(s.line, core::cat(kw, " before any cstype"));
        if (m_type.basis == Basis::Other)
            fail(s.line, core::cat("cstype ", m_type.name,
                                   " is not supported (bezier and bspline are)"));
        if (m_type.degree[0] < 1 || (e.kind == Element::Kind::Surface && m_type.degree[1] < 1))
            fail(s.line, core::cat(kw, " needs 'deg' first", e.kind == Element::Kind::Surface
                                                                 ? " (deg degu degv)" : ""));
        size_t first = 1; // curv2: control points only; curv: a range first; surf: two ranges
        const int ranges = e.kind == Element::Kind::Surface ? 4 : e.kind == Element::Kind::Curve ? 2 : 0;
        for (int i = 0; i < ranges; ++i)
            e.range[i] = number(s, size_t(1 + i));
        first += size_t(ranges);
        for (size_t i = first; i < s.words.size(); ++i)
            e.refs.push_back(e.kind != Element::Kind::Curve2
                                 ? index(s, s.words[i], m_vertices.size(), "v")
                                 : index(s, s.words[i], m_parameterVertices.size(), "vp"));
        if (e.refs.size() < 2)
            fail(s.line, core::cat(kw, " needs at least two control points"));
        m_open = e;
    }

    void body(const Statement& s) {
        const std::string& kw = s.words[0];
        Element& e = *m_open;
        if (kw == "end") {
            Element done = std::move(e);
            m_open.reset();
            if (done.kind == Element::Kind::Curve2)
                m_curves.push_back({done.header.line, curve(done)});
            else if (done.kind == Element::Kind::Surface)
                surface(done);
            else
                spaceCurve(done);
            return;
        }
        if (kw == "parm") {
            const int dir = s.words.size() > 1 && s.words[1] == "u" ? 0
                            : s.words.size() > 1 && s.words[1] == "v" ? 1 : -1;
            if (dir < 0 || (dir == 1 && e.kind != Element::Kind::Surface))
                fail(s.line, e.kind != Element::Kind::Surface ? "a curve takes 'parm u'"
                                                              : "parm takes u or v");
            e.parm[dir] = s;
        } else if (kw == "trim" || kw == "hole") {
            if (e.kind != Element::Kind::Surface)
                fail(s.line, core::cat("'", kw, "' belongs in a surf block"));
            e.loops.push_back(s);
        } else if (kw == "scrv" || kw == "sp") {
            if (m_warned.insert(kw).second)
                warn(s.line, core::cat("'", kw, "' (special curves and points) left out"));
        } else {
            fail(s.line, core::cat("'", kw, "' inside the ", e.header.words[0], " block begun at line ",
                                   e.header.line, " (is its 'end' missing?)"));
        }
    }

    // The knot vector for `count` control points of `degree`: bspline takes parm as written,
    // bezier's parm gives the segments' breakpoints.
    std::vector<double> knots(const Element& e, int dir, int degree, size_t& count) const {
        if (!e.parm[dir])
            fail(e.header.line, core::cat(e.header.words[0], " has no 'parm ", dir ? "v" : "u",
                                          "' before its end"));
        const Statement& p = *e.parm[dir];
        std::vector<double> values;
        for (size_t i = 2; i < p.words.size(); ++i)
            values.push_back(number(p, i));
        if (e.type.basis == Basis::BSpline) {
            if (values.size() < size_t(2 * degree + 2))
                fail(p.line, core::cat("parm ", dir ? "v" : "u", " has ", values.size(),
                                       " values; degree ", degree, " needs at least ", 2 * degree + 2));
            count = values.size() - size_t(degree) - 1;
            return values;
        }
        if (values.size() < 2)
            fail(p.line, "a bezier parm needs at least two breakpoints");
        std::vector<double> k(size_t(degree) + 1, values.front());
        for (size_t i = 1; i + 1 < values.size(); ++i)
            k.insert(k.end(), size_t(degree), values[i]);
        k.insert(k.end(), size_t(degree) + 1, values.back());
        count = (values.size() - 1) * size_t(degree) + 1;
        return k;
    }

    core::TrimCurve curve(const Element& e) const {
        core::TrimCurve c;
        c.degree = e.type.degree[0];
        size_t count = 0;
        c.knots = knots(e, 0, c.degree, count);
        if (count != e.refs.size())
            fail(e.header.line, core::cat("curv2 has ", e.refs.size(), " control points; its parm u and deg ",
                                          c.degree, " need ", count));
        for (size_t r : e.refs) {
            c.points.push_back({m_parameterVertices[r].x, m_parameterVertices[r].y});
            if (e.type.rational)
                c.weights.push_back(m_parameterVertices[r].z);
        }
        if (const auto problem = core::trimCurveProblem(c))
            fail(e.parm[0]->line, core::cat("curv2 (line ", e.header.line, "): ", *problem));
        return c;
    }

    void spaceCurve(const Element& e) {
        core::CurveData d;
        d.degree = e.type.degree[0];
        size_t count = 0;
        d.knots = knots(e, 0, d.degree, count);
        if (count != e.refs.size())
            fail(e.header.line, core::cat("curv has ", e.refs.size(), " control points; its parm u and deg ",
                                          d.degree, " need ", count));
        for (size_t r : e.refs) {
            d.points.push_back(m_vertices[r]);
            if (e.type.rational)
                d.weights.push_back(m_weights[r]);
        }
        if (const auto problem = core::curveProblem(d))
            fail(e.parm[0]->line, core::cat("curv (line ", e.header.line, "): ", *problem));
        core::NurbsCurve curve(std::move(d));
        const auto [t0, t1] = curve.domain();
        const double a = e.range[0], b = e.range[1];
        if (!(a >= t0 && b <= t1 && a < b))
            fail(e.header.line, core::cat("curv range [", a, ", ", b, "] is not inside the knots' domain [",
                                          t0, ", ", t1, "]"));
        if (a != t0 || b != t1)
            curve = core::segment(curve, a, b);
        m_result.scene.addCurve(std::move(curve), m_name);
    }

    void surface(const Element& e) {
        core::SurfaceData d;
        size_t count[2] = {0, 0};
        for (int dir = 0; dir < 2; ++dir) {
            d.degree[dir] = e.type.degree[dir];
            d.knots[dir] = knots(e, dir, d.degree[dir], count[dir]);
            d.count[dir] = int(count[dir]);
        }
        if (count[0] * count[1] != e.refs.size())
            fail(e.header.line, core::cat("surf has ", e.refs.size(), " control vertices; parm u, parm v and deg ",
                                          d.degree[0], " ", d.degree[1], " need ", count[0], " x ",
                                          count[1], " = ", count[0] * count[1]));
        for (size_t r : e.refs) { // u varies fastest, as in s3d
            d.points.push_back(m_vertices[r]);
            if (e.type.rational)
                d.weights.push_back(m_weights[r]);
        }
        std::optional<core::BSplineSurface> surface;
        try {
            surface.emplace(std::move(d));
        } catch (const core::Error& error) {
            fail(e.parm[0]->line, core::cat("surf (line ", e.header.line, "): ", error.message()));
        }
        // The surf's range: a part of the knots' domain, taken exactly by knot insertion.
        const auto [u0, u1] = surface->domain(core::ParamDir::U);
        const auto [v0, v1] = surface->domain(core::ParamDir::V);
        const double* r = e.range;
        if (r[0] >= r[1] || r[2] >= r[3] || r[0] < u0 || r[1] > u1 || r[2] < v0 || r[3] > v1)
            fail(e.header.line, core::cat("surf range [", r[0], ", ", r[1], "] x [", r[2], ", ", r[3],
                                          "] is not inside the knots' domain [", u0, ", ", u1,
                                          "] x [", v0, ", ", v1, "]"));
        if (r[0] != u0 || r[1] != u1 || r[2] != v0 || r[3] != v1)
            surface = core::extractRegion(*surface, r[0], r[1], r[2], r[3]);
        std::vector<core::TrimLoop> loops;
        for (const Statement& s : e.loops)
            loops.push_back(loop(s));
        if (const auto problem = core::trimLoopsProblem(loops, r[0], r[1], r[2], r[3]))
            fail(e.loops[problem->loop].line,
                 core::cat(problem->curve ? core::cat("piece ", *problem->curve + 1, ": ") : "",
                           problem->message));
        const core::ObjectId id = m_result.scene.addPatch(std::move(*surface), core::Material{}, m_name);
        m_result.scene.findPatch(id)->trims = std::move(loops);
    }

    core::TrimLoop loop(const Statement& s) const {
        core::TrimLoop l;
        l.kind = s.words[0] == "trim" ? core::TrimLoop::Kind::Outer : core::TrimLoop::Kind::Hole;
        if (s.words.size() < 4 || (s.words.size() - 1) % 3 != 0)
            fail(s.line, core::cat(s.words[0], " takes triples 'u0 u1 curv2d'"));
        for (size_t i = 1; i + 2 < s.words.size(); i += 3) {
            const double a = number(s, i), b = number(s, i + 1);
            const size_t c = index(s, s.words[i + 2], m_curves.size(), "curv2");
            const core::TrimCurve& whole = m_curves[c].curve;
            const auto [t0, t1] = whole.domain();
            const double lo = std::min(a, b), hi = std::max(a, b);
            if (lo < t0 || hi > t1 || lo == hi)
                fail(s.line, core::cat("range [", a, ", ", b, "] of curv2 ", c + 1, " (line ",
                                       m_curves[c].line, ") is not inside its domain [", t0, ", ", t1, "]"));
            core::TrimCurve piece = lo == t0 && hi == t1 ? whole : whole.segment(lo, hi);
            if (a > b) { // run backwards
                std::reverse(piece.points.begin(), piece.points.end());
                std::reverse(piece.weights.begin(), piece.weights.end());
                std::reverse(piece.knots.begin(), piece.knots.end());
                for (double& k : piece.knots)
                    k = lo + hi - k;
            }
            l.curves.push_back(std::move(piece));
        }
        return l;
    }

    void polygon(const Statement& s) {
        const bool line = s.words[0] == "l";
        if (s.words.size() < (line ? 3u : 4u))
            fail(s.line, line ? "a line needs two vertices" : "a face needs three vertices");
        if (line) { // each polyline a mesh of its own: its points in order
            flushMesh();
            m_mesh.kind = core::Mesh::Kind::Polyline;
            for (size_t i = 1; i < s.words.size(); ++i)
                m_mesh.positions.push_back(m_vertices[index(s, s.words[i], m_vertices.size(), "v")]);
            flushMesh();
            return;
        }
        if (m_mesh.kind == core::Mesh::Kind::Polyline)
            flushMesh();
        m_mesh.kind = core::Mesh::Kind::Polygons;
        for (size_t i = 1; i < s.words.size(); ++i) {
            const size_t v = index(s, s.words[i], m_vertices.size(), "v");
            auto [it, added] = m_meshIndex.emplace(v, uint32_t(m_mesh.positions.size()));
            if (added)
                m_mesh.positions.push_back(m_vertices[v]);
            m_mesh.faceIndices.push_back(it->second);
        }
        m_mesh.faceSizes.push_back(uint32_t(s.words.size() - 1));
    }

    void flushMesh() {
        if (!m_mesh.positions.empty()) {
            const bool triangles = std::all_of(m_mesh.faceSizes.begin(), m_mesh.faceSizes.end(),
                                               [](uint32_t n) { return n == 3; });
            if (m_mesh.kind == core::Mesh::Kind::Polygons && triangles)
                m_mesh.kind = core::Mesh::Kind::Triangles;
            m_result.scene.addMesh(std::move(m_mesh), core::Material{}, m_name);
        }
        m_mesh = {};
        m_meshIndex.clear();
    }

    inline static const std::set<std::string> kIgnored = {
        "vt", "vn", "s", "mg", "usemtl", "mtllib", "lod", "ctech", "stech", "bevel", "c_interp",
        "d_interp", "shadow_obj", "trace_obj", "maplib", "usemap", "bmat", "step", "con", "p"};

    std::string m_file;
    ObjReadResult m_result;
    std::vector<glm::dvec3> m_vertices;
    std::vector<double> m_weights;
    std::vector<glm::dvec3> m_parameterVertices; // (u, v, w)
    struct NumberedCurve {
        int line;
        core::TrimCurve curve;
    };
    std::vector<NumberedCurve> m_curves;
    FreeFormType m_type;
    std::optional<Element> m_open;
    std::string m_name;
    std::set<std::string> m_warned;
    core::Mesh m_mesh;
    std::map<size_t, uint32_t> m_meshIndex;
};

} // namespace

ObjReadResult readObj(const std::string& text, const std::string& fileName) {
    return Reader(fileName).read(text);
}

ObjReadResult readObjFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw core::Error::io("cannot open the file", path);
    std::stringstream text;
    text << in.rdbuf();
    if (in.bad())
        throw core::Error::io("cannot read the file", path);
    return readObj(text.str(), path);
}

} // namespace io
