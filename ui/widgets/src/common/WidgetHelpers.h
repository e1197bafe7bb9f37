#pragma once
// Small widget helpers the docks share.
#include <QColor>
#include <glm/vec3.hpp>

#include <QAction>
#include <QKeySequence>
#include <QMenu>

class QAbstractItemModel;
class QDialog;
class QDialogButtonBox;
class QFormLayout;
class QPushButton;
class QTableView;
class QWidget;

namespace ui {

// A table of a model: rows selected whole, values edited by double-click or typing.
QTableView* makeTable(QAbstractItemModel* model, QWidget* parent);
QColor toColor(const glm::dvec3& linearRgb);
void paintSwatch(QPushButton* button, const glm::dvec3& colour);

// A menu entry with its shortcut and the tip (as tool and status tip) calling `slot` on
// `receiver`: every menu of the window is built with it.
template <class Receiver, class Slot>
QAction* addMenuAction(QMenu* menu, Receiver* receiver, const QString& text,
                       const QKeySequence& key, const QString& tip, Slot slot) {
    QAction* a = menu->addAction(text);
    a->setShortcut(key);
    a->setToolTip(tip);
    a->setStatusTip(tip);
    QObject::connect(a, &QAction::triggered, receiver, slot);
    return a;
}

// OK and Cancel at the bottom of a dialog's form, wired to accept and reject.
QDialogButtonBox* addOkCancel(QDialog* dialog, QFormLayout* form);

} // namespace ui
