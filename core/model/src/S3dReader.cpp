#include "patchwork/core/S3dReader.h"

#include "S3dParser.h"

#include "patchwork/core/Text.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace core {

namespace detail {

void S3dParser::material(const Line& l) {
    const std::string_view c = l.tokens[0];
    if (c == "d") {
        m_material.diffuse = colour(l);
    } else if (c == "s") {
        m_material.specular = colour(l);
    } else if (c == "g") {
        requireAtLeast(l, 1);
        const double e = number(l, 1);
        if (e < 0)
            fail(l.number, cat("Phong exponent is ", e, ", must be >= 0"));
        m_material.phongExponent = e;
    } else { // "r"
        requireAtLeast(l, 1);
        const double r = number(l, 1);
        if (r < 0 || r > 1)
            fail(l.number, cat("reflectance is ", r, ", expected 0..1"));
        m_material.reflectance = r;
    }
}

void S3dParser::camera(const Line& open) {
    requireAtLeast(open, 1);
    Camera cam;
    cam.fovyDegrees = number(open, 1);
    // `C 0 1 h`: orthographic, h units high.
    if (cam.fovyDegrees == 0 && open.tokens.size() > 3 && number(open, 2) == 1) {
        cam.orthographicHeight = number(open, 3);
        if (!(cam.orthographicHeight > 0))
            fail(open.number, cat("orthographic view height is ", cam.orthographicHeight, ", must be > 0"));
        cam.fovyDegrees = 40.0; // unused; the default if the view becomes perspective
    }
    glm::dvec3 v[3];
    int count = 0;
    for (;;) {
        Line l = blockLine(open);
        if (l.tokens[0] == "E")
            break;
        if (l.tokens[0] != "v")
            unexpected(l, open);
        if (count == 3)
            fail(l.number, "camera has more than three 'v' lines (eye, target, up)");
        requireFields(l, 3);
        v[count++] = vec3(l, 1);
    }
    if (count != 3)
        fail(open.number, cat("camera has ", count, " 'v' line(s), expected 3 (eye, target, up)"));
    cam.eye = v[0];
    cam.target = v[1];
    cam.up = v[2];
    if (auto problem = cam.problem())
        fail(open.number, problem->message());
    if (m_result.scene.camera)
        fail(open.number, "a second camera: a scene has at most one 'C' block");
    m_result.scene.camera = cam;
}

namespace {
// Reads the v (with optional n) lines of a P or L block, up to its E.
struct VertexList {
    std::vector<glm::dvec3> positions, normals;
};
} // namespace

void S3dParser::polygon(const Line& open) {
    VertexList list;
    std::optional<glm::dvec3> pendingNormal;
    int normalLine = 0;
    for (;;) {
        Line l = blockLine(open);
        const std::string_view c = l.tokens[0];
        if (c == "E")
            break;
        if (c == "n") {
            requireFields(l, 3);
            pendingNormal = vec3(l, 1);
            normalLine = l.number;
        } else if (c == "v") {
            requireFields(l, 3);
            const bool hasNormals = !list.normals.empty();
            if (!list.positions.empty() && hasNormals != pendingNormal.has_value())
                fail(l.number, "vertex without an 'n' normal in a polygon whose other vertices "
                               "have one (or the reverse): give every vertex a normal or none");
            list.positions.push_back(vec3(l, 1));
            if (pendingNormal)
                list.normals.push_back(*pendingNormal);
            pendingNormal.reset();
        } else {
            unexpected(l, open);
        }
    }
    if (pendingNormal)
        fail(normalLine, "'n' normal with no 'v' after it");
    if (list.positions.size() < 3)
        fail(open.number,
             cat("polygon has ", list.positions.size(), " vertices, needs at least 3"));

    auto& meshes = m_result.scene.meshes;
    const bool withNormals = !list.normals.empty();
    const bool extend = m_polygonOpen && m_pendingName.empty() &&
                        meshes.back().material == m_material &&
                        (meshes.back().mesh.normals.empty() != withNormals);
    if (!extend) {
        Mesh mesh;
        mesh.kind = Mesh::Kind::Polygons;
        m_pendingEdgeTolerance = 0; // a patch's only
        m_result.scene.addMesh(std::move(mesh), m_material, std::exchange(m_pendingName, {}));
    }
    Mesh& mesh = meshes.back().mesh;
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    for (uint32_t i = 0; i < list.positions.size(); ++i)
        mesh.faceIndices.push_back(base + i);
    mesh.faceSizes.push_back(static_cast<uint32_t>(list.positions.size()));
    mesh.positions.insert(mesh.positions.end(), list.positions.begin(), list.positions.end());
    mesh.normals.insert(mesh.normals.end(), list.normals.begin(), list.normals.end());
    m_polygonOpen = true;
}

void S3dParser::polyline(const Line& open) {
    Mesh mesh;
    mesh.kind = Mesh::Kind::Polyline;
    for (;;) {
        Line l = blockLine(open);
        const std::string_view c = l.tokens[0];
        if (c == "E")
            break;
        if (c == "v") {
            requireFields(l, 3);
            mesh.positions.push_back(vec3(l, 1));
        } else if (c == "n") {
            requireFields(l, 3); // polylines are not shaded: the normal has no use
        } else {
            unexpected(l, open);
        }
    }
    if (mesh.positions.size() < 2)
        fail(open.number,
             cat("polyline has ", mesh.positions.size(), " vertices, needs at least 2"));
    m_pendingEdgeTolerance = 0; // a patch's only
    m_result.scene.addMesh(std::move(mesh), m_material, std::exchange(m_pendingName, {}));
}

void S3dParser::triangleMesh(const Line& open) {
    requireAtLeast(open, 2);
    const int nv = wholeNumber(open, 1), nf = wholeNumber(open, 2);
    if (nv < 0 || nf < 0 || static_cast<size_t>(nv) > kMaxMeshVertices ||
        static_cast<size_t>(nf) > 2 * kMaxMeshVertices)
        fail(open.number,
             cat("mesh counts ", nv, " vertices, ", nf,
                 " faces are negative or above the limit of ", kMaxMeshVertices, " vertices"));
    Mesh mesh;
    mesh.kind = Mesh::Kind::Triangles;
    std::optional<glm::dvec3> pendingNormal;
    for (;;) {
        Line l = blockLine(open);
        const std::string_view c = l.tokens[0];
        const auto vertices = static_cast<int>(mesh.positions.size());
        if (c == "E")
            break;
        if (c == "n" || c == "v") {
            if (vertices == nv)
                fail(l.number, cat("more than the ", nv, " vertices the 'M' header announces"));
            requireFields(l, 3);
            if (c == "n") {
                pendingNormal = vec3(l, 1);
                continue;
            }
            if (vertices > 0 && mesh.normals.empty() == pendingNormal.has_value())
                fail(l.number, "vertex without an 'n' normal in a mesh whose other vertices have "
                               "one (or the reverse): give every vertex a normal or none");
            mesh.positions.push_back(vec3(l, 1));
            if (pendingNormal)
                mesh.normals.push_back(*pendingNormal);
            pendingNormal.reset();
        } else if (c == "f") {
            if (vertices != nv)
                fail(l.number, cat("face before all ", nv, " vertices (", vertices, " so far)"));
            if (static_cast<int>(mesh.faceSizes.size()) == nf)
                fail(l.number, cat("more than the ", nf, " faces the 'M' header announces"));
            requireFields(l, 3);
            for (size_t k = 1; k <= 3; ++k) {
                const int idx = wholeNumber(l, k);
                if (idx < 0 || idx >= nv)
                    fail(l.number,
                         cat("face index ", idx, " (field ", k, ") is out of range 0..", nv - 1));
                mesh.faceIndices.push_back(static_cast<uint32_t>(idx));
            }
            mesh.faceSizes.push_back(3);
        } else {
            unexpected(l, open);
        }
    }
    if (static_cast<int>(mesh.positions.size()) != nv)
        fail(open.number,
             cat("mesh has ", mesh.positions.size(), " vertices, the header says ", nv));
    if (static_cast<int>(mesh.faceSizes.size()) != nf)
        fail(open.number, cat("mesh has ", mesh.faceSizes.size(), " faces, the header says ", nf));
    m_pendingEdgeTolerance = 0; // a patch's only
    m_result.scene.addMesh(std::move(mesh), m_material, std::exchange(m_pendingName, {}));
}

void S3dParser::skipBlock(const Line& open) {
    for (;;) {
        Line l = blockLine(open);
        if (l.tokens[0] == "E")
            return;
    }
}

S3dReadResult S3dParser::parse() {
    if (textSize() > kMaxFileSize)
        fail(1, cat("file is ", textSize(), " bytes, the limit is ", kMaxFileSize));
    Line l;
    while (next(l)) {
        const std::string_view c = l.tokens[0];
        const bool polygonBefore = m_polygonOpen;
        m_polygonOpen = false;
        if (c == "d" || c == "s" || c == "g" || c == "r") {
            material(l);
            m_polygonOpen = polygonBefore; // a P after this extends only if the material matches
        } else if (c == "a") {
            const glm::dvec3 a = (requireFields(l, 3), vec3(l, 1));
            if (a.x < 0 || a.y < 0 || a.z < 0)
                fail(l.number, "ambient colour must not be negative");
            m_result.scene.ambient = a;
        } else if (c == "l") {
            requireFields(l, 6);
            PointLight light{vec3(l, 1), vec3(l, 4)};
            if (light.color.x < 0 || light.color.y < 0 || light.color.z < 0)
                fail(l.number, "light colour must not be negative");
            m_result.scene.lights.push_back(light);
        } else if (c == "C") {
            camera(l);
        } else if (c == "P") {
            m_polygonOpen = polygonBefore;
            polygon(l);
        } else if (c == "L") {
            polyline(l);
        } else if (c == "M") {
            triangleMesh(l);
        } else if (c == "T") {
            patch(l);
        } else if (c == "N") {
            curve(l);
        } else if (c == "B") {
            warn(l.number, "triangular Bezier patch ('B' block) is not supported; block skipped");
            skipBlock(l);
        } else if (c == "E") {
            fail(l.number, "'E' without an open block");
        } else if (c == "v" || c == "n" || c == "f" || c == "k" || c == "c") {
            fail(l.number, cat("'", c, "' outside a block"));
        } else {
            fail(l.number, cat("unknown command '", c, "'"));
        }
    }
    if (m_renderSize)
        m_result.scene.renderSize = ImageSize{m_renderSize->first, m_renderSize->second};
    return std::move(m_result);
}

} // namespace detail

std::string normalizedName(std::string_view name) {
    std::string clean(name);
    for (char& c : clean)
        if (static_cast<unsigned char>(c) < 0x20)
            c = ' ';
    const size_t b = clean.find_first_not_of(' '), e = clean.find_last_not_of(' ');
    return b == std::string::npos ? std::string() : clean.substr(b, e - b + 1);
}

S3dReadResult readS3d(std::string_view text, const std::string& fileName) {
    return detail::S3dParser(text, fileName).parse();
}

S3dReadResult readS3dFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error::io("cannot open the file for reading", path);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad())
        throw Error::io("reading the file failed", path);
    return readS3d(buffer.str(), path);
}

} // namespace core
