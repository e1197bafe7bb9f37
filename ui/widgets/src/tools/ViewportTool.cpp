#include "patchwork/ui/tools/ViewportTool.h"

#include <QCoreApplication>

namespace ui {

QString toolText(const char* text, int n) {
    return QCoreApplication::translate("ui::ViewportTool", text, nullptr, n);
}

} // namespace ui
