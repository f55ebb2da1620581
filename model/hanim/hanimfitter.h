#pragma once

#include "meshslicer.h"

#include "model/rig.h"

#include <Eigen/Core>
#include <QString>
#include <QStringList>

#include <vector>

namespace marionette {

/// Fits an H-Anim rig to a mesh that is already in the H-Anim frame (placeAtOrigin's second
/// half): the rig is scaled by `scale` about the origin, then each joint centre is moved into the
/// mesh where its limb is, using cross-sections (docs/hanim.md, "Fitting"). Joints are recognised
/// by their H-Anim names (RigJoint::hanimName, 1.1 aliases accepted).
class HanimFitter
{
public:
    HanimFitter(const MeshSlicer &mesh, const Rig &rig, double scale);

    /// Declares the mesh mirror-symmetric across x = 0: fit() then fits the midline and the
    /// left side (starting both sides from the template's left side) and mirrors the left joints
    /// onto their right partners, so that the two sides cannot come out differently.
    void setMirrorSymmetric(bool symmetric) { m_mirror = symmetric; }
    /// Runs the fit (without it, fittedRig() is the scaled rig).
    void fit();
    /// The input rig with its offsets recomputed from the fitted centres.
    Rig fittedRig() const;
    /// Arm angle found on `side` (0 left, 1 right), degrees from hanging down.
    double armAngleDegrees(int side) const { return m_armAngle[side]; }
    QStringList notes() const { return m_notes; }

private:
    enum class Mode { Centre, Inside };
    enum class Role { Midline, Other, Hip, Knee, Ankle, Foot, Shoulder, Elbow, Wrist, Hand };

    struct Joint
    {
        QString name;
        int parent = -1;
        int side = 0; // +1 left, -1 right, 0 midline
        Role role = Role::Other;
        Eigen::Vector3d position = Eigen::Vector3d::Zero();
    };

    int find(Role role, int side) const;
    void shiftDescendants(int joint, const Eigen::Vector3d &delta);
    bool isDescendant(int joint, int ancestor) const;
    /// Moves `p` inside the section through it perpendicular to `axis`: each in-plane axis is
    /// either centred between the walls or kept, but at least 15 % of the width from a wall.
    bool settle(int axis, Eigen::Vector3d *p, Mode u, Mode v, double maxShift) const;
    /// True when `p` is inside a limb-like piece of the section perpendicular to `axis`: every
    /// in-plane wall closer than `radius`.
    bool isTube(int axis, const Eigen::Vector3d &p, double radius) const;
    bool inside(const Eigen::Vector3d &p) const;
    /// Turns the limb below `root` (its chain of joints `chain`) about `root` and `axis` (Z: in
    /// the frontal plane, mirrored by `side`; X: forwards/backwards) to the angle (degrees, away
    /// from the midline) at which the most points along it lie in a limb-like piece of the mesh,
    /// allowing a small sideways offset, which is applied to the limb too (to `root` as well when
    /// `moveRoot`). Returns the angle, NaN if not found.
    double poseLimb(int root, const std::vector<int> &chain, int side, double minDegrees,
                    double maxDegrees, double radius, bool moveRoot,
                    const Eigen::Vector3d &axis = Eigen::Vector3d::UnitZ());
    void fitMidline();
    void fitLeg(int side);
    void fitArm(int side);
    void noteKept(int joint);
    /// Right joints := mirror images of their left partners; named midline joints onto x = 0.
    void mirrorLeftToRight();

    const MeshSlicer &m_mesh;
    Rig m_rig;
    double m_scale;
    std::vector<Joint> m_joints;
    std::vector<Eigen::Matrix3d> m_restWorldRotations;
    double m_armAngle[2] = {0.0, 0.0};
    bool m_mirror = false;
    std::vector<int> m_partner; ///< the same joint on the other side, -1 if none
    QStringList m_notes;
};

} // namespace marionette
