#include "patchwork/core/S3dWriter.h"

#include "patchwork/core/S3dReader.h"
#include "patchwork/core/Text.h"

#include <cstdio>

namespace core {

std::string formatExact(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
}

namespace {

class Writer {
public:
    std::string take() { return std::move(m_out); }

    void line(char command, std::initializer_list<double> values) {
        m_out += command;
        for (double v : values) {
            m_out += ' ';
            m_out += formatExact(v);
        }
        m_out += '\n';
    }
    void header(char command, long a = 0, long b = 0, long c = 0) {
        m_out += command;
        for (long v : {a, b, c}) {
            m_out += ' ';
            m_out += std::to_string(v);
        }
        m_out += '\n';
    }
    void vertex(const glm::dvec3& p) { line('v', {p.x, p.y, p.z}); }
    void text(const std::string& t) { m_out += t; }

    // Writes only what differs from the state a reader has at this point, like the reader.
    void material(const Material& m) {
        if (m.diffuse != m_state.diffuse)
            line('d', {m.diffuse.x, m.diffuse.y, m.diffuse.z});
        if (m.specular != m_state.specular)
            line('s', {m.specular.x, m.specular.y, m.specular.z});
        if (m.phongExponent != m_state.phongExponent)
            line('g', {m.phongExponent, 0, 0});
        if (m.reflectance != m_state.reflectance)
            line('r', {m.reflectance, 0, 0});
        m_state = m;
    }
    void name(const std::string& n) { m_out += "#@name " + normalizedName(n) + "\n"; }

private:
    std::string m_out;
    Material m_state;
};

void writePatch(Writer& w, const PatchObject& patch) {
    const BSplineSurface& s = patch.surface;
    w.material(patch.material);
    w.name(patch.name);
    if (patch.edgeTolerance > 0)
        w.text("#@edge-tolerance " + formatExact(patch.edgeTolerance) + "\n");
    w.header('T', s.degree(ParamDir::U), s.degree(ParamDir::V));
    for (ParamDir dir : {ParamDir::U, ParamDir::V}) {
        std::string k = "k " + std::to_string(index(dir));
        for (double t : s.knots(dir))
            k += ' ' + formatExact(t);
        w.text(k + '\n');
    }
    for (int j = 0; j < s.count(ParamDir::V); ++j)
        for (int i = 0; i < s.count(ParamDir::U); ++i) {
            const glm::dvec3& p = s.point(i, j);
            if (s.isRational())
                w.line('v', {p.x, p.y, p.z, s.weight(i, j)});
            else
                w.vertex(p);
        }
    for (const TrimLoop& loop : patch.trims) {
        w.header('U', loop.kind == TrimLoop::Kind::Outer ? 0 : 1, long(loop.curves.size()));
        for (const TrimCurve& c : loop.curves) {
            w.header('Q', c.degree, long(c.points.size()));
            std::string k = "k 2";
            for (double t : c.knots)
                k += ' ' + formatExact(t);
            w.text(k + '\n');
            for (size_t i = 0; i < c.points.size(); ++i)
                if (c.weights.empty())
                    w.line('p', {c.points[i].x, c.points[i].y});
                else
                    w.line('p', {c.points[i].x, c.points[i].y, c.weights[i]});
        }
    }
    w.header('E');
}

void writeCurve(Writer& w, const CurveObject& object) {
    const NurbsCurve& c = object.curve;
    w.name(object.name);
    w.header('N', c.degree(), long(c.points().size()));
    std::string k = "k 0";
    for (double t : c.knots())
        k += ' ' + formatExact(t);
    w.text(k + '\n');
    for (size_t i = 0; i < c.points().size(); ++i) {
        const glm::dvec3& p = c.points()[i];
        if (c.isRational())
            w.line('v', {p.x, p.y, p.z, c.weight(i)});
        else
            w.vertex(p);
    }
    w.header('E');
}

void writeMesh(Writer& w, const MeshObject& object) {
    const Mesh& m = object.mesh;
    w.material(object.material);
    w.name(object.name);
    const bool normals = !m.normals.empty();
    auto vertex = [&](uint32_t i) {
        if (normals)
            w.line('n', {m.normals[i].x, m.normals[i].y, m.normals[i].z});
        w.vertex(m.positions[i]);
    };
    switch (m.kind) {
    case Mesh::Kind::Polygons: {
        size_t at = 0;
        for (uint32_t size : m.faceSizes) {
            w.header('P', size);
            for (uint32_t k = 0; k < size; ++k)
                vertex(m.faceIndices[at + k]);
            at += size;
            w.header('E');
        }
        break;
    }
    case Mesh::Kind::Triangles:
        w.header('M', static_cast<long>(m.positions.size()), static_cast<long>(m.faceSizes.size()));
        for (uint32_t i = 0; i < m.positions.size(); ++i)
            vertex(i);
        for (size_t f = 0; f + 2 < m.faceIndices.size(); f += 3)
            w.header('f', m.faceIndices[f], m.faceIndices[f + 1], m.faceIndices[f + 2]);
        w.header('E');
        break;
    case Mesh::Kind::Polyline:
        w.header('L', static_cast<long>(m.positions.size()));
        for (const auto& p : m.positions)
            w.vertex(p);
        w.header('E');
        break;
    }
}

} // namespace

std::string writeS3d(const Scene& scene) {
    Writer w;
    w.text("# Patchwork s3d\n");
    if (scene.ambient)
        w.line('a', {scene.ambient->x, scene.ambient->y, scene.ambient->z});
    if (scene.renderSize)
        w.text(cat("#@render-size ", scene.renderSize->width, " ", scene.renderSize->height, "\n"));
    if (scene.camera) {
        if (scene.camera->orthographic())
            w.line('C', {0, 1, scene.camera->orthographicHeight});
        else
            w.line('C', {scene.camera->fovyDegrees, 0, 0});
        w.vertex(scene.camera->eye);
        w.vertex(scene.camera->target);
        w.vertex(scene.camera->up);
        w.header('E');
    }
    for (const auto& l : scene.lights)
        w.line('l', {l.position.x, l.position.y, l.position.z, l.color.x, l.color.y, l.color.z});
    for (const auto& p : scene.patches)
        writePatch(w, p);
    for (const auto& m : scene.meshes)
        writeMesh(w, m);
    for (const auto& c : scene.curves)
        writeCurve(w, c);
    return w.take();
}

} // namespace core
