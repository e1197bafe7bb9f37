// patchwork-cli: command-line access to Patchwork's libraries. Only argument dispatch and
// error reporting live here.
#include "Commands.h"

#include "patchwork/core/Error.h"

#include <QCoreApplication>

#include <cstdio>
#include <exception>

namespace {

void printUsage(FILE* out) {
    std::fputs("usage: patchwork-cli COMMAND [ARGS...]\n"
               "\n"
               "Commands:\n"
               "  info FILE [--json]          summary of a scene (.s3d, .step/.stp, .iges/.igs, .obj)\n"
               "  convert IN OUT              read a scene and write it (s3d, STEP, IGES, OBJ)\n"
               "  eval FILE --patch I (--uv U,V | --uv-file F) [--evaluator deboor|basis]\n"
               "                              point and partials of patch I\n"
               "  render FILE -o OUT [--method direct|tessellated|reference] [--evaluator deboor|basis]\n"
               "         [--size WxH] [--spp N] [--threads N] [--tess N] [--flatness F]\n"
               "         [--max-depth D] [--aov AOV.exr] [--shade MODE] [--stats] [--seed S]\n"
               "         [--crop X,Y,W,H | --tile I/N] [--turntable N --frame K]\n"
               "                              ray-trace the scene from its camera\n"
               "  stitch -o OUT TILE...       assemble the crops of a frame (bit for bit)\n"
               "  export FILE -o OUT.(obj|ply|stl|off) [--tess N | --tolerance E] [--patch I]\n"
               "                              write the tessellated surfaces as a mesh\n"
               "  compare FILE --out DIR [--size WxH] [--threads N]\n"
               "                              compare methods and evaluators: images, report\n"
               "  make KIND -o OUT [--from FILE] [...]\n"
               "                              exact primitives (plane, sphere, cylinder, cone, torus)\n"
               "                              and surface tools on curves (extrude, revolve, ruled,\n"
               "                              loft, coons, sweep)\n"
               "  analyze FILE [--json]       continuity (G0, G1, G2) across the edges patches share\n"
               "\n"
               "  --version                   print the version\n"
               "\n"
               "Run 'patchwork-cli COMMAND --help' for the options of a command.\n"
               "Exit status: 0 success, 1 bad input, 2 bad usage.\n",
               out);
}

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName("patchwork-cli");
    QCoreApplication::setApplicationVersion(PATCHWORK_VERSION);
    QStringList args = QCoreApplication::arguments();
    args.removeFirst();
    if (args.isEmpty()) {
        printUsage(stderr);
        return cli::kBadUsage;
    }
    const QString command = args.takeFirst();
    try {
        if (command == "info")
            return cli::runInfo(args);
        if (command == "convert")
            return cli::runConvert(args);
        if (command == "eval")
            return cli::runEval(args);
        if (command == "render")
            return cli::runRender(args);
        if (command == "make")
            return cli::runMake(args);
        if (command == "analyze")
            return cli::runAnalyze(args);
        if (command == "stitch")
            return cli::runStitch(args);
        if (command == "export")
            return cli::runExport(args);
        if (command == "compare")
            return cli::runCompare(args);
        if (command == "--help" || command == "-h" || command == "help") {
            printUsage(stdout);
            return cli::kSuccess;
        }
        if (command == "--version" || command == "-v") {
            std::printf("patchwork-cli %s\n", PATCHWORK_VERSION);
            return cli::kSuccess;
        }
        std::fprintf(stderr, "patchwork-cli: unknown command '%s'\n\n", qPrintable(command));
        printUsage(stderr);
        return cli::kBadUsage;
    } catch (const core::Error& e) {
        // The one place errors become messages and exit codes.
        if (e.kind() == core::ErrorKind::Usage) {
            std::fprintf(stderr, "patchwork-cli %s: %s\n(see 'patchwork-cli %s --help')\n",
                         qPrintable(command), e.what(), qPrintable(command));
            return cli::kBadUsage;
        }
        std::fprintf(stderr, "%s\n", e.what());
        return cli::kBadInput;
    } catch (const std::exception& e) { // out of memory and the like
        std::fprintf(stderr, "patchwork-cli: %s\n", e.what());
        return cli::kBadInput;
    }
}
