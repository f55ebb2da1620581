#include "uvcanvas.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>

#include <Eigen/Geometry>

#include <cmath>

namespace marionette {

UvCanvas::UvCanvas(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("uvCanvas"));
    setMinimumSize(160, 160);
    setFocusPolicy(Qt::StrongFocus);
}

void UvCanvas::setImage(const QImage &image)
{
    m_image = image;
    update();
}

void UvCanvas::setTriangles(std::vector<std::array<Eigen::Vector2d, 3>> triangles)
{
    m_triangles = std::move(triangles);
    m_dragging = false;
    update();
}

QRectF UvCanvas::imageRect() const
{
    // The image keeps its aspect ratio, with a margin for UVs just outside [0, 1].
    const QSizeF area = QSizeF(size()) * 0.84;
    QSizeF image = m_image.isNull() ? QSizeF(1, 1) : QSizeF(m_image.size());
    image.scale(area, Qt::KeepAspectRatio);
    return QRectF(QPointF((width() - image.width()) / 2, (height() - image.height()) / 2), image);
}

QPointF UvCanvas::toPixel(const Eigen::Vector2d &uv) const
{
    const QRectF r = imageRect();
    return {r.left() + uv.x() * r.width(), r.top() + uv.y() * r.height()};
}

Eigen::Vector2d UvCanvas::toUv(const QPointF &pixel) const
{
    const QRectF r = imageRect();
    return {(pixel.x() - r.left()) / r.width(), (pixel.y() - r.top()) / r.height()};
}

Eigen::Vector2d UvCanvas::centre() const
{
    Eigen::AlignedBox2d box;
    for (const auto &t : m_triangles) {
        for (const Eigen::Vector2d &uv : t)
            box.extend(uv);
    }
    return box.isEmpty() ? Eigen::Vector2d(0.5, 0.5) : box.center();
}

void UvCanvas::dragTransform(Eigen::Matrix2d *linear, Eigen::Vector2d *translation,
                             double *angle) const
{
    *linear = Eigen::Matrix2d::Identity();
    *translation = Eigen::Vector2d::Zero();
    *angle = 0.0;
    if (!m_dragging)
        return;
    if (m_mode == Mode::Move) {
        *translation = toUv(m_current) - toUv(m_press);
        return;
    }
    const QPointF c = toPixel(centre());
    const QPointF a = m_press - c, b = m_current - c;
    const double la = std::hypot(a.x(), a.y()), lb = std::hypot(b.x(), b.y());
    if (la < 3.0 || lb < 3.0)
        return;
    if (m_mode == Mode::Scale) {
        *linear *= lb / la;
        return;
    }
    // Seen on the image (y down on screen): counter-clockwise is a positive angle with y up.
    *angle = std::atan2(-b.y(), b.x()) - std::atan2(-a.y(), a.x());
    // In (u, t) with t down, a turn seen counter-clockwise is clockwise in the maths sense.
    *linear = Eigen::Rotation2Dd(-*angle).toRotationMatrix();
}

void UvCanvas::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(44, 46, 52));
    const QRectF r = imageRect();
    if (m_image.isNull()) {
        // A checker stands for the missing image.
        const int n = 8;
        for (int i = 0; i < n; ++i) {
            for (int j = 0; j < n; ++j)
                p.fillRect(QRectF(r.left() + i * r.width() / n, r.top() + j * r.height() / n,
                                  r.width() / n, r.height() / n),
                           (i + j) % 2 ? QColor(120, 120, 128) : QColor(160, 160, 168));
        }
    } else {
        p.drawImage(r, m_image);
    }
    p.setPen(QPen(QColor(230, 230, 230, 120), 1, Qt::DashLine));
    p.drawRect(r);

    Eigen::Matrix2d linear;
    Eigen::Vector2d translation;
    double angle = 0.0;
    dragTransform(&linear, &translation, &angle);
    const Eigen::Vector2d c = centre();
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(255, 190, 70), 1.2));
    for (const auto &t : m_triangles) {
        QPointF corners[3];
        for (int k = 0; k < 3; ++k)
            corners[k] = toPixel(linear * (t[k] - c) + c + translation);
        p.drawPolygon(corners, 3);
    }
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 120, 40));
    for (const auto &t : m_triangles) {
        for (int k = 0; k < 3; ++k)
            p.drawEllipse(toPixel(linear * (t[k] - c) + c + translation), 2.5, 2.5);
    }
}

void UvCanvas::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || m_triangles.empty())
        return;
    m_dragging = true;
    m_press = m_current = event->position();
}

void UvCanvas::mouseMoveEvent(QMouseEvent *event)
{
    if (!m_dragging)
        return;
    m_current = event->position();
    update();
}

void UvCanvas::mouseReleaseEvent(QMouseEvent *event)
{
    if (!m_dragging || event->button() != Qt::LeftButton)
        return;
    m_current = event->position();
    Eigen::Matrix2d linear;
    Eigen::Vector2d translation;
    double angle = 0.0;
    dragTransform(&linear, &translation, &angle);
    m_dragging = false;
    update();
    switch (m_mode) {
    case Mode::Move:
        if (!translation.isZero())
            Q_EMIT moved(translation);
        break;
    case Mode::Scale:
        if (linear(0, 0) != 1.0)
            Q_EMIT scaled({linear(0, 0), linear(1, 1)});
        break;
    case Mode::Rotate:
        if (angle != 0.0)
            Q_EMIT rotated(angle);
        break;
    }
}

void UvCanvas::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Escape && m_dragging) {
        m_dragging = false;
        update();
        return;
    }
    QWidget::keyPressEvent(event);
}

} // namespace marionette
