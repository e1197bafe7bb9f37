#include "common/WidgetHelpers.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>

#include <QHeaderView>
#include <QPushButton>
#include <QTableView>

#include <algorithm>

namespace ui {

QTableView* makeTable(QAbstractItemModel* model, QWidget* parent) {
    auto* table = new QTableView(parent);
    table->setModel(model);
    table->verticalHeader()->hide();
    table->horizontalHeader()->setStretchLastSection(true);
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::AnyKeyPressed);
    return table;
}

QColor toColor(const glm::dvec3& c) {
    return QColor::fromRgbF(float(std::clamp(c.x, 0.0, 1.0)), float(std::clamp(c.y, 0.0, 1.0)),
                            float(std::clamp(c.z, 0.0, 1.0)));
}

void paintSwatch(QPushButton* button, const glm::dvec3& c) {
    button->setStyleSheet(
        QStringLiteral("background-color: %1; min-width: 3em;").arg(toColor(c).name()));
}

QDialogButtonBox* addOkCancel(QDialog* dialog, QFormLayout* form) {
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, dialog);
    form->addRow(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
    return buttons;
}

} // namespace ui
