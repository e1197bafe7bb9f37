#pragma once
// What every GUI test binary sets before QApplication exists: a GL 3.3 core context with a
// depth buffer (the viewport's shaders), settings and recovery files of its own, not the user's.
#include <QCoreApplication>
#include <QStandardPaths>
#include <QSurfaceFormat>

namespace gui_tests {

inline void setUpApplication() {
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(format);
    QCoreApplication::setOrganizationName("PatchworkTests");
    QStandardPaths::setTestModeEnabled(true);
}

} // namespace gui_tests
