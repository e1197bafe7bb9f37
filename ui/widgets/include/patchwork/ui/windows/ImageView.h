#pragma once
// The picture a render window shows, while the film keeps its full size: fitted to the window
// (the default; 1:1 when it fits), or at a zoom the wheel sets about the cursor (100% with 1,
// fit again with F), panned by dragging with the right or middle button. Dragging with the left
// button marks a region of the picture to re-render (Esc clears it).
#include <QImage>
#include <QRect>
#include <QWidget>

#include <optional>

namespace ui {

class ImageView : public QWidget {
    Q_OBJECT
public:
    explicit ImageView(QWidget* parent = nullptr);
    void setImage(const QImage& image);
    QSize sizeHint() const override { return QSize(640, 480); }

    void fitToWindow();
    void setZoom(double zoom); // 1: a film pixel a screen pixel
    double zoom() const;       // as shown (fitted: the fitting scale)
    bool fitted() const { return !m_zoom; }
    // The marked region in film pixels (empty: none), and where a film pixel shows.
    QRect region() const { return m_region; }
    void setRegion(const QRect& region);
    QPointF toWidget(QPointF filmPixel) const;
    QPointF toFilm(QPointF widgetPoint) const;

signals:
    void regionChanged(const QRect& region); // empty: cleared

protected:
    void paintEvent(QPaintEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    QRectF target() const; // where the whole film shows
    QImage m_image;
    std::optional<double> m_zoom; // none: fitted
    QPointF m_centre;             // the film point at the widget's centre when zoomed
    QRect m_region;
    std::optional<QPoint> m_dragStart, m_panStart; // widget points
    QPointF m_panCentre;
};

} // namespace ui
