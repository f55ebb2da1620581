#pragma once

#include "model/jointid.h"

#include <Eigen/Core>
#include <QColor>
#include <Qt3DCore/QEntity>

#include <vector>

namespace Qt3DRender {
class QLayer;
}

namespace marionette {

class GeometryEntity;
class Rig;

/// The skeleton as drawn: a sphere per joint (radius sized to the model) and an octahedral bone
/// from each joint to each child, at the joints' posed world positions, in one lit mesh with
/// per-vertex colours (one draw call however many joints). Colours: the joint's own colour
/// (RigJoint::color when hasColor) or the default blue, orange when selected (with the bones
/// leaving it), lightened when hovered.
class SkeletonEntity : public Qt3DCore::QEntity
{
    Q_OBJECT

public:
    /// Highlight of selected joints.
    static QColor selectionColor() { return QColor(255, 140, 20); }
    static QColor defaultJointColor() { return QColor(82, 153, 250); }
    static QColor boneColor() { return QColor(200, 205, 218); }

    SkeletonEntity(Qt3DRender::QLayer *layer, Qt3DCore::QNode *parent = nullptr);

    /// Rebuilds the geometry from the rig's posed joints.
    void update(const Rig &rig, const std::vector<JointId> &selection, JointId hovered,
                double jointRadius);
    void setSkeletonVisible(bool visible);

private:
    GeometryEntity *m_geometry;
    bool m_visible = true;
    bool m_empty = true;
};

} // namespace marionette
