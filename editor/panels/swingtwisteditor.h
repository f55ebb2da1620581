#pragma once

#include "kinematics/swingtwistlimit.h"

#include <QWidget>

#include <array>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;

namespace marionette {

/// The swing-twist part of a ball joint's limits (Baerlocher & Boulic): the twist range about
/// the bone and its lock, the four swing half-angles towards +u, +v, −u, −v and the swing lock,
/// in degrees. The axes are shown, not edited (they follow the bone). Emits edited() with the
/// whole part after each finished edit; checking it is the caller's job (SetDofLimitsCommand).
class SwingTwistEditor : public QWidget
{
    Q_OBJECT

public:
    explicit SwingTwistEditor(QWidget *parent = nullptr);

    void setLimit(const SwingTwistLimit &limit);

    QDoubleSpinBox *twistMinimumBox() const { return m_twistMin; }
    QDoubleSpinBox *twistMaximumBox() const { return m_twistMax; }
    QDoubleSpinBox *swingBox(int direction) const { return m_swing[direction]; }
    QCheckBox *twistLockBox() const { return m_twistLock; }
    QCheckBox *swingLockBox() const { return m_swingLock; }

Q_SIGNALS:
    void edited(const marionette::SwingTwistLimit &limit);

protected:
    void changeEvent(QEvent *event) override;

private:
    void commit();
    void retranslateUi();

    QLabel *m_twistLabel;
    QDoubleSpinBox *m_twistMin;
    QDoubleSpinBox *m_twistMax;
    QCheckBox *m_twistLock;
    std::array<QLabel *, 4> m_swingLabel{};
    std::array<QDoubleSpinBox *, 4> m_swing{};
    QCheckBox *m_swingLock;
    QLabel *m_axes;
    SwingTwistLimit m_shown;
    std::array<double, 6> m_displayed{}; // twist min, max, swing ×4 as shown (degrees)
    bool m_updating = false;
};

} // namespace marionette
