#pragma once

#include "kinematics/doflimits.h"
#include "kinematics/jointtype.h"

#include <QWidget>

#include <array>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;

namespace marionette {

/// DOF limits as numbers: per axis a minimum and a maximum in degrees and a "free" box.
/// Emits limitsEdited() when the user finished an edit that is valid; an impossible range
/// (min > max, beyond ±360°) is refused with a message under the fields and never emitted.
class DofLimitsEditor : public QWidget
{
    Q_OBJECT

public:
    explicit DofLimitsEditor(QWidget *parent = nullptr);

    /// Shows `limits` (radians) for a joint of `type` (a hinge shows one angle, fixed none).
    void setLimits(const DofLimits &limits, JointType type);
    /// The message shown for the last refused edit, empty when none.
    QString errorText() const;

    QDoubleSpinBox *minimumBox(int axis) const { return m_min[axis]; }
    QDoubleSpinBox *maximumBox(int axis) const { return m_max[axis]; }
    QCheckBox *freeBox(int axis) const { return m_free[axis]; }

Q_SIGNALS:
    /// The user finished a valid edit; `limits` in radians.
    void limitsEdited(const marionette::DofLimits &limits);

protected:
    void changeEvent(QEvent *event) override;

private:
    void commit();
    void freeToggled(int axis, bool free);
    void showError(int axis, const QString &message);
    void retranslateUi();

    std::array<QLabel *, 3> m_axisLabel{};
    std::array<QDoubleSpinBox *, 3> m_min{};
    std::array<QDoubleSpinBox *, 3> m_max{};
    std::array<QCheckBox *, 3> m_free{};
    QLabel *m_minHeader;
    QLabel *m_maxHeader;
    QLabel *m_error;
    std::array<double, 3> m_displayedMin{};
    std::array<double, 3> m_displayedMax{};
    DofLimits m_shown;
    JointType m_type = JointType::Ball;
    bool m_updating = false;
};

} // namespace marionette
