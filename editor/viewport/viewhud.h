#pragma once

#include <QColor>
#include <QPointF>
#include <QPolygonF>
#include <QSize>
#include <QString>
#include <Qt3DCore/QEntity>

#include <array>

namespace marionette {

class GeometryEntity;
class TexturedQuad;
class ViewCamera;

/// What one view draws over the scene in pixel coordinates (its HUD camera): the view's name
/// in the top-left corner, an axis gizmo in the bottom-left corner turning with the camera, and
/// the name of the hovered joint next to it.
class ViewHud : public Qt3DCore::QEntity
{
    Q_OBJECT

public:
    ViewHud(const QString &title, Qt3DCore::QNode *parent = nullptr);

    void setTitle(const QString &title);
    /// Re-lays out for the view's size and turns the axis gizmo to the camera.
    void update(const ViewCamera &camera, const QSize &viewSize);
    /// Shows `text` next to `pixel` (view coordinates); an empty text hides it.
    void setHoverLabel(const QString &text, const QPointF &pixel);
    /// Draws a tool's shape (rubber band, lasso, brush circle) in view pixels; empty hides it.
    void setToolPath(const QPolygonF &path, bool closed, const QColor &color);
    /// Draws the 3D cursor (a small red and white cross in a ring) at `pixel`; hidden when
    /// `visible` is false.
    void setCursorMark(const QPointF &pixel, bool visible);

private:
    TexturedQuad *m_title;
    GeometryEntity *m_axes;
    std::array<TexturedQuad *, 3> m_axisLetters;
    TexturedQuad *m_hover;
    GeometryEntity *m_toolPath;
    GeometryEntity *m_cursor;
    QString m_hoverText;
    QSize m_viewSize;
};

} // namespace marionette
