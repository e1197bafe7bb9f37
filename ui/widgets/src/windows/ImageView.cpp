#include "patchwork/ui/windows/ImageView.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace ui {

ImageView::ImageView(QWidget* parent) : QWidget(parent) {
    setFocusPolicy(Qt::StrongFocus); // F, 1 and Esc
    setMouseTracking(false);
    setToolTip(tr("Wheel: zoom; right or middle drag: pan; F: fit; 1: 100%; "
                  "drag: a region to re-render; Esc: the whole frame"));
}

void ImageView::setImage(const QImage& image) {
    if (image.size() != m_image.size() && !m_image.isNull())
        m_region = {}; // a region of another frame size means nothing here
    m_image = image;
    update();
}

QRectF ImageView::target() const {
    const QSizeF film = m_image.size();
    if (film.isEmpty())
        return {};
    if (!m_zoom) { // fitted without distortion; 1:1 when it fits, so pixels can be inspected
        QSizeF s = film;
        if (s.width() > width() || s.height() > height())
            s.scale(size(), Qt::KeepAspectRatio);
        return {QPointF((width() - s.width()) / 2, (height() - s.height()) / 2), s};
    }
    const QSizeF s = film * *m_zoom;
    return {QPointF(width() / 2.0 - m_centre.x() * *m_zoom, height() / 2.0 - m_centre.y() * *m_zoom), s};
}

double ImageView::zoom() const {
    return m_zoom ? *m_zoom : (m_image.isNull() ? 1.0 : target().width() / m_image.width());
}

void ImageView::fitToWindow() {
    m_zoom.reset();
    update();
}

void ImageView::setZoom(double zoom) {
    const QPointF centre = toFilm(QPointF(width() / 2.0, height() / 2.0));
    m_zoom = std::clamp(zoom, 1.0 / 64, 64.0);
    m_centre = centre;
    update();
}

QPointF ImageView::toWidget(QPointF filmPixel) const {
    const QRectF t = target();
    return t.topLeft() + filmPixel * (m_image.isNull() ? 1.0 : t.width() / m_image.width());
}

QPointF ImageView::toFilm(QPointF widgetPoint) const {
    const QRectF t = target();
    return (widgetPoint - t.topLeft()) / (m_image.isNull() ? 1.0 : t.width() / m_image.width());
}

void ImageView::setRegion(const QRect& region) {
    const QRect clipped = region.normalized() & QRect(QPoint(0, 0), m_image.size());
    if (clipped == m_region)
        return;
    m_region = clipped;
    update();
    emit regionChanged(m_region);
}

void ImageView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), QColor(30, 31, 34));
    if (m_image.isNull())
        return;
    const QRectF t = target();
    // Magnified: pixels stay square blocks, to be inspected; reduced: smoothed.
    painter.setRenderHint(QPainter::SmoothPixmapTransform, t.width() < m_image.width());
    painter.drawImage(t, m_image);
    QRect marked = m_region;
    if (m_dragStart) { // the region being dragged
        const QPoint now = mapFromGlobal(QCursor::pos());
        marked = QRect(toFilm(*m_dragStart).toPoint(), toFilm(now).toPoint()).normalized();
    }
    if (!marked.isEmpty()) {
        const QRectF r(toWidget(marked.topLeft()), toWidget(marked.bottomRight() + QPoint(1, 1)));
        painter.setPen(QPen(QColor(255, 200, 60), 1, Qt::DashLine));
        painter.setBrush(Qt::NoBrush);
        painter.drawRect(r.adjusted(-0.5, -0.5, 0.5, 0.5));
    }
}

void ImageView::wheelEvent(QWheelEvent* event) {
    if (m_image.isNull())
        return;
    // About the cursor: the film point under it stays under it.
    const QPointF at = event->position();
    const QPointF film = toFilm(at);
    const double factor = std::pow(2.0, event->angleDelta().y() / 480.0);
    const double zoom = std::clamp(this->zoom() * factor, 1.0 / 64, 64.0);
    m_zoom = zoom;
    m_centre = film - (at - QPointF(width() / 2.0, height() / 2.0)) / zoom;
    update();
    event->accept();
}

void ImageView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton && !m_image.isNull()) {
        m_dragStart = event->position().toPoint();
    } else if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
        if (!m_zoom) { // panning a fitted picture starts from the fit
            m_centre = toFilm(QPointF(width() / 2.0, height() / 2.0));
            m_zoom = zoom();
        }
        m_panStart = event->position().toPoint();
        m_panCentre = m_centre;
    }
}

void ImageView::mouseMoveEvent(QMouseEvent* event) {
    if (m_panStart && m_zoom) {
        m_centre = m_panCentre - QPointF(event->position().toPoint() - *m_panStart) / *m_zoom;
        update();
    } else if (m_dragStart) {
        update();
    }
}

void ImageView::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton && m_dragStart) {
        const QPointF a = toFilm(*m_dragStart), b = toFilm(event->position());
        m_dragStart.reset();
        // Whole film pixels the drag covers; a click (no area) clears.
        const QRect r(QPoint(int(std::floor(std::min(a.x(), b.x()))), int(std::floor(std::min(a.y(), b.y())))),
                      QPoint(int(std::ceil(std::max(a.x(), b.x()))) - 1, int(std::ceil(std::max(a.y(), b.y()))) - 1));
        setRegion((std::abs(a.x() - b.x()) < 2 || std::abs(a.y() - b.y()) < 2) ? QRect() : r);
        update();
    } else {
        m_panStart.reset();
    }
}

void ImageView::keyPressEvent(QKeyEvent* event) {
    switch (event->key()) {
    case Qt::Key_Escape:
        setRegion({});
        break;
    case Qt::Key_F:
        fitToWindow();
        break;
    case Qt::Key_1:
        setZoom(1.0);
        break;
    default:
        QWidget::keyPressEvent(event);
    }
}

} // namespace ui
