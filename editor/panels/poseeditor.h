#pragma once

#include "kinematics/doflimits.h"
#include "kinematics/jointtype.h"
#include "model/jointid.h"

#include <Eigen/Core>
#include <QWidget>

#include <array>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QSpinBox;

namespace marionette {

class EditorState;

/// The pose of the current joint in the joint inspector: per angle a slider and a field in
/// degrees (a hinge has one, a fixed joint none), the IK pin and the IK chain length. With
/// "Respect limits" on a slider spans the axis's limits. Emits poseEdited() for each change; one
/// slider drag carries one non-zero drag id (SetPoseCommand merges them into one undo step),
/// a typed value or a click on the slider's groove has id 0 (a step of its own).
class PoseEditor : public QWidget
{
    Q_OBJECT

public:
    explicit PoseEditor(EditorState *state, QWidget *parent = nullptr);

    /// Shows the pose `angles` (radians) of `joint` with `limits` and `type`.
    void setPose(JointId joint, const Eigen::Vector3d &angles, const DofLimits &limits,
                 JointType type);

    QSlider *slider(int axis) const { return m_slider[axis]; }
    QDoubleSpinBox *angleBox(int axis) const { return m_box[axis]; }
    QCheckBox *pinBox() const { return m_pin; }
    QSpinBox *chainBox() const { return m_chain; }

Q_SIGNALS:
    /// New pose angles (radians) for the joint shown; `dragId` 0 or the id of a slider drag.
    void poseEdited(const Eigen::Vector3d &angles, int dragId);

protected:
    void changeEvent(QEvent *event) override;

private:
    void sliderMoved(int axis, int value);
    void boxEdited(int axis);
    void updateOptions();
    void updateRanges();
    void retranslateUi();

    EditorState *m_state;
    std::array<QLabel *, 3> m_label{};
    std::array<QSlider *, 3> m_slider{};
    std::array<QDoubleSpinBox *, 3> m_box{};
    QCheckBox *m_pin;
    QLabel *m_chainLabel;
    QSpinBox *m_chain;
    JointId m_joint;
    Eigen::Vector3d m_angles = Eigen::Vector3d::Zero();
    DofLimits m_limits;
    JointType m_type = JointType::Ball;
    int m_dragId = 0;
    bool m_updating = false;
};

} // namespace marionette
