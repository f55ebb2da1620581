#pragma once

#include "editor/application/editorstate.h"

#include <Eigen/Core>
#include <QPointF>
#include <QSizeF>
#include <Qt>

namespace marionette {

/// A mouse or key event as tools see it: which view, where (pixels and model-space ray), the
/// view's matrices for projecting model points back to the screen, buttons and modifiers.
struct ToolEvent
{
    ViewKind view = ViewKind::Perspective;
    /// Cursor position in the view's own pixel coordinates (origin top-left of that view).
    QPointF position;
    /// The view's size in pixels.
    QSizeF viewSize;
    /// Model-space ray under the cursor (origin on the near plane, unit direction).
    Eigen::Vector3d rayOrigin = Eigen::Vector3d::Zero();
    Eigen::Vector3d rayDirection = -Eigen::Vector3d::UnitZ();
    /// projection · view of the view's camera (model → clip space).
    Eigen::Matrix4d viewProjection = Eigen::Matrix4d::Identity();
    /// True for the orthographic front/side/top views.
    bool orthographic = false;
    Qt::MouseButton button = Qt::NoButton;
    Qt::MouseButtons buttons;
    Qt::KeyboardModifiers modifiers;
    int key = 0;

    /// Projects a model-space point to this view's pixel coordinates.
    QPointF project(const Eigen::Vector3d &point) const;
    /// The point where the ray meets the plane through `pointOnPlane` facing the camera
    /// (for orthographic views: the view plane; used to drag joints).
    Eigen::Vector3d pointOnViewPlane(const Eigen::Vector3d &pointOnPlane) const;
};

} // namespace marionette
