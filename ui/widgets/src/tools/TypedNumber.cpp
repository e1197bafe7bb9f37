#include "patchwork/ui/tools/TypedNumber.h"

#include "patchwork/ui/tools/ViewportTool.h"

#include <QKeyEvent>

namespace ui {

TypedNumber::Outcome TypedNumber::feed(const QKeyEvent* event) {
    if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter)
        return m_text.isEmpty() ? Outcome::NotMine : Outcome::Enter;
    if (event->key() == Qt::Key_Backspace) {
        m_text.chop(1);
        return Outcome::Edited;
    }
    const QString text = event->text();
    if (text.size() == 1 && (text[0].isDigit() || text == "." || text == "-" || text == "e")) {
        m_text += text;
        return Outcome::Edited;
    }
    return Outcome::NotMine;
}

QString TypedNumber::prompt() const {
    return toolText("Distance: %1 (Enter moves exactly that far, Esc cancels)").arg(m_text);
}

} // namespace ui
