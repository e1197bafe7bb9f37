#include "patchwork/ui/Viewport.h"

#include "patchwork/editor/CameraControl.h"
#include "patchwork/editor/Editor.h"

#include "patchwork/core/Lighting.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLBuffer>
#include <QOpenGLContext>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QPainter>
#include <QRubberBand>
#include <QWheelEvent>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace ui {

namespace {

const char* kSurfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 viewProjection;
out vec3 worldPosition;
out vec3 worldNormal;
void main() {
    worldPosition = position;
    worldNormal = normal;
    gl_Position = viewProjection * vec4(position, 1.0);
})";

// Blinn-Phong as in render/Shading.cpp (no shadows or mirrors), two-sided, sRGB output.
const char* kSurfaceFragment = R"(#version 330 core
in vec3 worldPosition;
in vec3 worldNormal;
uniform vec3 eye;
uniform vec3 diffuse;
uniform vec3 specular;
uniform float exponent;
uniform vec3 ambient;
uniform int lightCount;
uniform vec3 lightPosition[8];
uniform vec3 lightColor[8];
uniform vec3 tint;
out vec4 fragColor;
vec3 toSrgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}
void main() {
    vec3 n = normalize(worldNormal);
    vec3 v = normalize(eye - worldPosition);
    if (dot(n, v) < 0.0) n = -n;
    vec3 c = ambient * diffuse;
    for (int i = 0; i < lightCount; ++i) {
        vec3 l = normalize(lightPosition[i] - worldPosition);
        float ndl = dot(n, l);
        if (ndl > 0.0) {
            vec3 h = normalize(l + v);
            c += lightColor[i] * (diffuse * ndl + specular * pow(max(dot(n, h), 0.0), exponent));
        }
    }
    fragColor = vec4(toSrgb(c) + tint, 1.0);
})";

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
uniform mat4 viewProjection;
uniform float pointSize;
out vec3 vertexColor;
void main() {
    vertexColor = color;
    gl_PointSize = pointSize;
    gl_Position = viewProjection * vec4(position, 1.0);
})";

const char* kLineFragment = R"(#version 330 core
in vec3 vertexColor;
uniform bool roundPoints;
out vec4 fragColor;
void main() {
    if (roundPoints && length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
    fragColor = vec4(vertexColor, 1.0);
})";

struct ColoredVertex {
    float x, y, z, r, g, b;
};

const glm::vec3 kNetColor(0.55f, 0.57f, 0.62f);
const glm::vec3 kCurrentNetColor(1.0f, 0.62f, 0.15f);
const glm::vec3 kSelectedPointColor(1.0f, 0.95f, 0.3f);
const glm::vec3 kIsolineColor(0.12f, 0.12f, 0.14f);

QVector3D q(const glm::dvec3& v) {
    return QVector3D(float(v.x), float(v.y), float(v.z));
}

} // namespace

// GL objects of one triangle mesh.
struct GpuMesh {
    QOpenGLVertexArrayObject vao;
    QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
    int indexCount = 0;
};

class ViewportGl {
public:
    QOpenGLShaderProgram surface, lines;
    std::map<core::ObjectId, std::unique_ptr<GpuMesh>> patches;
    std::map<core::ObjectId, std::unique_ptr<GpuMesh>> meshes; // s3d P/M geometry
    bool meshesUploaded = false;
    QOpenGLVertexArrayObject lineVao;
    QOpenGLBuffer lineBuffer{QOpenGLBuffer::VertexBuffer};
};

Viewport::Viewport(editor::Editor* editor, QWidget* parent)
    : QOpenGLWidget(parent), m_editor(editor), m_document(editor->document()) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(320, 240);
    m_rubberBand = new QRubberBand(QRubberBand::Rectangle, this);
    connect(m_document, &editor::Document::sceneReset, this, [this] {
        m_pieces.clear();
        markAllDirty();
        if (m_gl)
            m_gl->meshesUploaded = false;
    });
    connect(m_document, &editor::Document::structureChanged, this, [this] {
        m_pieces.clear();
        markAllDirty();
        if (m_gl)
            m_gl->meshesUploaded = false;
    });
    connect(m_document, &editor::Document::patchChanged, this, [this](core::ObjectId id) {
        m_dirty.insert(id);
        m_pieces.erase(id);
        update();
    });
    connect(m_document, &editor::Document::materialChanged, this, qOverload<>(&Viewport::update));
    connect(m_document, &editor::Document::selectionChanged, this, qOverload<>(&Viewport::update));
    connect(m_document, &editor::Document::viewCameraChanged, this, qOverload<>(&Viewport::update));
}

Viewport::~Viewport() {
    // The base class destroys the context after this body: the slot must not run then.
    disconnect(m_contextConnection);
    makeCurrent();
    releaseGl();
    doneCurrent();
}

void Viewport::releaseGl() {
    m_gl.reset();
}

void Viewport::markAllDirty() {
    m_allDirty = true;
    update();
}

void Viewport::setShowControlNet(bool show) {
    m_showNet = show;
    update();
}
void Viewport::setShowGrid(bool show) {
    m_showGrid = show;
    update();
}
void Viewport::setShowIsolines(bool show) {
    m_showIsolines = show;
    update();
}
void Viewport::setDisplayTessellation(int steps) {
    steps = std::clamp(steps, 1, 128);
    if (steps == m_steps)
        return;
    m_steps = steps;
    markAllDirty();
}

void Viewport::setShowBoxes(bool show) {
    m_showBoxes = show;
    update();
}
void Viewport::setShowWireframe(bool show) {
    m_showWireframe = show;
    update();
}
void Viewport::setSubdivision(const render::SubdivisionSettings& settings) {
    if (settings == m_subdivision)
        return;
    m_subdivision = settings;
    m_pieces.clear();
    update();
}

const std::vector<render::PatchPiece>& Viewport::piecesOf(const core::PatchObject& patch) {
    auto it = m_pieces.find(patch.id);
    if (it == m_pieces.end()) {
        // The boxes are the same whatever the refinement below them: do not build it here.
        render::SubdivisionSettings boxesOnly = m_subdivision;
        boxesOnly.refinementLevels = 0;
        it = m_pieces
                 .emplace(patch.id, render::subdividePatch(patch.surface,
                                                           core::EvaluatorKind::DeBoor, boxesOnly))
                 .first;
    }
    return it->second;
}

size_t Viewport::boxCount() {
    size_t n = 0;
    for (const auto& p : m_document->scene().patches)
        if (m_document->isVisible(p.id))
            n += piecesOf(p).size();
    return n;
}

double Viewport::aspect() const {
    return double(std::max(1, width())) / std::max(1, height());
}

const std::map<core::ObjectId, core::TriangleMesh>& Viewport::displayMeshes() {
    const auto& patches = m_document->scene().patches;
    if (m_allDirty) {
        m_meshes.clear();
        for (const auto& p : patches)
            m_dirty.insert(p.id);
        m_allDirty = false;
    }
    for (core::ObjectId id : m_dirty) {
        const core::PatchObject* p = m_document->patch(id);
        if (p && m_document->isVisible(id))
            m_meshes[id] = core::tessellateUniform(p->surface, m_steps);
        else
            m_meshes.erase(id);
        if (m_gl)
            m_gl->patches.erase(id); // re-upload on the next paint
    }
    m_dirty.clear();
    // Drop tessellations of patches that are gone or hidden.
    std::erase_if(m_meshes, [&](const auto& entry) {
        return !m_document->patch(entry.first) || !m_document->isVisible(entry.first);
    });
    return m_meshes;
}

core::Ray Viewport::cursorRay(const QPointF& p) const {
    return m_document->viewCamera().ray(p.x(), p.y(), std::max(1, width()), std::max(1, height()));
}

void Viewport::initializeGL() {
    initializeOpenGLFunctions();
    m_gl = std::make_unique<ViewportGl>();
    m_gl->surface.addShaderFromSourceCode(QOpenGLShader::Vertex, kSurfaceVertex);
    m_gl->surface.addShaderFromSourceCode(QOpenGLShader::Fragment, kSurfaceFragment);
    m_gl->surface.link();
    m_gl->lines.addShaderFromSourceCode(QOpenGLShader::Vertex, kLineVertex);
    m_gl->lines.addShaderFromSourceCode(QOpenGLShader::Fragment, kLineFragment);
    m_gl->lines.link();
    m_gl->lineVao.create();
    m_gl->lineBuffer.create();
    m_gl->lineBuffer.setUsagePattern(QOpenGLBuffer::DynamicDraw);
    m_allDirty = true;
    // GL objects belong to this context: free them with it, not later.
    m_contextConnection = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        makeCurrent();
        releaseGl();
        doneCurrent();
    });
}

void Viewport::resizeGL(int, int) {
    update();
}

namespace {

void uploadMesh(GpuMesh& gpu, const std::vector<glm::dvec3>& positions,
                const std::vector<glm::dvec3>& normals, const std::vector<uint32_t>& indices,
                QOpenGLFunctions_3_3_Core& gl) {
    std::vector<float> data;
    data.reserve(positions.size() * 6);
    for (size_t i = 0; i < positions.size(); ++i) {
        const glm::dvec3 n = i < normals.size() ? normals[i] : glm::dvec3(0, 0, 1);
        data.insert(data.end(), {float(positions[i].x), float(positions[i].y),
                                 float(positions[i].z), float(n.x), float(n.y), float(n.z)});
    }
    gpu.vao.create();
    gpu.vao.bind();
    gpu.vertices.create();
    gpu.vertices.bind();
    gpu.vertices.allocate(data.data(), int(data.size() * sizeof(float)));
    gpu.indices.create();
    gpu.indices.bind();
    gpu.indices.allocate(indices.data(), int(indices.size() * sizeof(uint32_t)));
    gl.glEnableVertexAttribArray(0);
    gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    gl.glEnableVertexAttribArray(1);
    gl.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                             reinterpret_cast<void*>(3 * sizeof(float)));
    gpu.vao.release();
    gpu.indexCount = int(indices.size());
}

// Triangles and per-vertex normals of an s3d polygon or triangle mesh (flat where none given).
void meshTriangles(const core::Mesh& mesh, std::vector<glm::dvec3>& positions,
                   std::vector<glm::dvec3>& normals, std::vector<uint32_t>& indices) {
    size_t at = 0;
    for (uint32_t size : mesh.faceSizes) {
        const glm::dvec3 a = mesh.positions[mesh.faceIndices[at]];
        for (uint32_t k = 1; k + 1 < size; ++k) {
            const uint32_t idx[3] = {mesh.faceIndices[at], mesh.faceIndices[at + k],
                                     mesh.faceIndices[at + k + 1]};
            const glm::dvec3 b = mesh.positions[idx[1]], c = mesh.positions[idx[2]];
            glm::dvec3 flat = glm::cross(b - a, c - a);
            flat = glm::length(flat) > 0 ? glm::normalize(flat) : glm::dvec3(0, 0, 1);
            for (uint32_t v : idx) {
                indices.push_back(uint32_t(positions.size()));
                positions.push_back(mesh.positions[v]);
                normals.push_back(mesh.normals.empty() ? flat : mesh.normals[v]);
            }
        }
        at += size;
    }
}

} // namespace

void Viewport::paintGL() {
    const QColor background = QColor::fromRgbF(float(core::linearToSrgb(core::kBackground.x)),
                                               float(core::linearToSrgb(core::kBackground.y)),
                                               float(core::linearToSrgb(core::kBackground.z)));
    glClearColor(background.redF(), background.greenF(), background.blueF(), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!m_gl)
        return;
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_PROGRAM_POINT_SIZE);

    const core::Scene& scene = m_document->scene();
    const core::Camera& camera = m_document->viewCamera();
    core::Bounds bounds = scene.bounds();
    if (bounds.empty())
        bounds.add(glm::dvec3(-1.0)), bounds.add(glm::dvec3(1.0));
    const double radius = std::max(0.5 * glm::length(bounds.extent()), 1e-3);
    const double distance = glm::length(bounds.center() - camera.eye);
    const double zFar = distance + 4.0 * radius;
    const double zNear = std::max(zFar * 1e-4, distance - 2.0 * radius);
    const glm::mat4 viewProjection(camera.projectionMatrix(aspect(), zNear, zFar) *
                                   camera.viewMatrix());
    const QMatrix4x4 vp(glm::value_ptr(glm::transpose(viewProjection)));
    const core::Lighting lighting = core::effectiveLighting(scene, camera);

    // --- shaded surfaces
    const auto& meshes = displayMeshes();
    auto& surface = m_gl->surface;
    surface.bind();
    surface.setUniformValue("viewProjection", vp);
    surface.setUniformValue("eye", q(camera.eye));
    surface.setUniformValue("ambient", q(lighting.ambient));
    const int lightCount = std::min<int>(8, int(lighting.lights.size()));
    surface.setUniformValue("lightCount", lightCount);
    for (int i = 0; i < lightCount; ++i) {
        surface.setUniformValue(QStringLiteral("lightPosition[%1]").arg(i).toUtf8().constData(),
                                q(lighting.lights[i].position));
        surface.setUniformValue(QStringLiteral("lightColor[%1]").arg(i).toUtf8().constData(),
                                q(lighting.lights[i].color));
    }
    auto setMaterial = [&](const core::Material& m, bool current) {
        surface.setUniformValue("diffuse", q(m.diffuse));
        surface.setUniformValue("specular", q(m.specular));
        surface.setUniformValue("exponent", float(m.phongExponent));
        surface.setUniformValue("tint", current ? QVector3D(0.05f, 0.04f, 0.0f) : QVector3D());
    };
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f); // lines drawn on the surface stay visible
    for (const auto& [id, mesh] : meshes) {
        auto& gpu = m_gl->patches[id];
        if (!gpu) {
            gpu = std::make_unique<GpuMesh>();
            uploadMesh(*gpu, mesh.positions, mesh.normals, mesh.indices, *this);
        }
        setMaterial(m_document->patch(id)->material, id == m_document->currentPatch());
        gpu->vao.bind();
        glDrawElements(GL_TRIANGLES, gpu->indexCount, GL_UNSIGNED_INT, nullptr);
        gpu->vao.release();
    }
    if (!m_gl->meshesUploaded) {
        m_gl->meshes.clear();
        for (const auto& m : scene.meshes) {
            if (m.mesh.kind == core::Mesh::Kind::Polyline || !m_document->isVisible(m.id))
                continue;
            std::vector<glm::dvec3> positions, normals;
            std::vector<uint32_t> indices;
            meshTriangles(m.mesh, positions, normals, indices);
            auto gpu = std::make_unique<GpuMesh>();
            uploadMesh(*gpu, positions, normals, indices, *this);
            m_gl->meshes[m.id] = std::move(gpu);
        }
        m_gl->meshesUploaded = true;
    }
    for (const auto& m : scene.meshes) {
        auto it = m_gl->meshes.find(m.id);
        if (it == m_gl->meshes.end())
            continue;
        setMaterial(m.material, false);
        it->second->vao.bind();
        glDrawElements(GL_TRIANGLES, it->second->indexCount, GL_UNSIGNED_INT, nullptr);
        it->second->vao.release();
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    surface.release();

    // --- lines and points, rebuilt every frame (a few thousand vertices at most)
    std::vector<ColoredVertex> lines, points, selected;
    auto push = [](std::vector<ColoredVertex>& out, const glm::dvec3& p, const glm::vec3& c) {
        out.push_back({float(p.x), float(p.y), float(p.z), c.x, c.y, c.z});
    };
    if (m_showGrid) {
        // A ground grid in z = 0 around the scene, with the axes in red, green, blue.
        const double step = std::pow(10.0, std::floor(std::log10(radius)));
        const int n = int(std::ceil(2.0 * radius / step)) + 1;
        // At z = 0, or under the scene when it reaches below, so no line cuts a surface.
        const double ground = std::min(0.0, bounds.lo.z);
        const glm::dvec3 c(std::round(bounds.center().x / step) * step,
                           std::round(bounds.center().y / step) * step, ground);
        const glm::vec3 gridColor(0.16f, 0.17f, 0.19f);
        for (int k = -n; k <= n; ++k) {
            push(lines, c + glm::dvec3(k * step, -n * step, 0), gridColor);
            push(lines, c + glm::dvec3(k * step, n * step, 0), gridColor);
            push(lines, c + glm::dvec3(-n * step, k * step, 0), gridColor);
            push(lines, c + glm::dvec3(n * step, k * step, 0), gridColor);
        }
        const double axis = n * step;
        const glm::dvec3 o(0, 0, ground);
        push(lines, o, {0.8f, 0.25f, 0.25f});
        push(lines, o + glm::dvec3(axis, 0, 0), {0.8f, 0.25f, 0.25f});
        push(lines, o, {0.3f, 0.75f, 0.3f});
        push(lines, o + glm::dvec3(0, axis, 0), {0.3f, 0.75f, 0.3f});
        push(lines, o, {0.3f, 0.45f, 0.9f});
        push(lines, o + glm::dvec3(0, 0, axis), {0.3f, 0.45f, 0.9f});
    }
    for (const auto& m : scene.meshes)
        if (m.mesh.kind == core::Mesh::Kind::Polyline && m_document->isVisible(m.id))
            for (size_t k = 0; k + 1 < m.mesh.positions.size(); ++k) {
                push(lines, m.mesh.positions[k], glm::vec3(m.material.diffuse));
                push(lines, m.mesh.positions[k + 1], glm::vec3(m.material.diffuse));
            }
    for (const auto& p : scene.patches) {
        if (!m_document->isVisible(p.id))
            continue;
        const auto& s = p.surface;
        if (m_showIsolines) {
            for (core::ParamDir dir : {core::ParamDir::U, core::ParamDir::V}) {
                const auto other = dir == core::ParamDir::U ? core::ParamDir::V : core::ParamDir::U;
                const auto [lo, hi] = s.domain(other);
                for (const auto& run : core::knotRuns(s.knots(dir))) {
                    const auto [d0, d1] = s.domain(dir);
                    if (run.value < d0 || run.value > d1)
                        continue;
                    const int samples = 64;
                    for (int k = 0; k < samples; ++k) {
                        const double t0 = lo + (hi - lo) * k / samples;
                        const double t1 = lo + (hi - lo) * (k + 1) / samples;
                        auto at = [&](double t) {
                            return dir == core::ParamDir::U
                                       ? core::evaluateDeBoor(s, run.value, t).position
                                       : core::evaluateDeBoor(s, t, run.value).position;
                        };
                        push(lines, at(t0), kIsolineColor);
                        push(lines, at(t1), kIsolineColor);
                    }
                }
            }
        }
        if (!m_showNet)
            continue;
        const glm::vec3 color = p.id == m_document->currentPatch() ? kCurrentNetColor : kNetColor;
        const int nu = s.count(core::ParamDir::U), nv = s.count(core::ParamDir::V);
        for (int j = 0; j < nv; ++j)
            for (int i = 0; i < nu; ++i) {
                if (i + 1 < nu) {
                    push(lines, s.point(i, j), color);
                    push(lines, s.point(i + 1, j), color);
                }
                if (j + 1 < nv) {
                    push(lines, s.point(i, j), color);
                    push(lines, s.point(i, j + 1), color);
                }
                push(points, s.point(i, j), color);
            }
    }
    for (const auto& ref : m_document->selectedPoints())
        if (const auto* p = m_document->patch(ref.patch); p && m_document->isVisible(ref.patch))
            push(selected, p->surface.point(ref.i, ref.j), kSelectedPointColor);
    if (m_showWireframe)
        for (const auto& [id, mesh] : meshes)
            for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
                for (int e = 0; e < 3; ++e) {
                    push(lines, mesh.positions[mesh.indices[t + e]], kIsolineColor);
                    push(lines, mesh.positions[mesh.indices[t + (e + 1) % 3]], kIsolineColor);
                }
    size_t boxes = 0;
    if (m_showBoxes) {
        // Depth 1 green through yellow and orange to red at depth 5 and beyond.
        static const glm::vec3 kDepthColors[] = {{0.3f, 0.85f, 0.4f},
                                                 {0.75f, 0.85f, 0.3f},
                                                 {0.95f, 0.7f, 0.25f},
                                                 {0.95f, 0.45f, 0.2f},
                                                 {0.9f, 0.2f, 0.2f}};
        for (const auto& p : scene.patches) {
            if (!m_document->isVisible(p.id))
                continue;
            for (const render::PatchPiece& piece : piecesOf(p)) {
                ++boxes;
                const glm::vec3 color = kDepthColors[std::clamp(piece.depth, 1, 5) - 1];
                const glm::dvec3 lo = piece.bounds.lo, hi = piece.bounds.hi;
                auto corner = [&](int k) {
                    return glm::dvec3(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y,
                                      k & 4 ? hi.z : lo.z);
                };
                for (int k = 0; k < 8; ++k)
                    for (int bit : {1, 2, 4})
                        if (!(k & bit)) {
                            push(lines, corner(k), color);
                            push(lines, corner(k | bit), color);
                        }
            }
        }
    }

    auto& program = m_gl->lines;
    program.bind();
    program.setUniformValue("viewProjection", vp);
    m_gl->lineVao.bind();
    m_gl->lineBuffer.bind();
    auto draw = [&](const std::vector<ColoredVertex>& v, GLenum mode, float size, bool round) {
        if (v.empty())
            return;
        m_gl->lineBuffer.allocate(v.data(), int(v.size() * sizeof(ColoredVertex)));
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(ColoredVertex), nullptr);
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(ColoredVertex),
                              reinterpret_cast<void*>(3 * sizeof(float)));
        program.setUniformValue("pointSize", size);
        program.setUniformValue("roundPoints", round);
        glDrawArrays(mode, 0, GLsizei(v.size()));
    };
    draw(lines, GL_LINES, 1.0f, false);
    glDisable(GL_DEPTH_TEST); // the net's points stay pickable and visible through surfaces
    draw(points, GL_POINTS, 6.0f, true);
    draw(selected, GL_POINTS, 9.0f, true);
    m_gl->lineVao.release();
    program.release();
    if (m_showBoxes) { // the count, in the corner
        QPainter painter(this);
        painter.setPen(QColor(230, 230, 230));
        painter.drawText(QRect(8, 6, width() - 16, 20), Qt::AlignLeft,
                         tr("%n box(es), flatness %1, depth %2", nullptr, int(boxes))
                             .arg(m_subdivision.flatness)
                             .arg(m_subdivision.maxDepth));
    }
}

// ---------------------------------------------------------------- interaction

void Viewport::frameAll() {
    m_document->setViewCamera(
        editor::frame(m_document->viewCamera(), m_document->scene().bounds(), aspect()));
}

void Viewport::frameSelection() {
    core::Bounds b;
    for (const auto& ref : m_document->selectedPoints())
        if (const auto* p = m_document->patch(ref.patch))
            b.add(p->surface.point(ref.i, ref.j));
    if (b.empty())
        if (const auto* p = m_document->patch(m_document->currentPatch()))
            for (const auto& q : p->surface.points())
                b.add(q);
    if (b.empty()) {
        frameAll();
        return;
    }
    if (glm::length(b.extent()) < 1e-9) { // one point: keep some room around it
        const double r = 0.05 * std::max(1e-3, glm::length(m_document->scene().bounds().extent()));
        b.add(b.lo - glm::dvec3(r));
        b.add(b.hi + glm::dvec3(r));
    }
    m_document->setViewCamera(editor::frame(m_document->viewCamera(), b, aspect()));
}

void Viewport::mousePressEvent(QMouseEvent* event) {
    m_pressPosition = m_lastPosition = event->position();
    const bool alt = event->modifiers() & Qt::AltModifier;
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && alt)) {
        m_mode = shift ? Mode::Pan : Mode::Orbit;
        return;
    }
    if (event->button() == Qt::RightButton) {
        m_mode = Mode::Pan;
        return;
    }
    if (event->button() != Qt::LeftButton)
        return;
    const glm::dvec2 cursor(event->position().x(), event->position().y());
    if (const auto hit = editor::pickControlPoint(*m_document, cursor, width(), height(), 7.0)) {
        auto selection = m_document->selectedPoints();
        const auto found = std::find(selection.begin(), selection.end(), *hit);
        if (shift) {
            if (found != selection.end())
                selection.erase(found);
            else
                selection.push_back(*hit);
        } else if (found == selection.end()) {
            selection = {*hit};
        }
        m_document->setSelectedPoints(selection);
        m_document->setCurrentPatch(hit->patch);
        m_dragAnchor = m_document->patch(hit->patch)->surface.point(hit->i, hit->j);
        m_mode = std::find(selection.begin(), selection.end(), *hit) != selection.end()
                     ? Mode::PendingDrag
                     : Mode::None;
        return;
    }
    if (const auto pick = editor::pickSurface(displayMeshes(), cursorRay(event->position()))) {
        m_document->setCurrentPatch(pick->patch);
        if (!shift)
            m_document->setSelectedPoints({});
        m_mode = Mode::None;
        return;
    }
    if (!shift)
        m_document->setSelectedPoints({});
    m_mode = Mode::RubberBand;
    m_rubberBand->setGeometry(QRect(event->position().toPoint(), QSize()));
    m_rubberBand->show();
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
    const QPointF p = event->position();
    const QPointF delta = p - m_lastPosition;
    m_lastPosition = p;
    switch (m_mode) {
    case Mode::Orbit:
        m_document->setViewCamera(
            editor::orbit(m_document->viewCamera(), -0.008 * delta.x(), -0.008 * delta.y()));
        return;
    case Mode::Pan:
        m_document->setViewCamera(editor::pan(m_document->viewCamera(), delta.x(), delta.y(), height()));
        return;
    case Mode::PendingDrag:
        if ((p - m_pressPosition).manhattanLength() < 3)
            return;
        beginDrag();
        [[fallthrough]];
    case Mode::Drag:
        dragTo(p);
        return;
    case Mode::RubberBand:
        m_rubberBand->setGeometry(QRect(m_pressPosition.toPoint(), p.toPoint()).normalized());
        return;
    case Mode::None:
        updateHover(p);
        return;
    }
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
    if (m_mode == Mode::Drag)
        endDrag();
    if (m_mode == Mode::RubberBand) {
        m_rubberBand->hide();
        const glm::dvec2 a(m_pressPosition.x(), m_pressPosition.y());
        const glm::dvec2 b(event->position().x(), event->position().y());
        auto selection = (event->modifiers() & Qt::ShiftModifier) ? m_document->selectedPoints()
                                                                  : std::vector<editor::ControlPointRef>{};
        for (const auto& ref : editor::pointsInRectangle(*m_document, a, b, width(), height()))
            if (std::find(selection.begin(), selection.end(), ref) == selection.end())
                selection.push_back(ref);
        m_document->setSelectedPoints(selection);
    }
    m_mode = Mode::None;
}

void Viewport::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0)
        return;
    const core::Camera& camera = m_document->viewCamera();
    const core::Ray ray = cursorRay(event->position());
    glm::dvec3 focus = ray.origin + ray.direction * glm::length(camera.target - camera.eye);
    if (const auto pick = editor::pickSurface(displayMeshes(), ray))
        focus = ray.origin + ray.direction * pick->t;
    m_document->setViewCamera(editor::zoomToward(camera, focus, std::pow(0.85, steps)));
}

void Viewport::keyPressEvent(QKeyEvent* event) {
    if (!event->isAutoRepeat()) {
        switch (event->key()) {
        case Qt::Key_X:
            m_axisConstraint = 'x';
            break;
        case Qt::Key_Y:
            m_axisConstraint = 'y';
            break;
        case Qt::Key_Z:
            m_axisConstraint = 'z';
            break;
        case Qt::Key_Escape:
            if (m_mode == Mode::Drag) { // put everything back where it was
                if (m_dragPushed)
                    m_editor->cancelDrag(m_dragId);
                m_mode = Mode::None;
                ++m_dragId;
                m_dragPushed = false;
                emit statusMessage(tr("Drag cancelled"));
            }
            break;
        default:
            QOpenGLWidget::keyPressEvent(event);
            return;
        }
        if (m_mode == Mode::Drag)
            dragTo(m_lastPosition);
        return;
    }
    QOpenGLWidget::keyPressEvent(event);
}

void Viewport::keyReleaseEvent(QKeyEvent* event) {
    if (!event->isAutoRepeat() && ((event->key() == Qt::Key_X && m_axisConstraint == 'x') ||
                                   (event->key() == Qt::Key_Y && m_axisConstraint == 'y') ||
                                   (event->key() == Qt::Key_Z && m_axisConstraint == 'z'))) {
        m_axisConstraint = 0;
        if (m_mode == Mode::Drag)
            dragTo(m_lastPosition);
        return;
    }
    QOpenGLWidget::keyReleaseEvent(event);
}

void Viewport::beginDrag() {
    m_mode = Mode::Drag;
    m_dragPoints = m_document->selectedPoints();
    m_dragStart.clear();
    for (const auto& ref : m_dragPoints)
        m_dragStart.push_back(m_document->patch(ref.patch)->surface.point(ref.i, ref.j));
    m_dragPushed = false;
}

void Viewport::dragTo(const QPointF& position) {
    // The grabbed point moves in the plane through it that faces the camera.
    const core::Camera& camera = m_document->viewCamera();
    const glm::dvec3 normal = camera.forward();
    const core::Ray ray = cursorRay(position);
    const core::Ray start = cursorRay(m_pressPosition);
    const double denom = glm::dot(ray.direction, normal);
    const double denom0 = glm::dot(start.direction, normal);
    if (std::abs(denom) < 1e-9 || std::abs(denom0) < 1e-9)
        return;
    const glm::dvec3 now =
        ray.origin + ray.direction * (glm::dot(m_dragAnchor - ray.origin, normal) / denom);
    const glm::dvec3 then =
        start.origin + start.direction * (glm::dot(m_dragAnchor - start.origin, normal) / denom0);
    glm::dvec3 delta = now - then;
    if (m_axisConstraint) {
        const glm::dvec3 axis(m_axisConstraint == 'x', m_axisConstraint == 'y',
                              m_axisConstraint == 'z');
        delta = axis * glm::dot(delta, axis);
    }
    std::vector<glm::dvec3> after;
    for (const auto& p : m_dragStart)
        after.push_back(p + delta);
    if (!m_editor->moveControlPoints(m_dragPoints, m_dragStart, after, m_dragId))
        return;
    m_dragPushed = true;
    emit statusMessage(tr("Moving %n point(s) by (%1, %2, %3)%4", nullptr, int(m_dragPoints.size()))
                           .arg(delta.x, 0, 'g', 4)
                           .arg(delta.y, 0, 'g', 4)
                           .arg(delta.z, 0, 'g', 4)
                           .arg(m_axisConstraint
                                    ? tr(" along %1").arg(QChar(m_axisConstraint).toUpper())
                                    : QString()));
}

void Viewport::endDrag() {
    ++m_dragId; // the next drag is a new undo step
    m_dragPushed = false;
}

void Viewport::updateHover(const QPointF& position) {
    const glm::dvec2 cursor(position.x(), position.y());
    if (const auto hit = editor::pickControlPoint(*m_document, cursor, width(), height(), 7.0)) {
        const auto* p = m_document->patch(hit->patch);
        const glm::dvec3 q = p->surface.point(hit->i, hit->j);
        emit hoverInfo(tr("%1 · control point (%2, %3) at (%4, %5, %6)")
                           .arg(QString::fromStdString(p->name))
                           .arg(hit->i)
                           .arg(hit->j)
                           .arg(q.x, 0, 'g', 5)
                           .arg(q.y, 0, 'g', 5)
                           .arg(q.z, 0, 'g', 5));
        return;
    }
    if (const auto pick = editor::pickSurface(displayMeshes(), cursorRay(position))) {
        emit hoverInfo(tr("%1 · (u, v) = (%2, %3)")
                           .arg(QString::fromStdString(m_document->patch(pick->patch)->name))
                           .arg(pick->u, 0, 'f', 4)
                           .arg(pick->v, 0, 'f', 4));
        return;
    }
    emit hoverInfo(QString());
}

} // namespace ui
