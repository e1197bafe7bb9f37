#include "Commands.h"

#include "Arguments.h"

#include "patchwork/core/S3dReader.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <string>

namespace cli {

namespace {

const char* kindName(core::Mesh::Kind kind) {
    switch (kind) {
    case core::Mesh::Kind::Polygons:
        return "polygons";
    case core::Mesh::Kind::Triangles:
        return "triangle mesh";
    case core::Mesh::Kind::Polyline:
        return "polyline";
    }
    return "?";
}

QJsonArray vec(const glm::dvec3& v) {
    return {v.x, v.y, v.z};
}

QJsonObject toJson(const core::Scene& scene, const QString& path) {
    QJsonObject root;
    root["file"] = path;
    QJsonArray patches;
    for (size_t i = 0; i < scene.patches.size(); ++i) {
        const auto& p = scene.patches[i];
        const auto& s = p.surface;
        QJsonObject o;
        o["index"] = static_cast<int>(i);
        o["name"] = QString::fromStdString(p.name);
        o["degree"] = QJsonArray{s.degree(core::ParamDir::U), s.degree(core::ParamDir::V)};
        o["controlPoints"] = QJsonArray{s.count(core::ParamDir::U), s.count(core::ParamDir::V)};
        o["rational"] = s.isRational();
        const auto [u0, u1] = s.domain(core::ParamDir::U);
        const auto [v0, v1] = s.domain(core::ParamDir::V);
        o["domain"] = QJsonArray{u0, u1, v0, v1};
        for (auto dir : {core::ParamDir::U, core::ParamDir::V}) {
            QJsonArray k;
            for (double t : s.knots(dir))
                k.append(t);
            o[dir == core::ParamDir::U ? "knotsU" : "knotsV"] = k;
        }
        o["diffuse"] = vec(p.material.diffuse);
        patches.append(o);
    }
    root["patches"] = patches;
    QJsonArray meshes;
    for (const auto& m : scene.meshes) {
        QJsonObject o;
        o["name"] = QString::fromStdString(m.name);
        o["kind"] = kindName(m.mesh.kind);
        o["vertices"] = static_cast<qint64>(m.mesh.positions.size());
        o["faces"] = static_cast<qint64>(m.mesh.faceSizes.size());
        o["normals"] = !m.mesh.normals.empty();
        meshes.append(o);
    }
    root["meshes"] = meshes;
    QJsonArray curves;
    for (const auto& c : scene.curves) {
        const auto [t0, t1] = c.curve.domain();
        curves.append(QJsonObject{{"name", QString::fromStdString(c.name)},
                                  {"degree", c.curve.degree()},
                                  {"points", static_cast<qint64>(c.curve.points().size())},
                                  {"rational", c.curve.isRational()},
                                  {"domain", QJsonArray{t0, t1}}});
    }
    root["curves"] = curves;
    if (scene.camera) {
        QJsonObject c;
        c["fovy"] = scene.camera->fovyDegrees;
        c["eye"] = vec(scene.camera->eye);
        c["target"] = vec(scene.camera->target);
        c["up"] = vec(scene.camera->up);
        root["camera"] = c;
    }
    QJsonArray lights;
    for (const auto& l : scene.lights)
        lights.append(QJsonObject{{"position", vec(l.position)}, {"color", vec(l.color)}});
    root["lights"] = lights;
    const core::Bounds b = scene.bounds();
    if (!b.empty())
        root["bounds"] = QJsonArray{vec(b.lo), vec(b.hi)};
    return root;
}

void printText(const core::Scene& scene, const QString& path) {
    std::printf("%s: %zu patch(es), %zu mesh(es), %zu curve(s), %zu light(s), %s\n", qPrintable(path),
                scene.patches.size(), scene.meshes.size(), scene.curves.size(), scene.lights.size(),
                scene.camera ? "camera" : "no camera (framed automatically)");
    for (size_t i = 0; i < scene.patches.size(); ++i) {
        const auto& p = scene.patches[i];
        const auto& s = p.surface;
        const auto [u0, u1] = s.domain(core::ParamDir::U);
        const auto [v0, v1] = s.domain(core::ParamDir::V);
        std::string trims;
        if (!p.trims.empty()) {
            size_t holes = 0;
            for (const auto& loop : p.trims)
                holes += loop.kind == core::TrimLoop::Kind::Hole;
            trims = ", " + std::to_string(p.trims.size()) + " trim loop(s) (" +
                    std::to_string(holes) + " hole(s))";
        }
        std::printf("  patch %zu \"%s\": degree %d x %d, %d x %d control points%s, "
                    "domain [%g, %g] x [%g, %g]%s\n",
                    i, p.name.c_str(), s.degree(core::ParamDir::U), s.degree(core::ParamDir::V),
                    s.count(core::ParamDir::U), s.count(core::ParamDir::V),
                    s.isRational() ? " (rational)" : "", u0, u1, v0, v1, trims.c_str());
    }
    for (const auto& m : scene.meshes)
        std::printf("  %s \"%s\": %zu vertices, %zu faces%s\n", kindName(m.mesh.kind),
                    m.name.c_str(), m.mesh.positions.size(), m.mesh.faceSizes.size(),
                    m.mesh.normals.empty() ? "" : ", with normals");
    for (const auto& c : scene.curves)
        std::printf("  curve \"%s\": degree %d, %zu control points%s, domain [%g, %g]\n", c.name.c_str(),
                    c.curve.degree(), c.curve.points().size(), c.curve.isRational() ? " (rational)" : "",
                    c.curve.domain().first, c.curve.domain().second);
    if (scene.camera)
        std::printf("  camera: eye (%g, %g, %g), target (%g, %g, %g), fovy %g\n",
                    scene.camera->eye.x, scene.camera->eye.y, scene.camera->eye.z,
                    scene.camera->target.x, scene.camera->target.y, scene.camera->target.z,
                    scene.camera->fovyDegrees);
    const core::Bounds b = scene.bounds();
    if (!b.empty())
        std::printf("  bounds: (%g, %g, %g) .. (%g, %g, %g)\n", b.lo.x, b.lo.y, b.lo.z, b.hi.x,
                    b.hi.y, b.hi.z);
}

} // namespace

int runInfo(const QStringList& args) {
    Arguments arguments("info", "Print a summary of a scene: s3d, STEP or IGES.");
    arguments.positional("FILE", "scene to summarise: .s3d, .step/.stp, .iges/.igs or .obj");
    arguments.option({"json", "Print the summary as one JSON object."});
    if (!arguments.parse(args))
        return kSuccess;
    const QString path = arguments.file(0);
    const io::LoadedScene loaded = loadSceneFile(path);
    const core::Scene& scene = loaded.scene;
    if (arguments.isSet("json")) {
        QJsonObject root = toJson(scene, path);
        root["format"] = QString::fromStdString(loaded.format);
        if (!loaded.lengthUnit.empty()) {
            root["lengthUnit"] = QString::fromStdString(loaded.lengthUnit);
            root["sourceFaces"] = static_cast<qint64>(loaded.sourceFaces);
        }
        if (loaded.cad) {
            const io::CadImportReport& cad = *loaded.cad;
            QJsonObject faces;
            faces["read"] = static_cast<qint64>(cad.faces);
            faces["exactPatches"] = static_cast<qint64>(cad.patches);
            faces["healed"] = static_cast<qint64>(cad.healed);
            faces["meshFallbacks"] = static_cast<qint64>(cad.meshFallbacks);
            faces["lost"] = static_cast<qint64>(cad.lost);
            QJsonArray healing;
            for (const std::string& h : cad.healing)
                healing.append(QString::fromStdString(h));
            faces["healing"] = healing;
            root["cadFaces"] = faces;
        }
        std::fputs(QJsonDocument(root).toJson(QJsonDocument::Indented).constData(), stdout);
    } else {
        if (loaded.cad) {
            std::printf("%s\n", loaded.cad->summary().c_str());
            for (const std::string& h : loaded.cad->healing)
                std::printf("  healed: %s\n", h.c_str());
        }
        printText(scene, path);
    }
    return kSuccess;
}

} // namespace cli
