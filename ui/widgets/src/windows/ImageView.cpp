#include "patchwork/ui/windows/ImageView.h"

#include <QPainter>

namespace ui {

void ImageView::setImage(const QImage& image) {
    m_image = image;
    update();
}

void ImageView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), QColor(30, 31, 34));
    if (m_image.isNull())
        return;
    // Fit without distortion; 1:1 when it fits, so pixels can be inspected.
    QSize s = m_image.size();
    if (s.width() > width() || s.height() > height())
        s.scale(size(), Qt::KeepAspectRatio);
    const QRect target(QPoint((width() - s.width()) / 2, (height() - s.height()) / 2), s);
    painter.setRenderHint(QPainter::SmoothPixmapTransform, s != m_image.size());
    painter.drawImage(target, m_image);
}

} // namespace ui
