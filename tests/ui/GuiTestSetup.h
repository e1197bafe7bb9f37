#pragma once
// What every GUI test binary sets before QApplication exists: a GL 3.3 core context with a
// depth buffer (the viewport's shaders), settings and recovery files of its own, not the user's;
// and what every test function does with the main window.
#include "patchwork/editor/Document.h"
#include "patchwork/ui/windows/MainWindow.h"

#include <QAction>
#include <QCoreApplication>
#include <QTest>
#include <QStandardPaths>
#include <QSurfaceFormat>

#include <memory>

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

// A fresh main window at the size the pixel tests assume, shown and exposed.
inline std::unique_ptr<ui::MainWindow> showMainWindow() {
    auto window = std::make_unique<ui::MainWindow>();
    window->resize(1280, 800);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get()))
        qFatal("the main window was never exposed");
    return window;
}

// Closes it without the "unsaved changes" question.
inline void closeMainWindow(std::unique_ptr<ui::MainWindow>& window) {
    window->document()->markClean();
    window.reset();
}

// The window's action whose text (without mnemonics) is `text`; null if there is none.
inline QAction* findAction(const QObject& window, const QString& text) {
    for (QAction* a : window.findChildren<QAction*>())
        if (a->text().remove('&') == text)
            return a;
    return nullptr;
}

} // namespace gui_tests
