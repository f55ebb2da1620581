#include "doflimitseditor.h"

#include "model/commands/setdoflimitscommand.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>

namespace marionette {

namespace {
constexpr double kDefaultUnfreedDeg = 180.0;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
} // namespace

DofLimitsEditor::DofLimitsEditor(QWidget *parent)
    : QWidget(parent), m_minHeader(new QLabel(this)), m_maxHeader(new QLabel(this)),
      m_error(new QLabel(this))
{
    auto *grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(m_minHeader, 0, 1);
    grid->addWidget(m_maxHeader, 0, 2);
    for (int a = 0; a < 3; ++a) {
        m_axisLabel[a] = new QLabel(this);
        auto makeBox = [this, a](const char *prefix) {
            auto *box = new QDoubleSpinBox(this);
            box->setObjectName(QStringLiteral("%1%2").arg(QLatin1String(prefix), QChar('X' + a)));
            box->setRange(-720.0,
                          720.0); // wider than valid so typing too much is refused, not clamped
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
        m_free[a] = new QCheckBox(this);
        m_free[a]->setObjectName(QStringLiteral("limitFree%1").arg(QChar('X' + a)));
        connect(m_free[a], &QCheckBox::toggled, this,
                [this, a](bool free) { freeToggled(a, free); });
        grid->addWidget(m_axisLabel[a], a + 1, 0);
        grid->addWidget(m_min[a], a + 1, 1);
        grid->addWidget(m_max[a], a + 1, 2);
        grid->addWidget(m_free[a], a + 1, 3);
    }
    m_error->setObjectName(QStringLiteral("limitsError"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #c62828;"));
    m_error->hide();
    grid->addWidget(m_error, 4, 0, 1, 4);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(2, 1);
    retranslateUi();
}

void DofLimitsEditor::retranslateUi()
{
    m_minHeader->setText(tr("Minimum"));
    m_maxHeader->setText(tr("Maximum"));
    const bool hinge = m_type == JointType::Hinge;
    m_axisLabel[0]->setText(hinge ? tr("Angle") : tr("X"));
    m_axisLabel[1]->setText(tr("Y"));
    m_axisLabel[2]->setText(tr("Z"));
    for (int a = 0; a < 3; ++a) {
        m_free[a]->setText(tr("Free"));
        m_free[a]->setToolTip(tr("No limit on this axis"));
    }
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

void DofLimitsEditor::setLimits(const DofLimits &limits, JointType type)
{
    m_updating = true;
    m_shown = limits;
    m_type = type;
    const int axes = degreesOfFreedom(type);
    for (int a = 0; a < 3; ++a) {
        const AxisLimit &axis = limits.axis[a];
        const bool used = a < axes;
        m_axisLabel[a]->setVisible(used || type == JointType::Fixed);
        for (QWidget *w : {static_cast<QWidget *>(m_min[a]), static_cast<QWidget *>(m_max[a]),
                           static_cast<QWidget *>(m_free[a])}) {
            w->setVisible(used || type == JointType::Fixed);
            w->setEnabled(used);
        }
        m_free[a]->setChecked(axis.isFree());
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
    m_error->hide();
    if (limits == m_shown)
        return;
    Q_EMIT limitsEdited(limits);
}

} // namespace marionette
