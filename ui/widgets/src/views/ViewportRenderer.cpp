#include "views/ViewportRenderer.h"

#include <QFile>
#include <QOpenGLBuffer>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace ui {

namespace {

constexpr float kPointSize = 6.0f;
constexpr float kSelectedPointSize = 9.0f;
constexpr float kLineWidth = 1.0f;
const QVector3D kCurrentPatchTint(0.05f, 0.04f, 0.0f); // the current patch, a little warmer

QVector3D q(const glm::dvec3& v) {
    return QVector3D(float(v.x), float(v.y), float(v.z));
}

QMatrix4x4 toQt(const glm::mat4& m) {
    return QMatrix4x4(glm::value_ptr(glm::transpose(m)));
}

bool addShader(QOpenGLShaderProgram& program, QOpenGLShader::ShaderType type,
               const QString& resource, QString& problem) {
    QFile file(resource);
    if (!file.open(QIODevice::ReadOnly)) {
        problem = QStringLiteral("%1: missing from the resources").arg(resource);
        return false;
    }
    if (!program.addShaderFromSourceCode(type, file.readAll())) {
        problem = QStringLiteral("%1: %2").arg(resource, program.log());
        return false;
    }
    return true;
}

// Triangles and per-vertex normals of an s3d polygon or triangle mesh (flat where none given).
void meshTriangles(const core::Mesh& mesh, std::vector<glm::dvec3>& positions,
                   std::vector<glm::dvec3>& normals, std::vector<uint32_t>& indices) {
    const std::vector<uint32_t> triangles = mesh.triangleIndices();
    for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
        const glm::dvec3 a = mesh.positions[triangles[t]], b = mesh.positions[triangles[t + 1]],
                         c = mesh.positions[triangles[t + 2]];
        glm::dvec3 flat = glm::cross(b - a, c - a);
        flat = glm::length(flat) > 0 ? glm::normalize(flat) : glm::dvec3(0, 0, 1);
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = triangles[t + k];
            indices.push_back(uint32_t(positions.size()));
            positions.push_back(mesh.positions[v]);
            normals.push_back(mesh.normals.empty() ? flat : mesh.normals[v]);
        }
    }
}

} // namespace

struct GpuMesh {
    QOpenGLVertexArrayObject vao;
    QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
    int indexCount = 0;
};

struct ViewportRenderer::Programs {
    QOpenGLShaderProgram surface, lines;
    QOpenGLVertexArrayObject lineVao;
    QOpenGLBuffer lineBuffer{QOpenGLBuffer::VertexBuffer};
};

ViewportRenderer::ViewportRenderer(QOpenGLFunctions_3_3_Core& gl)
    : m_gl(gl), m_programs(std::make_unique<Programs>()) {}

ViewportRenderer::~ViewportRenderer() {
    if (m_lightTexture)
        m_gl.glDeleteTextures(1, &m_lightTexture);
    if (m_lightBuffer)
        m_gl.glDeleteBuffers(1, &m_lightBuffer);
}

bool ViewportRenderer::initialize(QString& problem) {
    auto& p = *m_programs;
    if (!addShader(p.surface, QOpenGLShader::Vertex, ":/shaders/surface.vert", problem) ||
        !addShader(p.surface, QOpenGLShader::Fragment, ":/shaders/surface.frag", problem) ||
        !addShader(p.lines, QOpenGLShader::Vertex, ":/shaders/lines.vert", problem) ||
        !addShader(p.lines, QOpenGLShader::Fragment, ":/shaders/lines.frag", problem))
        return false;
    if (!p.surface.link() || !p.lines.link()) {
        problem = p.surface.log() + p.lines.log();
        return false;
    }
    p.lineVao.create();
    p.lineBuffer.create();
    p.lineBuffer.setUsagePattern(QOpenGLBuffer::DynamicDraw);
    m_gl.glGenBuffers(1, &m_lightBuffer);
    m_gl.glGenTextures(1, &m_lightTexture);
    return true;
}

void ViewportRenderer::upload(GpuMesh& gpu, const std::vector<glm::dvec3>& positions,
                              const std::vector<glm::dvec3>& normals,
                              const std::vector<uint32_t>& indices,
                              const std::vector<float>& values) {
    std::vector<float> data;
    data.reserve(positions.size() * 7);
    for (size_t i = 0; i < positions.size(); ++i) {
        const glm::dvec3 n = i < normals.size() ? normals[i] : glm::dvec3(0, 0, 1);
        data.insert(data.end(), {float(positions[i].x), float(positions[i].y),
                                 float(positions[i].z), float(n.x), float(n.y), float(n.z),
                                 i < values.size() ? values[i] : 0.0f});
    }
    gpu.vao.create();
    gpu.vao.bind();
    gpu.vertices.create();
    gpu.vertices.bind();
    gpu.vertices.allocate(data.data(), int(data.size() * sizeof(float)));
    gpu.indices.create();
    gpu.indices.bind();
    gpu.indices.allocate(indices.data(), int(indices.size() * sizeof(uint32_t)));
    m_gl.glEnableVertexAttribArray(0);
    m_gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), nullptr);
    m_gl.glEnableVertexAttribArray(1);
    m_gl.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float),
                               reinterpret_cast<void*>(3 * sizeof(float)));
    m_gl.glEnableVertexAttribArray(2);
    m_gl.glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, 7 * sizeof(float),
                               reinterpret_cast<void*>(6 * sizeof(float)));
    gpu.vao.release();
    gpu.indexCount = int(indices.size());
}

void ViewportRenderer::beginSurfaces(const glm::mat4& viewProjection, const core::Camera& camera,
                                     const core::Lighting& lighting) {
    m_drawn.clear();
    auto& surface = m_programs->surface;
    surface.bind();
    surface.setUniformValue("viewProjection", toQt(viewProjection));
    surface.setUniformValue("eye", q(camera.eye));
    surface.setUniformValue("orthographic", camera.orthographic());
    surface.setUniformValue("forward", q(camera.forward()));
    setAnalysis(0, 1.0, 12); // lighting unless the view asks for analysis
    surface.setUniformValue("ambient", q(lighting.ambient));
    // All lights, position and colour per light, in a texture buffer: no fixed maximum.
    std::vector<float> texels;
    texels.reserve(lighting.lights.size() * 8);
    for (const auto& light : lighting.lights)
        texels.insert(texels.end(),
                      {float(light.position.x), float(light.position.y), float(light.position.z),
                       1.0f, float(light.color.x), float(light.color.y), float(light.color.z),
                       1.0f});
    m_gl.glBindBuffer(GL_TEXTURE_BUFFER, m_lightBuffer);
    m_gl.glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(texels.size() * sizeof(float)),
                      texels.empty() ? nullptr : texels.data(), GL_DYNAMIC_DRAW);
    m_gl.glActiveTexture(GL_TEXTURE0);
    m_gl.glBindTexture(GL_TEXTURE_BUFFER, m_lightTexture);
    m_gl.glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, m_lightBuffer);
    surface.setUniformValue("lights", 0);
    surface.setUniformValue("lightCount", int(lighting.lights.size()));
    m_gl.glEnable(GL_POLYGON_OFFSET_FILL);
    m_gl.glPolygonOffset(1.0f, 1.0f); // lines drawn on the surface stay visible
}

void ViewportRenderer::setMaterial(const core::Material& m, bool current) {
    auto& surface = m_programs->surface;
    surface.setUniformValue("diffuse", q(m.diffuse));
    surface.setUniformValue("specular", q(m.specular));
    surface.setUniformValue("exponent", float(m.phongExponent));
    surface.setUniformValue("tint", current ? kCurrentPatchTint : QVector3D());
}

void ViewportRenderer::setAnalysis(int mode, double range, int stripes) {
    auto& surface = m_programs->surface;
    surface.setUniformValue("analysisMode", mode);
    surface.setUniformValue("analysisRange", float(range > 0 ? range : 1.0));
    surface.setUniformValue("stripes", float(stripes));
    surface.setUniformValue("stripeAxis", QVector3D(0, 0, 1));
}

void ViewportRenderer::drawPatch(core::ObjectId id, const core::TriangleMesh& mesh,
                                 uint64_t version, const core::Material& material, bool current,
                                 const std::vector<float>& values) {
    m_drawn.insert(id);
    auto& gpu = m_patches[id];
    if (!gpu || m_patchVersions[id] != version) {
        gpu = std::make_unique<GpuMesh>();
        upload(*gpu, mesh.positions, mesh.normals, mesh.indices, values);
        m_patchVersions[id] = version;
    }
    setMaterial(material, current);
    gpu->vao.bind();
    m_gl.glDrawElements(GL_TRIANGLES, gpu->indexCount, GL_UNSIGNED_INT, nullptr);
    gpu->vao.release();
}

void ViewportRenderer::forgetMeshes() {
    m_meshesUploaded = false;
}

void ViewportRenderer::drawMeshes(const core::Scene& scene,
                                  const std::function<bool(core::ObjectId)>& visible) {
    if (!m_meshesUploaded) {
        m_meshes.clear();
        for (const auto& m : scene.meshes) {
            if (m.mesh.kind == core::Mesh::Kind::Polyline || !visible(m.id))
                continue;
            std::vector<glm::dvec3> positions, normals;
            std::vector<uint32_t> indices;
            meshTriangles(m.mesh, positions, normals, indices);
            auto gpu = std::make_unique<GpuMesh>();
            upload(*gpu, positions, normals, indices);
            m_meshes[m.id] = std::move(gpu);
        }
        m_meshesUploaded = true;
    }
    for (const auto& m : scene.meshes) {
        auto it = m_meshes.find(m.id);
        if (it == m_meshes.end())
            continue;
        setMaterial(m.material, false);
        it->second->vao.bind();
        m_gl.glDrawElements(GL_TRIANGLES, it->second->indexCount, GL_UNSIGNED_INT, nullptr);
        it->second->vao.release();
    }
}

void ViewportRenderer::endSurfaces() {
    m_gl.glDisable(GL_POLYGON_OFFSET_FILL);
    m_programs->surface.release();
    // Patches not drawn (gone or hidden): free their buffers.
    std::erase_if(m_patches, [&](const auto& e) { return !m_drawn.count(e.first); });
    std::erase_if(m_patchVersions, [&](const auto& e) { return !m_drawn.count(e.first); });
}

void ViewportRenderer::drawLines(const glm::mat4& viewProjection, const LineList& lines,
                                 const std::vector<ColoredVertex>& points,
                                 const std::vector<ColoredVertex>& selected) {
    auto& p = *m_programs;
    p.lines.bind();
    p.lines.setUniformValue("viewProjection", toQt(viewProjection));
    p.lineVao.bind();
    p.lineBuffer.bind();
    auto draw = [&](const std::vector<ColoredVertex>& v, GLenum mode, float size, bool round) {
        if (v.empty())
            return;
        p.lineBuffer.allocate(v.data(), int(v.size() * sizeof(ColoredVertex)));
        m_gl.glEnableVertexAttribArray(0);
        m_gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(ColoredVertex), nullptr);
        m_gl.glEnableVertexAttribArray(1);
        m_gl.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(ColoredVertex),
                                   reinterpret_cast<void*>(3 * sizeof(float)));
        p.lines.setUniformValue("pointSize", size);
        p.lines.setUniformValue("roundPoints", round);
        m_gl.glDrawArrays(mode, 0, GLsizei(v.size()));
    };
    draw(lines, GL_LINES, kLineWidth, false);
    m_gl.glDisable(GL_DEPTH_TEST); // the net's points stay pickable and visible through surfaces
    draw(points, GL_POINTS, kPointSize, true);
    draw(selected, GL_POINTS, kSelectedPointSize, true);
    p.lineVao.release();
    p.lines.release();
}

} // namespace ui
