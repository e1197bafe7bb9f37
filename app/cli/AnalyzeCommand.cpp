// patchwork-cli analyze: continuity across every pair of coinciding patch edges (G0 gap, G1
// crease angle, G2 jump of the normal curvature across the edge), measured on the exact
// surfaces, as a table or JSON.
#include "Commands.h"

#include "Arguments.h"

#include "patchwork/core/Continuity.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <glm/trigonometric.hpp>

#include <cstdio>

namespace cli {

namespace {
const char* className(int continuity) {
    static const char* names[] = {"none", "G0", "G1", "G2"};
    return names[continuity + 1];
}
} // namespace

int runAnalyze(const QStringList& args) {
    const core::ContinuityTolerances defaults;
    Arguments a("analyze", "Continuity across the edges patches share: gap (G0), crease angle (G1),\n"
                           "jump of the normal curvature across the edge (G2), on the exact surfaces.");
    a.positional("FILE", "scene (.s3d, .step, .igs, .obj)");
    a.options({
        {"json", "Print one JSON object instead of a table."},
        {"match", Arguments::withDefault("Edges closer than this fraction of the scene's size are compared",
                                         QString::number(defaults.match)), "F"},
        {"position", Arguments::withDefault("G0: gap at most this fraction of the scene's size",
                                            QString::number(defaults.position)), "F"},
        {"angle", Arguments::withDefault("G1: crease at most this many degrees",
                                         QString::number(glm::degrees(defaults.angle))), "DEG"},
        {"curvature", Arguments::withDefault("G2: curvature jump at most this fraction of max(|k|, 1 / size)",
                                             QString::number(defaults.curvature)), "F"},
    });
    if (!a.parse(args))
        return kSuccess;
    const QString path = a.file(0);
    const core::Scene scene = loadScene(path);
    core::ContinuityTolerances tol;
    if (a.isSet("match"))
        tol.match = a.number("match", 1e-15, 1);
    if (a.isSet("position"))
        tol.position = a.number("position", 0, 1);
    if (a.isSet("angle"))
        tol.angle = glm::radians(a.number("angle", 0, 180));
    if (a.isSet("curvature"))
        tol.curvature = a.number("curvature", 0, 1e9);
    std::vector<const core::BSplineSurface*> surfaces;
    for (const auto& p : scene.patches)
        surfaces.push_back(&p.surface);
    const auto edges = core::analyzeContinuity(surfaces, tol);
    int counts[4] = {};
    for (const auto& e : edges)
        ++counts[e.continuity + 1];
    auto name = [&](size_t i) { return QString::fromStdString(scene.patches[i].name); };
    if (a.isSet("json")) {
        QJsonArray list;
        for (const auto& e : edges)
            list.append(QJsonObject{{"a", int(e.a)}, {"a_name", name(e.a)}, {"a_edge", QString::fromStdString(core::edgeName(e.edgeA))},
                                    {"b", int(e.b)}, {"b_name", name(e.b)}, {"b_edge", QString::fromStdString(core::edgeName(e.edgeB))},
                                    {"reversed", e.reversed}, {"gap", e.gap}, {"angle_degrees", glm::degrees(e.angle)},
                                    {"curvature_jump", e.curvatureJump},
                                    {"relative_curvature_jump", e.relativeCurvatureJump},
                                    {"continuity", className(e.continuity)}});
        const QJsonObject root{{"file", path}, {"edges", list},
                               {"counts", QJsonObject{{"G2", counts[3]}, {"G1", counts[2]}, {"G0", counts[1]}, {"none", counts[0]}}}};
        std::fputs(QJsonDocument(root).toJson(QJsonDocument::Compact).constData(), stdout);
        std::fputs("\n", stdout);
        return kSuccess;
    }
    std::printf("%zu shared edge(s): %d G2, %d G1, %d G0, %d with a gap\n", edges.size(), counts[3],
                counts[2], counts[1], counts[0]);
    if (!edges.empty())
        std::printf("%-18s %-4s %-18s %-4s %-3s %11s %11s %11s %s\n", "patch", "edge", "patch", "edge",
                    "dir", "gap", "angle deg", "dk across", "class");
    for (const auto& e : edges)
        std::printf("%-18.18s %-4s %-18.18s %-4s %-3s %11.3g %11.3g %11.3g %s\n", name(e.a).toUtf8().constData(),
                    core::edgeName(e.edgeA).c_str(), name(e.b).toUtf8().constData(), core::edgeName(e.edgeB).c_str(),
                    e.reversed ? "<>" : "=", e.gap, glm::degrees(e.angle), e.curvatureJump, className(e.continuity));
    return kSuccess;
}

} // namespace cli
