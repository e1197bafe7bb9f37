// patchwork: the editor. Parses arguments, sets up the GL format, opens the window.
#include "patchwork/ui/windows/MainWindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QSurfaceFormat>

int main(int argc, char** argv) {
    // A 3.3 core context for the viewport; must be set before the application exists.
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
    QSurfaceFormat::setDefaultFormat(format);

    QApplication app(argc, argv);
    QApplication::setApplicationName("Patchwork");
    QApplication::setOrganizationName("Patchwork");
    QApplication::setApplicationVersion(PATCHWORK_VERSION);
    QApplication::setWindowIcon(QIcon(":/icons/patchwork-256.png"));
    QGuiApplication::setDesktopFileName("patchwork"); // matches resources/patchwork.desktop

    QCommandLineParser parser;
    parser.setApplicationDescription("Model and ray-trace tensor-product B-spline surfaces.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("FILE", "s3d scene to open", "[FILE.s3d]");
    parser.process(app);

    ui::MainWindow window;
    window.show();
    if (window.offerRecovery()) // a crashed session's unsaved work comes first
        return app.exec();
    if (!parser.positionalArguments().isEmpty())
        window.openFile(parser.positionalArguments().front()); // a bad file: dialog, empty scene
    return app.exec();
}
