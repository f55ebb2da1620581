#include "swingtwisteditor.h"

#include "kinematics/rotation.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>

namespace marionette {

namespace {

QDoubleSpinBox *angleBox(QWidget *parent, const QString &name, double lo, double hi)
{
    auto *box = new QDoubleSpinBox(parent);
    box->setObjectName(name);
    // Wider than valid so typing too much is refused with a reason, not silently clamped.
    box->setRange(lo, hi);
    box->setDecimals(1);
    box->setSingleStep(5.0);
    box->setSuffix(QStringLiteral("°"));
    box->setKeyboardTracking(false);
    box->setMinimumWidth(box->fontMetrics().horizontalAdvance(QStringLiteral("-360.0°")) + 24);
    box->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    return box;
}

QString vector(const Eigen::Vector3d &v)
{
    return QStringLiteral("(%1, %2, %3)")
        .arg(v.x(), 0, 'f', 2)
        .arg(v.y(), 0, 'f', 2)
        .arg(v.z(), 0, 'f', 2);
}

} // namespace

SwingTwistEditor::SwingTwistEditor(QWidget *parent)
    : QWidget(parent), m_twistLabel(new QLabel(this)),
      m_twistMin(angleBox(this, QStringLiteral("twistMin"), -720.0, 720.0)),
      m_twistMax(angleBox(this, QStringLiteral("twistMax"), -720.0, 720.0)),
      m_twistLock(new QCheckBox(this)), m_swingLock(new QCheckBox(this)), m_axes(new QLabel(this))
{
    auto *grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(m_twistLabel, 0, 0);
    grid->addWidget(m_twistMin, 0, 1);
    grid->addWidget(m_twistMax, 0, 2);
    grid->addWidget(m_twistLock, 0, 3);
    static const char *const names[4] = {"swingPlusU", "swingPlusV", "swingMinusU", "swingMinusV"};
    for (int d = 0; d < 4; ++d) {
        m_swingLabel[d] = new QLabel(this);
        m_swing[d] = angleBox(this, QLatin1String(names[d]), -360.0, 360.0);
        grid->addWidget(m_swingLabel[d], 1 + d / 2, d % 2 == 0 ? 0 : 2);
        grid->addWidget(m_swing[d], 1 + d / 2, d % 2 == 0 ? 1 : 3);
        connect(m_swing[d], &QDoubleSpinBox::editingFinished, this, &SwingTwistEditor::commit);
    }
    grid->addWidget(m_swingLock, 3, 0, 1, 4);
    m_axes->setWordWrap(true);
    m_axes->setEnabled(false);
    grid->addWidget(m_axes, 4, 0, 1, 4);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(3, 1);
    m_twistLock->setObjectName(QStringLiteral("twistLock"));
    m_swingLock->setObjectName(QStringLiteral("swingLock"));
    connect(m_twistMin, &QDoubleSpinBox::editingFinished, this, &SwingTwistEditor::commit);
    connect(m_twistMax, &QDoubleSpinBox::editingFinished, this, &SwingTwistEditor::commit);
    connect(m_twistLock, &QCheckBox::toggled, this, &SwingTwistEditor::commit);
    connect(m_swingLock, &QCheckBox::toggled, this, &SwingTwistEditor::commit);
    retranslateUi();
}

void SwingTwistEditor::retranslateUi()
{
    m_twistLabel->setText(tr("Twist"));
    m_twistLabel->setToolTip(tr("Turn about the bone: minimum and maximum"));
    m_twistLock->setText(tr("Lock"));
    m_swingLock->setText(tr("Lock the swing (the bone keeps its direction)"));
    m_swingLabel[0]->setText(tr("Swing +u"));
    m_swingLabel[1]->setText(tr("Swing +v"));
    m_swingLabel[2]->setText(tr("Swing −u"));
    m_swingLabel[3]->setText(tr("Swing −v"));
    for (QLabel *label : m_swingLabel)
        label->setToolTip(tr("Largest swing of the bone in this direction (0° to 180°)"));
    m_axes->setText(tr("Bone (twist) axis %1, swing axis u %2")
                        .arg(vector(m_shown.twistAxis), vector(m_shown.swingAxis)));
}

void SwingTwistEditor::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void SwingTwistEditor::setLimit(const SwingTwistLimit &limit)
{
    m_updating = true;
    m_shown = limit;
    m_twistMin->setValue(limit.twist.isFree() ? -180.0 : radiansToDegrees(limit.twist.min));
    m_twistMax->setValue(limit.twist.isFree() ? 180.0 : radiansToDegrees(limit.twist.max));
    m_twistLock->setChecked(limit.twistLocked);
    m_swingLock->setChecked(limit.swingLocked);
    for (int d = 0; d < 4; ++d)
        m_swing[d]->setValue(radiansToDegrees(limit.swing[d]));
    m_displayed = {m_twistMin->value(), m_twistMax->value(), m_swing[0]->value(),
                   m_swing[1]->value(), m_swing[2]->value(), m_swing[3]->value()};
    for (QDoubleSpinBox *box : {m_twistMin, m_twistMax})
        box->setEnabled(!limit.twistLocked);
    for (QDoubleSpinBox *box : m_swing)
        box->setEnabled(!limit.swingLocked);
    retranslateUi();
    m_updating = false;
}

void SwingTwistEditor::commit()
{
    if (m_updating)
        return;
    SwingTwistLimit limit = m_shown;
    // A value the user did not touch keeps its exact radians (the boxes round).
    if (m_twistMin->value() != m_displayed[0] || m_twistMax->value() != m_displayed[1]) {
        const double lo = m_twistMin->value(), hi = m_twistMax->value();
        // ±180° is the whole turn a twist can make: that range is "free".
        if (lo <= -180.0 && hi >= 180.0)
            limit.twist = AxisLimit{};
        else
            limit.twist = AxisLimit{degreesToRadians(lo), degreesToRadians(hi)};
    }
    for (int d = 0; d < 4; ++d) {
        if (m_swing[d]->value() != m_displayed[2 + d])
            limit.swing[d] = degreesToRadians(m_swing[d]->value());
    }
    limit.twistLocked = m_twistLock->isChecked();
    limit.swingLocked = m_swingLock->isChecked();
    if (limit == m_shown)
        return;
    Q_EMIT edited(limit);
}

} // namespace marionette
