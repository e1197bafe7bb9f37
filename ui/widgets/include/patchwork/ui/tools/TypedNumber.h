#pragma once
// A number typed during a drag ("1.5", "-90", "2e-3"): digits, '.', '-', 'e' and Backspace
// build it, Enter asks for it to be applied. The point drag and the gizmo's handles share it.
#include <QString>

class QKeyEvent;

namespace ui {

class TypedNumber {
public:
    enum class Outcome { NotMine, Edited, Enter };
    // Enter with nothing typed is not the number's: the key goes on to others.
    Outcome feed(const QKeyEvent* event);
    const QString& text() const { return m_text; }
    // What the status bar says while a number is typed.
    QString prompt() const;
    void clear() { m_text.clear(); }

private:
    QString m_text;
};

} // namespace ui
