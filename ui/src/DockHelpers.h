#pragma once
// Small widget helpers the docks share.
#include <QColor>
#include <glm/vec3.hpp>

class QAbstractItemModel;
class QPushButton;
class QTableView;
class QWidget;

namespace ui {

// A table of a model: rows selected whole, values edited by double-click or typing.
QTableView* makeTable(QAbstractItemModel* model, QWidget* parent);
QColor toColor(const glm::dvec3& linearRgb);
void paintSwatch(QPushButton* button, const glm::dvec3& colour);

} // namespace ui
