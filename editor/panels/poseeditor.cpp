#include "poseeditor.h"

#include "editor/application/editorstate.h"
#include "kinematics/rotation.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>

#include <cmath>

namespace marionette {

namespace {

/// Slider steps per degree.
constexpr int kSteps = 10;

/// Ids of slider drags: unique in the session, so two drags never merge.
int nextDragId()
{
    static int id = 0x50000;
    return ++id;
}

} // namespace

PoseEditor::PoseEditor(EditorState *state, QWidget *parent)
    : QWidget(parent), m_state(state), m_pin(new QCheckBox(this)), m_chainLabel(new QLabel(this)),
      m_chain(new QSpinBox(this))
{
    auto *grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    for (int a = 0; a < 3; ++a) {
        m_label[a] = new QLabel(this);
        m_slider[a] = new QSlider(Qt::Horizontal, this);
        m_slider[a]->setObjectName(QStringLiteral("poseSlider%1").arg(QChar('X' + a)));
        m_slider[a]->setRange(-180 * kSteps, 180 * kSteps);
        m_slider[a]->setSingleStep(kSteps);
        m_slider[a]->setPageStep(15 * kSteps);
        m_box[a] = new QDoubleSpinBox(this);
        m_box[a]->setObjectName(QStringLiteral("poseAngle%1").arg(QChar('X' + a)));
        m_box[a]->setRange(-720.0, 720.0);
        m_box[a]->setDecimals(1);
        m_box[a]->setSingleStep(5.0);
        m_box[a]->setSuffix(QStringLiteral("°"));
        m_box[a]->setKeyboardTracking(false);
        m_box[a]->setMinimumWidth(
            m_box[a]->fontMetrics().horizontalAdvance(QStringLiteral("-360.0°")) + 24);
        grid->addWidget(m_label[a], a, 0);
        grid->addWidget(m_slider[a], a, 1);
        grid->addWidget(m_box[a], a, 2);
        connect(m_slider[a], &QSlider::sliderPressed, this, [this] { m_dragId = nextDragId(); });
        connect(m_slider[a], &QSlider::sliderReleased, this, [this] { m_dragId = 0; });
        connect(m_slider[a], &QSlider::valueChanged, this,
                [this, a](int value) { sliderMoved(a, value); });
        connect(m_box[a], &QDoubleSpinBox::editingFinished, this, [this, a] { boxEdited(a); });
    }
    m_pin->setObjectName(QStringLiteral("posePin"));
    m_chain->setObjectName(QStringLiteral("ikChainLength"));
    m_chain->setRange(0, 64);
    grid->addWidget(m_pin, 3, 0, 1, 3);
    grid->addWidget(m_chainLabel, 4, 0, 1, 2);
    grid->addWidget(m_chain, 4, 2);
    grid->setColumnStretch(1, 1);
    connect(m_pin, &QCheckBox::toggled, this, [this](bool on) {
        if (!m_updating && m_joint.isValid())
            m_state->setJointPinned(m_joint, on);
    });
    connect(m_chain, &QSpinBox::valueChanged, this, [this](int joints) {
        if (!m_updating)
            m_state->setIkChainLength(joints);
    });
    connect(state, &EditorState::poseOptionsChanged, this, [this] {
        updateOptions();
        updateRanges();
    });
    retranslateUi();
}

void PoseEditor::retranslateUi()
{
    const bool hinge = m_type == JointType::Hinge;
    m_label[0]->setText(hinge ? tr("Angle") : tr("X"));
    m_label[1]->setText(tr("Y"));
    m_label[2]->setText(tr("Z"));
    m_pin->setText(tr("Pinned (IK keeps it in place)"));
    m_chainLabel->setText(tr("IK chain length"));
    m_chain->setSpecialValueText(tr("up to a pin"));
    m_chain->setToolTip(tr("How many joints above the dragged one IK may turn"));
    for (int a = 0; a < 3; ++a)
        m_slider[a]->setToolTip(tr("Pose angle in degrees (within the limits while Respect "
                                   "Limits is on)"));
}

void PoseEditor::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void PoseEditor::setPose(JointId joint, const Eigen::Vector3d &angles, const DofLimits &limits,
                         JointType type)
{
    m_updating = true;
    m_joint = joint;
    m_angles = angles;
    m_limits = limits;
    m_type = type;
    const int used = degreesOfFreedom(type);
    for (int a = 0; a < 3; ++a) {
        const bool visible = a < used;
        m_label[a]->setVisible(visible);
        m_slider[a]->setVisible(visible);
        m_box[a]->setVisible(visible);
    }
    updateRanges();
    for (int a = 0; a < used; ++a) {
        const double degrees = radiansToDegrees(angles[a]);
        // A slider being dragged keeps its thumb under the mouse.
        if (!m_slider[a]->isSliderDown())
            m_slider[a]->setValue(int(std::lround(degrees * kSteps)));
        m_box[a]->setValue(degrees);
    }
    updateOptions();
    retranslateUi();
    m_updating = false;
}

void PoseEditor::updateRanges()
{
    const bool was = m_updating;
    m_updating = true;
    const bool box = m_type == JointType::Hinge || m_limits.mode == LimitMode::EulerBox;
    for (int a = 0; a < degreesOfFreedom(m_type); ++a) {
        const AxisLimit &limit = m_limits.axis[a];
        int lo = -180 * kSteps, hi = 180 * kSteps;
        if (m_state->respectLimits() && box && !limit.isFree()) {
            lo = int(std::floor(limit.minDegrees() * kSteps));
            hi = int(std::ceil(limit.maxDegrees() * kSteps));
        }
        if (!m_slider[a]->isSliderDown())
            m_slider[a]->setRange(lo, std::max(hi, lo + 1));
        m_slider[a]->setEnabled(!(box && m_limits.locked[a] && m_state->respectLimits()));
    }
    m_updating = was;
}

void PoseEditor::updateOptions()
{
    const bool was = m_updating;
    m_updating = true;
    m_pin->setChecked(m_joint.isValid() && m_state->isJointPinned(m_joint));
    m_chain->setValue(m_state->ikChainLength());
    m_updating = was;
}

void PoseEditor::sliderMoved(int axis, int value)
{
    if (m_updating)
        return;
    Eigen::Vector3d angles = m_angles;
    angles[axis] = degreesToRadians(double(value) / kSteps);
    m_angles = angles;
    Q_EMIT poseEdited(angles, m_slider[axis]->isSliderDown() ? m_dragId : 0);
}

void PoseEditor::boxEdited(int axis)
{
    if (m_updating)
        return;
    const double degrees = m_box[axis]->value();
    // A field the user did not change keeps the exact angle (the box rounds).
    if (degrees == QString::number(radiansToDegrees(m_angles[axis]), 'f', 1).toDouble())
        return;
    Eigen::Vector3d angles = m_angles;
    angles[axis] = degreesToRadians(degrees);
    Q_EMIT poseEdited(angles, 0);
}

} // namespace marionette
