#pragma once

#include "model/commands/setposecommand.h"
#include "model/jointid.h"

#include "kinematics/ikdata.h"
#include "kinematics/ikjob.h"
#include "kinematics/skeleton.h"

#include <Eigen/Core>
#include <QSet>
#include <QString>

#include <memory>
#include <vector>

namespace marionette {

class Rig;

/// What IK drags move and keep: the end effector, the user's pins, the feet, the chain length.
struct IkDragOptions
{
    QSet<JointId> pinned;
    /// Also pin the ankles that are not the effector or above it (so a hand's chain stops below
    /// the pelvis and the figure keeps standing).
    bool pinFeet = true;
    /// Most joints above the effector that move; 0: as far as the pins allow.
    int chainLength = 0;
    /// Clamp every joint to its limits (false: solve as if the chain were free).
    bool respectLimits = true;
};

/// One IK drag of an end effector (IkJob: damped least squares warm-started from the last
/// solution, CCD fallback, limits through DofLimits::project after every iteration). Built from
/// the rig at the press; each solveTo() starts from the previous result, so the chain follows the
/// cursor smoothly.
class IkDrag
{
public:
    /// The outcome of one solve.
    struct Result
    {
        std::vector<JointPose> poses; ///< every joint of the chain, solved angles
        double distance = 0.0;        ///< effector to target, model units
        bool reached = false;         ///< within the solver's tolerance
    };

    /// Prepares a drag of `effector`. False and a translated reason when the joint cannot be
    /// dragged (no parent, every joint above it pinned, the rig does not build).
    bool begin(const Rig &rig, JointId effector, const IkDragOptions &options, QString *error);

    /// Solves for the effector at `target` (model space).
    Result solveTo(const Eigen::Vector3d &target);

    /// The effector's pivot at the press.
    Eigen::Vector3d start() const { return m_start; }
    /// The joints that move, top first.
    const std::vector<JointId> &chain() const { return m_chain; }
    /// The pins in effect (the user's and the feet), rig joints.
    const std::vector<JointId> &pins() const { return m_pins; }

    /// The joints `options` pins for a drag of `effector`: the user's pins (a pin above the
    /// effector ends the chain there) and the feet not above it; never the effector itself.
    static std::vector<JointId> pinsFor(const Rig &rig, JointId effector,
                                        const IkDragOptions &options);
    /// Joints that count as feet for pinFeet: ankles by H-Anim name (talocrural, HAnim 1
    /// "ankle"), else by joint name.
    static bool isFoot(const QString &hanimName, const QString &name);

private:
    std::unique_ptr<Skeleton> m_skeleton;
    IkData m_data;
    std::vector<int> m_pinIndices;
    std::vector<Eigen::Vector3d> m_angles;
    std::vector<JointId> m_ids;
    std::vector<JointId> m_chain;
    std::vector<int> m_chainIndices;
    std::vector<JointId> m_pins;
    int m_effector = -1;
    int m_chainLength = 0;
    double m_tolerance = 1e-4;
    Eigen::Vector3d m_start = Eigen::Vector3d::Zero();
};

} // namespace marionette
