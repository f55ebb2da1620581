#include "doflimitseditor.h"

#include "swingtwisteditor.h"

#include "model/commands/setdoflimitscommand.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

namespace marionette {

namespace {
constexpr double kDefaultUnfreedDeg = 180.0;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
} // namespace

DofLimitsEditor::DofLimitsEditor(QWidget *parent)
    : QWidget(parent), m_modeLabel(new QLabel(this)), m_mode(new QComboBox(this)),
      m_box(new QWidget(this)), m_minHeader(new QLabel(m_box)), m_maxHeader(new QLabel(m_box)),
      m_swingTwist(new SwingTwistEditor(this)), m_presets(new QToolButton(this)),
      m_mirror(new QPushButton(this)), m_error(new QLabel(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto *modeRow = new QHBoxLayout;
    m_mode->setObjectName(QStringLiteral("limitMode"));
    m_mode->addItem(QString(), int(LimitMode::EulerBox));
    m_mode->addItem(QString(), int(LimitMode::SwingTwist));
    modeRow->addWidget(m_modeLabel);
    modeRow->addWidget(m_mode, 1);
    layout->addLayout(modeRow);

    auto *grid = new QGridLayout(m_box);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(m_minHeader, 0, 1);
    grid->addWidget(m_maxHeader, 0, 2);
    for (int a = 0; a < 3; ++a) {
        m_axisLabel[a] = new QLabel(m_box);
        auto makeBox = [this, a](const char *prefix) {
            auto *box = new QDoubleSpinBox(m_box);
            box->setObjectName(QStringLiteral("%1%2").arg(QLatin1String(prefix), QChar('X' + a)));
            // Wider than valid so typing too much is refused, not clamped.
            box->setRange(-720.0, 720.0);
            box->setDecimals(1);
            box->setSingleStep(5.0);
            box->setSuffix(QStringLiteral("°"));
            box->setKeyboardTracking(false);
            box->setAccelerated(true);
            box->setMinimumWidth(box->fontMetrics().horizontalAdvance(QStringLiteral("-360.0°")) +
                                 24);
            box->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
            connect(box, &QDoubleSpinBox::editingFinished, this, &DofLimitsEditor::commit);
            return box;
        };
        m_min[a] = makeBox("limitMin");
        m_max[a] = makeBox("limitMax");
        m_free[a] = new QCheckBox(m_box);
        m_free[a]->setObjectName(QStringLiteral("limitFree%1").arg(QChar('X' + a)));
        connect(m_free[a], &QCheckBox::toggled, this,
                [this, a](bool free) { freeToggled(a, free); });
        m_lock[a] = new QCheckBox(m_box);
        m_lock[a]->setObjectName(QStringLiteral("limitLock%1").arg(QChar('X' + a)));
        connect(m_lock[a], &QCheckBox::toggled, this, &DofLimitsEditor::commit);
        grid->addWidget(m_axisLabel[a], a + 1, 0);
        grid->addWidget(m_min[a], a + 1, 1);
        grid->addWidget(m_max[a], a + 1, 2);
        grid->addWidget(m_free[a], a + 1, 3);
        grid->addWidget(m_lock[a], a + 1, 4);
    }
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(2, 1);
    layout->addWidget(m_box);
    m_swingTwist->setObjectName(QStringLiteral("swingTwistEditor"));
    layout->addWidget(m_swingTwist);

    auto *buttons = new QHBoxLayout;
    m_presets->setObjectName(QStringLiteral("limitPresets"));
    m_presets->setPopupMode(QToolButton::InstantPopup);
    auto *menu = new QMenu(m_presets);
    for (const auto &[preset, all] : {std::pair{PaperTable, false}, std::pair{PaperTable, true},
                                      std::pair{HanimRom, false}, std::pair{HanimRom, true}}) {
        QAction *action = menu->addAction(QString());
        action->setObjectName(
            QStringLiteral("preset%1%2")
                .arg(preset == PaperTable ? QLatin1String("Paper") : QLatin1String("HanimRom"),
                     all ? QLatin1String("All") : QLatin1String("Joint")));
        connect(action, &QAction::triggered, this,
                [this, preset, all] { Q_EMIT presetRequested(preset, all); });
    }
    m_presets->setMenu(menu);
    m_mirror->setObjectName(QStringLiteral("limitMirror"));
    connect(m_mirror, &QPushButton::clicked, this, &DofLimitsEditor::mirrorRequested);
    buttons->addWidget(m_presets);
    buttons->addWidget(m_mirror);
    buttons->addStretch(1);
    layout->addLayout(buttons);

    m_error->setObjectName(QStringLiteral("limitsError"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #c62828;"));
    m_error->hide();
    layout->addWidget(m_error);

    connect(m_mode, &QComboBox::activated, this, &DofLimitsEditor::modeChosen);
    connect(m_swingTwist, &SwingTwistEditor::edited, this, [this](const SwingTwistLimit &part) {
        DofLimits limits = m_shown;
        limits.swingTwist = part;
        emitChecked(limits);
    });
    retranslateUi();
}

void DofLimitsEditor::retranslateUi()
{
    m_modeLabel->setText(tr("Mode"));
    m_mode->setItemText(0, tr("Euler box (X, Y, Z ranges)"));
    m_mode->setItemText(1, tr("Swing-twist (cone and twist)"));
    m_minHeader->setText(tr("Minimum"));
    m_maxHeader->setText(tr("Maximum"));
    const bool hinge = m_type == JointType::Hinge;
    m_axisLabel[0]->setText(hinge ? tr("Angle") : tr("X"));
    m_axisLabel[1]->setText(tr("Y"));
    m_axisLabel[2]->setText(tr("Z"));
    for (int a = 0; a < 3; ++a) {
        m_free[a]->setText(tr("Free"));
        m_free[a]->setToolTip(tr("No limit on this axis"));
        m_lock[a]->setText(tr("Lock"));
        m_lock[a]->setToolTip(tr("The axis does not move (it holds 0°, or the bound nearest 0°)"));
    }
    m_presets->setText(tr("Presets"));
    m_presets->setToolTip(tr("Limits from the paper's table or the H-Anim range-of-motion data"));
    const QList<QAction *> presets = m_presets->menu()->actions();
    presets[0]->setText(tr("Paper's Table: This Joint"));
    presets[1]->setText(tr("Paper's Table: All Joints"));
    presets[2]->setText(tr("H-Anim ROM Defaults: This Joint"));
    presets[3]->setText(tr("H-Anim ROM Defaults: All Joints"));
    m_mirror->setText(tr("Mirror to Other Side"));
    m_mirror->setToolTip(tr("Give the l_/r_ partner these limits, mirrored across X"));
}

void DofLimitsEditor::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

QString DofLimitsEditor::errorText() const
{
    return m_error->isVisible() ? m_error->text() : QString();
}

void DofLimitsEditor::showRefusal(const QString &message)
{
    showError(-1, message);
}

void DofLimitsEditor::setLimits(const DofLimits &limits, JointType type,
                                const Eigen::Vector3d &boneDirection)
{
    m_updating = true;
    m_shown = limits;
    m_type = type;
    m_bone = boneDirection;
    const bool ball = type == JointType::Ball;
    const bool swingTwist = ball && limits.mode == LimitMode::SwingTwist;
    m_modeLabel->setVisible(ball);
    m_mode->setVisible(ball);
    m_mode->setCurrentIndex(swingTwist ? 1 : 0);
    m_box->setVisible(!swingTwist);
    m_swingTwist->setVisible(swingTwist);
    if (swingTwist)
        m_swingTwist->setLimit(limits.swingTwist);
    const int axes = degreesOfFreedom(type);
    for (int a = 0; a < 3; ++a) {
        const AxisLimit &axis = limits.axis[a];
        const bool used = a < axes;
        m_axisLabel[a]->setVisible(used || type == JointType::Fixed);
        for (QWidget *w : {static_cast<QWidget *>(m_min[a]), static_cast<QWidget *>(m_max[a]),
                           static_cast<QWidget *>(m_free[a]), static_cast<QWidget *>(m_lock[a])}) {
            w->setVisible(used || type == JointType::Fixed);
            w->setEnabled(used);
        }
        m_free[a]->setChecked(axis.isFree());
        m_lock[a]->setChecked(limits.locked[a]);
        m_min[a]->setValue(axis.minDegrees());
        m_max[a]->setValue(axis.maxDegrees());
        // What the boxes show (rounded to their decimals): an edit is a difference from this.
        m_displayedMin[a] = m_min[a]->value();
        m_displayedMax[a] = m_max[a]->value();
        m_min[a]->setEnabled(used && !axis.isFree());
        m_max[a]->setEnabled(used && !axis.isFree());
        m_min[a]->setStyleSheet(QString());
        m_max[a]->setStyleSheet(QString());
    }
    m_presets->setEnabled(type != JointType::Fixed);
    m_mirror->setEnabled(type != JointType::Fixed);
    m_error->hide();
    retranslateUi();
    m_updating = false;
}

void DofLimitsEditor::showError(int axis, const QString &message)
{
    m_error->setText(message);
    m_error->show();
    const QString red = QStringLiteral("QDoubleSpinBox { border: 1px solid #c62828; }");
    if (axis >= 0 && axis < 3) {
        m_min[axis]->setStyleSheet(red);
        m_max[axis]->setStyleSheet(red);
    }
}

void DofLimitsEditor::freeToggled(int axis, bool free)
{
    if (m_updating)
        return;
    m_updating = true;
    if (free) {
        m_min[axis]->setValue(-360.0);
        m_max[axis]->setValue(360.0);
    } else {
        m_min[axis]->setValue(-kDefaultUnfreedDeg);
        m_max[axis]->setValue(kDefaultUnfreedDeg);
    }
    m_min[axis]->setEnabled(!free);
    m_max[axis]->setEnabled(!free);
    m_updating = false;
    commit();
}

void DofLimitsEditor::modeChosen()
{
    if (m_updating)
        return;
    DofLimits limits = m_shown;
    limits.mode = LimitMode(m_mode->currentData().toInt());
    // A joint switched to swing-twist for the first time twists about its bone.
    if (limits.mode == LimitMode::SwingTwist && limits.swingTwist == SwingTwistLimit{} &&
        m_bone.norm() > 1e-9)
        limits.swingTwist = SwingTwistLimit::aroundAxis(m_bone.normalized());
    emitChecked(limits);
}

void DofLimitsEditor::emitChecked(const DofLimits &limits)
{
    const QString problem = SetDofLimitsCommand::validate(limits);
    if (!problem.isEmpty()) {
        showError(-1, problem);
        return;
    }
    m_error->hide();
    if (limits != m_shown)
        Q_EMIT limitsEdited(limits);
}

void DofLimitsEditor::commit()
{
    if (m_updating)
        return;
    DofLimits limits = m_shown;
    const int axes = degreesOfFreedom(m_type);
    for (int a = 0; a < axes; ++a) {
        const double minDeg = m_min[a]->value();
        const double maxDeg = m_max[a]->value();
        const QString problem = SetDofLimitsCommand::validateDegrees(a, minDeg, maxDeg);
        if (!problem.isEmpty()) {
            // Refused: say why next to the fields, keep what the user typed so it can be fixed.
            showError(a, problem);
            return;
        }
        m_min[a]->setStyleSheet(QString());
        m_max[a]->setStyleSheet(QString());
        limits.locked[a] = m_lock[a]->isChecked();
        if (m_free[a]->isChecked()) {
            limits.axis[a] = AxisLimit{};
            continue;
        }
        // A value the user did not touch keeps its exact radians (the boxes round).
        if (minDeg != m_displayedMin[a])
            limits.axis[a].min = minDeg * kDegToRad;
        if (maxDeg != m_displayedMax[a])
            limits.axis[a].max = maxDeg * kDegToRad;
    }
    emitChecked(limits);
}

} // namespace marionette
