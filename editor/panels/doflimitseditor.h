#pragma once

#include "kinematics/doflimits.h"
#include "kinematics/jointtype.h"

#include <Eigen/Core>
#include <QWidget>

#include <array>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QToolButton;

namespace marionette {

class SwingTwistEditor;

/// DOF limits as numbers. A ball joint chooses its mode: Euler box (per axis a minimum and a
/// maximum in degrees, "free" and "lock") or swing-twist (SwingTwistEditor); a hinge has one
/// range, a fixed joint none. Presets (the paper's table, H-Anim ROM defaults) and "mirror to the
/// other side" are asked of the owner (presetRequested(), mirrorRequested()). Emits
/// limitsEdited() when the user finished a valid edit; an impossible one (min > max, beyond
/// ±360°, a swing-twist part SetDofLimitsCommand refuses) is refused with a message under the
/// fields and never emitted.
class DofLimitsEditor : public QWidget
{
    Q_OBJECT

public:
    /// The presets offered (LimitPreset values of model/limitpresets.h).
    enum Preset { PaperTable = 0, HanimRom = 1 };

    explicit DofLimitsEditor(QWidget *parent = nullptr);

    /// Shows `limits` (radians) for a joint of `type`; `boneDirection` (the joint's rest frame)
    /// aims the twist axis when the joint first switches to swing-twist.
    void setLimits(const DofLimits &limits, JointType type,
                   const Eigen::Vector3d &boneDirection = Eigen::Vector3d::UnitY());
    /// The message shown for the last refused edit, empty when none.
    QString errorText() const;
    /// Shows `message` as a refusal (the owner's own checks).
    void showRefusal(const QString &message);

    QDoubleSpinBox *minimumBox(int axis) const { return m_min[axis]; }
    QDoubleSpinBox *maximumBox(int axis) const { return m_max[axis]; }
    QCheckBox *freeBox(int axis) const { return m_free[axis]; }
    QCheckBox *lockBox(int axis) const { return m_lock[axis]; }
    QComboBox *modeBox() const { return m_mode; }
    SwingTwistEditor *swingTwistEditor() const { return m_swingTwist; }
    QToolButton *presetButton() const { return m_presets; }
    QPushButton *mirrorButton() const { return m_mirror; }

Q_SIGNALS:
    /// The user finished a valid edit; `limits` in radians.
    void limitsEdited(const marionette::DofLimits &limits);
    /// Apply preset `preset` (Preset) to this joint, or to every joint the preset knows.
    void presetRequested(int preset, bool allJoints);
    /// Mirror this joint's limits onto its l_/r_ partner.
    void mirrorRequested();

protected:
    void changeEvent(QEvent *event) override;

private:
    void commit();
    /// Emits `limits` when SetDofLimitsCommand accepts them, else shows why.
    void emitChecked(const DofLimits &limits);
    void freeToggled(int axis, bool free);
    void modeChosen();
    void showError(int axis, const QString &message);
    void retranslateUi();

    QLabel *m_modeLabel;
    QComboBox *m_mode;
    QWidget *m_box;
    std::array<QLabel *, 3> m_axisLabel{};
    std::array<QDoubleSpinBox *, 3> m_min{};
    std::array<QDoubleSpinBox *, 3> m_max{};
    std::array<QCheckBox *, 3> m_free{};
    std::array<QCheckBox *, 3> m_lock{};
    QLabel *m_minHeader;
    QLabel *m_maxHeader;
    SwingTwistEditor *m_swingTwist;
    QToolButton *m_presets;
    QPushButton *m_mirror;
    QLabel *m_error;
    std::array<double, 3> m_displayedMin{};
    std::array<double, 3> m_displayedMax{};
    DofLimits m_shown;
    JointType m_type = JointType::Ball;
    Eigen::Vector3d m_bone = Eigen::Vector3d::UnitY();
    bool m_updating = false;
};

} // namespace marionette
