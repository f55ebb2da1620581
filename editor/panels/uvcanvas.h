#pragma once

#include <Eigen/Core>
#include <QImage>
#include <QPointF>
#include <QWidget>

#include <array>
#include <vector>

namespace marionette {

/// The texture-coordinate editor's drawing: the image fitted into the widget, the selected
/// faces' UV triangles over it, and a drag that moves, scales or rotates them (about the centre
/// of their bounding box) as a preview. The editor commits the drag with dragFinished().
class UvCanvas : public QWidget
{
    Q_OBJECT

public:
    enum class Mode { Move, Scale, Rotate };

    explicit UvCanvas(QWidget *parent = nullptr);

    void setImage(const QImage &image);
    /// UV triangles (u, t per corner; t from the top of the image, as MS3D stores it).
    void setTriangles(std::vector<std::array<Eigen::Vector2d, 3>> triangles);
    void setMode(Mode mode) { m_mode = mode; }
    Mode mode() const { return m_mode; }

    /// Where texture coordinate `uv` shows in the widget (pixels).
    QPointF toPixel(const Eigen::Vector2d &uv) const;
    Eigen::Vector2d toUv(const QPointF &pixel) const;
    /// Centre of the triangles' bounding box in UV space.
    Eigen::Vector2d centre() const;

    QSize sizeHint() const override { return {280, 280}; }

Q_SIGNALS:
    /// A drag ended: move by `delta`, scale by `factors` or rotate by `radians`
    /// (counter-clockwise as seen on the image), depending on the mode.
    void moved(const Eigen::Vector2d &delta);
    void scaled(const Eigen::Vector2d &factors);
    void rotated(double radians);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;

private:
    QRectF imageRect() const;
    /// The drag so far as uv' = A (uv − c) + c + b.
    void dragTransform(Eigen::Matrix2d *linear, Eigen::Vector2d *translation, double *angle) const;

    QImage m_image;
    std::vector<std::array<Eigen::Vector2d, 3>> m_triangles;
    Mode m_mode = Mode::Move;
    bool m_dragging = false;
    QPointF m_press, m_current;
};

} // namespace marionette
