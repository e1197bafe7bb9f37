// patchwork-cli make: the exact primitives and the surface tools, so scripts can build models.
#include "Commands.h"

#include "Arguments.h"

#include "patchwork/core/Text.h"
#include "patchwork/modeling/Primitives.h"
#include "patchwork/modeling/SurfaceTools.h"

#include <glm/trigonometric.hpp>

#include <cctype>
#include <cstdio>
#include <limits>

namespace cli {

namespace {

constexpr double kHuge = 1e12;

glm::dvec3 vector3(const Arguments& a, const QString& name, glm::dvec3 fallback) {
    if (!a.isSet(name))
        return fallback;
    const QStringList parts = a.value(name).split(',');
    bool ok[3] = {false, false, false};
    if (parts.size() == 3) {
        const glm::dvec3 v(parts[0].toDouble(&ok[0]), parts[1].toDouble(&ok[1]), parts[2].toDouble(&ok[2]));
        if (ok[0] && ok[1] && ok[2])
            return v;
    }
    throw core::Error::usage(core::cat("--", name.toStdString(), " takes X,Y,Z (three numbers)"),
                             "--" + name.toStdString());
}

// The curves named by --curve I or --curves I,J,... (0-based, in file order).
std::vector<core::NurbsCurve> pickCurves(const Arguments& a, const core::Scene& scene,
                                         const QString& from, size_t wanted) {
    const QString option = wanted == 1 ? "curve" : "curves";
    if (!a.isSet(option))
        throw core::Error::usage(core::cat("--", option.toStdString(), " is required"),
                                 "--" + option.toStdString());
    std::vector<core::NurbsCurve> out;
    for (const QString& part : a.value(option).split(',')) {
        bool ok = false;
        const int i = part.toInt(&ok);
        if (!ok || i < 0 || size_t(i) >= scene.curves.size())
            throw core::Error::badInput(core::cat("curve '", part.toStdString(), "' does not exist: the file has ",
                                                  scene.curves.size(), " curve(s) (N blocks)"),
                                        from.toStdString(), 0, "--" + option.toStdString());
        out.push_back(scene.curves[size_t(i)].curve);
    }
    if (wanted > 1 && wanted != std::numeric_limits<size_t>::max() && out.size() != wanted)
        throw core::Error::usage(core::cat("--curves takes ", wanted, " curves here, not ", out.size()), "--curves");
    return out;
}

} // namespace

int runMake(const QStringList& args) {
    Arguments a("make",
                "Build a surface and write it, added to --from's scene (else alone), to -o OUT.\n"
                "KIND: plane, sphere, cylinder, cone, torus (exact rational NURBS);\n"
                "extrude, revolve (--curve I), ruled (--curves I,J), loft (--curves I,J,...),\n"
                "coons (--curves BOTTOM,TOP,LEFT,RIGHT), sweep (--curves PROFILE,RAIL; not\n"
                "exact: its deviation is printed) on the N blocks of --from.");
    a.positional("KIND", "what to make");
    a.options({
        {{"o", "output"}, "Scene to write (.s3d, .obj, .step, .igs).", "OUT"},
        {"from", "Scene whose curves the tools use and to which the result is added.", "FILE"},
        {"name", "Name of the new patch.", "NAME"},
        {"centre", "Centre (sphere, torus), base (cylinder, cone) or corner (plane).", "X,Y,Z"},
        {"axis", Arguments::withDefault("Axis direction (cylinder, cone, torus, revolve)", "0,0,1"), "X,Y,Z"},
        {"axis-point", Arguments::withDefault("A point of the axis of revolution", "0,0,0"), "X,Y,Z"},
        {"radius", "Radius (sphere, cylinder; cone at the base).", "R"},
        {"top-radius", "Cone radius at the top (0: pointed).", "R"},
        {"height", "Height (cylinder, cone).", "H"},
        {"major", "Torus radius of the tube's centre line.", "R"},
        {"minor", "Torus tube radius.", "R"},
        {"size", "Plane width and depth (along x and y).", "W,D"},
        {"vector", "Extrusion vector.", "X,Y,Z"},
        {"angle", Arguments::withDefault("Angle of revolution in degrees", "360"), "DEG"},
        {"degree", Arguments::withDefault("Loft degree across the sections", "3"), "N"},
        {"curve", "0-based index of the N block (extrude, revolve).", "I"},
        {"curves", "0-based N block indices (ruled, loft, coons, sweep).", "I,J,..."},
        {"sections", Arguments::withDefault("Profile copies along the rail (sweep)", "4 per rail span, at least 5"), "N"},
    });
    if (!a.parse(args))
        return kSuccess;
    const QString out = a.required("output", "-o OUT");
    if (!io::isWritableSceneFile(out.toStdString()))
        throw core::Error::usage("-o writes .s3d, .obj, .step/.stp or .iges/.igs", "-o");
    const QString from = a.value("from");
    io::LoadedScene loaded;
    if (!from.isEmpty())
        loaded = loadSceneFile(from);
    core::Scene& scene = loaded.scene;
    const std::string kind = a.file(0).toStdString();
    const glm::dvec3 centre = vector3(a, "centre", glm::dvec3(0));
    const glm::dvec3 axis = vector3(a, "axis", glm::dvec3(0, 0, 1));
    auto length = [&](const char* name) { // a required non-negative number
        a.required(name, QString("--") + name);
        return a.number(name, 0, kHuge);
    };
    std::optional<core::BSplineSurface> surface;
    if (kind == "plane") {
        const QStringList s = a.required("size", "--size W,D").split(',');
        bool ok1 = false, ok2 = false;
        const double w = s.size() == 2 ? s[0].toDouble(&ok1) : 0, d = s.size() == 2 ? s[1].toDouble(&ok2) : 0;
        if (!ok1 || !ok2)
            throw core::Error::usage("--size takes W,D (two numbers)", "--size");
        surface = modeling::plane(centre, {w, 0, 0}, {0, d, 0});
    } else if (kind == "sphere") {
        surface = modeling::sphere(centre, length("radius"));
    } else if (kind == "cylinder") {
        surface = modeling::cylinder(centre, axis, length("radius"), length("height"));
    } else if (kind == "cone") {
        surface = modeling::cone(centre, axis, length("radius"), length("top-radius"), length("height"));
    } else if (kind == "torus") {
        surface = modeling::torus(centre, axis, length("major"), length("minor"));
    } else if (kind == "extrude" || kind == "revolve" || kind == "ruled" || kind == "loft" || kind == "coons" ||
               kind == "sweep") {
        if (from.isEmpty())
            throw core::Error::usage(core::cat("make ", kind, " takes its curves from --from FILE"), "--from");
        if (kind == "extrude") {
            surface = modeling::extrude(pickCurves(a, scene, from, 1)[0], vector3(a, "vector", glm::dvec3(0)));
        } else if (kind == "revolve") {
            const double degrees = a.isSet("angle") ? a.number("angle", 1e-9, 360) : 360.0;
            surface = modeling::revolve(pickCurves(a, scene, from, 1)[0],
                                        vector3(a, "axis-point", glm::dvec3(0)), axis, glm::radians(degrees));
        } else if (kind == "ruled") {
            const auto c = pickCurves(a, scene, from, 2);
            surface = modeling::ruled(c[0], c[1]);
        } else if (kind == "loft") {
            const int degree = a.isSet("degree") ? a.integer("degree", 1, core::kMaxDegree) : 3;
            surface = modeling::loft(pickCurves(a, scene, from, std::numeric_limits<size_t>::max()), degree).surface;
        } else if (kind == "sweep") {
            const auto c = pickCurves(a, scene, from, 2);
            const modeling::Sweep swept =
                modeling::sweep(c[0], c[1], a.isSet("sections") ? a.integer("sections", 2, 1000) : 0);
            std::printf("sweep: %d sections, largest deviation from the ideal sweep %.3g\n",
                        swept.sections, swept.maxDeviation);
            surface = swept.surface;
        } else {
            const auto c = pickCurves(a, scene, from, 4);
            surface = modeling::coons(c[0], c[1], c[2], c[3]);
        }
    } else {
        throw core::Error::usage(core::cat("unknown KIND '", kind, "' (see make --help)"), "KIND");
    }
    std::string name = a.isSet("name") ? a.value("name").toStdString() : kind; // "Sphere"
    if (!a.isSet("name"))
        name[0] = char(std::toupper(static_cast<unsigned char>(name[0])));
    const core::BSplineSurface& s = *surface;
    std::printf("%s: degree %d x %d, %d x %d control points%s\n", name.c_str(), s.degree(core::ParamDir::U),
                s.degree(core::ParamDir::V), s.count(core::ParamDir::U), s.count(core::ParamDir::V),
                s.isRational() ? " (rational)" : "");
    scene.addPatch(std::move(*surface), core::Material{}, name);
    io::SceneWriteOptions options;
    options.lengthUnit = loaded.lengthUnit;
    const io::WrittenScene written = io::writeSceneFile(scene, out.toStdString(), options);
    for (const auto& warning : written.warnings)
        std::fprintf(stderr, "warning: %s\n", warning.c_str());
    return kSuccess;
}

} // namespace cli
