#pragma once
// The picture a render window shows: fitted without distortion, 1:1 when it fits, so pixels
// can be inspected.
#include <QImage>
#include <QWidget>

namespace ui {

class ImageView : public QWidget {
    Q_OBJECT
public:
    using QWidget::QWidget;
    void setImage(const QImage& image);
    QSize sizeHint() const override { return m_image.isNull() ? QSize(640, 480) : m_image.size(); }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    QImage m_image;
};

} // namespace ui
