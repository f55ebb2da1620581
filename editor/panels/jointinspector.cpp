#include "jointinspector.h"

#include "doflimitseditor.h"
#include "mirroredjointedit.h"
#include "poseeditor.h"

#include "editor/application/editorstate.h"
#include "editor/tools/jointframe.h"
#include "model/commands/jointmirror.h"
#include "model/commands/movejointcommand.h"
#include "model/commands/renamejointcommand.h"
#include "model/commands/reparentjointcommand.h"
#include "model/commands/rigframes.h"
#include "model/commands/setdoflimitscommand.h"
#include "model/commands/setjointpropertiescommand.h"
#include "model/commands/setposecommand.h"
#include "model/commands/setrestrotationcommand.h"
#include "model/document.h"
#include "model/hanim/hanimtemplate.h"
#include "model/limitpresets.h"

#include <QComboBox>
#include <QCompleter>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QStackedWidget>
#include <QVBoxLayout>

#include <Eigen/Geometry>

namespace marionette {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// `value` as a spin box with `decimals` shows (and returns) it, so that a field the user did
/// not touch compares equal and keeps the document's exact value.
double shown(double value, int decimals)
{
    return QString::number(value, 'f', decimals).toDouble();
}

QDoubleSpinBox *makeBox(QWidget *parent, const QString &name, double range, int decimals,
                        double step, const QString &suffix = QString())
{
    auto *box = new QDoubleSpinBox(parent);
    box->setObjectName(name);
    box->setRange(-range, range);
    box->setDecimals(decimals);
    box->setSingleStep(step);
    box->setSuffix(suffix);
    box->setKeyboardTracking(false);
    box->setAccelerated(true);
    // Three boxes share a row: let them shrink below the width of their widest possible value
    // (which would make the dock, and so the 3D views, give way).
    box->setMinimumWidth(box->fontMetrics().horizontalAdvance(QStringLiteral("-0.0000")) + 24);
    box->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    return box;
}

QWidget *row(QWidget *parent, const std::array<QDoubleSpinBox *, 3> &boxes)
{
    auto *w = new QWidget(parent);
    auto *layout = new QHBoxLayout(w);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(4);
    for (QDoubleSpinBox *box : boxes)
        layout->addWidget(box, 1);
    return w;
}

/// Known H-Anim joint names for the completer (the richest built-in template's).
QStringList hanimNames()
{
    static const QStringList names = [] {
        QStringList list;
        for (const QString &id : HanimTemplate::availableIds()) {
            HanimTemplate t;
            if (!HanimTemplate::load(id, &t, nullptr))
                continue;
            for (const HanimTemplateJoint &joint : t.joints) {
                if (!list.contains(joint.name))
                    list << joint.name;
            }
        }
        list.sort();
        return list;
    }();
    return names;
}

} // namespace

JointInspector::JointInspector(EditorState *state, QWidget *parent)
    : QWidget(parent), m_state(state), m_document(state->document()),
      m_stack(new QStackedWidget(this)), m_placeholder(new QLabel(this))
{
    setObjectName(QStringLiteral("jointInspector"));
    auto *formHost = new QWidget(this);
    m_form = new QFormLayout(formHost);
    m_form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    m_form->setRowWrapPolicy(QFormLayout::DontWrapRows);

    m_name = new QLineEdit(formHost);
    m_name->setObjectName(QStringLiteral("jointName"));
    m_name->setMaxLength(64);
    m_hanimName = new QLineEdit(formHost);
    m_hanimName->setObjectName(QStringLiteral("jointHanimName"));
    auto *completer = new QCompleter(hanimNames(), m_hanimName);
    completer->setCaseSensitivity(Qt::CaseInsensitive);
    completer->setFilterMode(Qt::MatchContains);
    m_hanimName->setCompleter(completer);
    m_parent = new QComboBox(formHost);
    m_parent->setObjectName(QStringLiteral("jointParent"));
    for (int a = 0; a < 3; ++a) {
        const QChar axis = QChar('X' + a);
        m_offset[a] = makeBox(formHost, QStringLiteral("offset%1").arg(axis), 1e5, 4, 0.01);
        m_rotation[a] = makeBox(formHost, QStringLiteral("rotation%1").arg(axis), 360.0, 2, 5.0,
                                QStringLiteral("°"));
        m_axis[a] = makeBox(formHost, QStringLiteral("hingeAxis%1").arg(axis), 1.0, 3, 0.1);
    }
    m_type = new QComboBox(formHost);
    m_type->setObjectName(QStringLiteral("jointType"));
    m_type->addItem(QIcon(QStringLiteral(":/icons/joint-ball.svg")), QString(),
                    int(JointType::Ball));
    m_type->addItem(QIcon(QStringLiteral(":/icons/joint-hinge.svg")), QString(),
                    int(JointType::Hinge));
    m_type->addItem(QIcon(QStringLiteral(":/icons/joint-fixed.svg")), QString(),
                    int(JointType::Fixed));
    m_axisRow = row(formHost, m_axis);
    m_limits = new DofLimitsEditor(formHost);
    m_limits->setObjectName(QStringLiteral("limitsEditor"));
    m_pose = new PoseEditor(state, formHost);
    m_pose->setObjectName(QStringLiteral("poseEditor"));

    // Labels get their texts in retranslateUi() (QFormLayout makes none for an empty text).
    for (QWidget *field : std::initializer_list<QWidget *>{
             m_name, m_hanimName, m_parent, row(formHost, m_offset), row(formHost, m_rotation),
             m_type, m_axisRow, m_limits, m_pose})
        m_form->addRow(new QLabel(formHost), field);

    m_error = new QLabel(formHost);
    m_error->setObjectName(QStringLiteral("inspectorError"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #c62828;"));
    m_error->hide();
    m_form->addRow(m_error);

    m_placeholder->setAlignment(Qt::AlignCenter);
    m_placeholder->setWordWrap(true);
    m_placeholder->setEnabled(false);
    m_stack->addWidget(m_placeholder);
    m_stack->addWidget(formHost);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->addWidget(m_stack);
    layout->addStretch(1);

    connect(m_name, &QLineEdit::editingFinished, this, &JointInspector::commitName);
    connect(m_hanimName, &QLineEdit::editingFinished, this, &JointInspector::commitHanimName);
    connect(m_parent, &QComboBox::activated, this, &JointInspector::commitParent);
    connect(m_type, &QComboBox::activated, this, &JointInspector::commitType);
    for (int a = 0; a < 3; ++a) {
        connect(m_offset[a], &QDoubleSpinBox::editingFinished, this, &JointInspector::commitOffset);
        connect(m_rotation[a], &QDoubleSpinBox::editingFinished, this,
                &JointInspector::commitRotation);
        connect(m_axis[a], &QDoubleSpinBox::editingFinished, this, &JointInspector::commitAxis);
    }
    connect(m_limits, &DofLimitsEditor::limitsEdited, this, &JointInspector::commitLimits);
    connect(m_limits, &DofLimitsEditor::presetRequested, this, &JointInspector::applyPreset);
    connect(m_limits, &DofLimitsEditor::mirrorRequested, this, &JointInspector::mirrorLimits);
    connect(m_pose, &PoseEditor::poseEdited, this, &JointInspector::commitPose);
    connect(state, &EditorState::poseOptionsChanged, this, &JointInspector::refresh);
    connect(state, &EditorState::selectionChanged, this, &JointInspector::refresh);
    connect(m_document, &Document::changed, this, &JointInspector::onDocumentChanged);
    retranslateUi();
    refresh();
}

QString JointInspector::errorText() const
{
    if (!m_limits->errorText().isEmpty())
        return m_limits->errorText();
    return m_error->isVisible() ? m_error->text() : QString();
}

void JointInspector::retranslateUi()
{
    auto label = [this](QWidget *field, const QString &text) {
        if (auto *l = qobject_cast<QLabel *>(m_form->labelForField(field)))
            l->setText(text);
    };
    label(m_name, tr("Name"));
    label(m_hanimName, tr("H-Anim name"));
    label(m_parent, tr("Parent"));
    label(m_offset[0]->parentWidget(), tr("Offset"));
    label(m_rotation[0]->parentWidget(), tr("Rest rotation"));
    label(m_type, tr("Type"));
    label(m_axisRow, tr("Hinge axis"));
    label(m_limits, tr("Limits"));
    label(m_pose, tr("Pose"));
    m_type->setItemText(0, tr("Ball (3 angles)"));
    m_type->setItemText(1, tr("Hinge (1 angle)"));
    m_type->setItemText(2, tr("Fixed"));
    m_placeholder->setText(tr("Select a joint in a view or in the outliner to edit it."));
    m_offset[0]->parentWidget()->setToolTip(
        tr("Pivot relative to the parent joint, in the parent's frame (X, Y, Z)"));
    m_rotation[0]->parentWidget()->setToolTip(
        tr("Rest rotation in degrees about X, then Y, then Z"));
    m_hanimName->setPlaceholderText(tr("none"));
    fillParents();
}

void JointInspector::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void JointInspector::onDocumentChanged(const ChangeEvent &event)
{
    // A new joint, a removal or a rename changes the parent list; the rest is this joint's.
    if (event.touches(ChangeEvent::Hierarchy) || event.touches(ChangeEvent::JointNames)) {
        refresh();
        return;
    }
    if (!event.touchesAny(ChangeEvent::kJointParts))
        return;
    if (event.joints.empty() ||
        std::find(event.joints.begin(), event.joints.end(), m_joint) != event.joints.end())
        refresh();
}

void JointInspector::fillParents()
{
    const bool was = m_updating;
    m_updating = true;
    m_parent->clear();
    m_parent->addItem(tr("(none: a root)"), 0u);
    const Rig &rig = m_document->rig();
    const RigJoint *joint = rig.joint(m_joint);
    for (const RigJoint &candidate : rig.joints()) {
        // Its own subtree cannot hold it: offering those would only lead to a refusal.
        if (joint && rig.isAncestorOrSelf(joint->id, candidate.id))
            continue;
        m_parent->addItem(candidate.name, candidate.id.value);
    }
    if (joint)
        m_parent->setCurrentIndex(std::max(0, m_parent->findData(joint->parent.value)));
    m_updating = was;
}

void JointInspector::refresh()
{
    m_joint = m_state->currentJoint();
    const RigJoint *joint = m_document->rig().joint(m_joint);
    if (!joint) {
        m_joint = {};
        m_stack->setCurrentIndex(0);
        setEnabled(false);
        return;
    }
    setEnabled(true);
    m_stack->setCurrentIndex(1);
    m_updating = true;
    m_name->setText(joint->name);
    m_hanimName->setText(joint->hanimName);
    fillParents();
    for (int a = 0; a < 3; ++a) {
        m_offset[a]->setValue(joint->offset[a]);
        m_rotation[a]->setValue(joint->restRotation[a] * 180.0 / kPi);
        m_axis[a]->setValue(joint->axis[a]);
    }
    m_type->setCurrentIndex(std::max(0, m_type->findData(int(joint->type))));
    m_axisRow->setVisible(joint->type == JointType::Hinge);
    if (QWidget *label = m_form->labelForField(m_axisRow))
        label->setVisible(joint->type == JointType::Hinge);
    const std::vector<Eigen::Matrix4d> world = m_document->rig().posedWorldMatrices();
    const std::optional<JointFrame> frame = JointFrame::of(m_document->rig(), world, m_joint);
    m_limits->setLimits(joint->limits, joint->type,
                        frame ? frame->boneLocal : Eigen::Vector3d::UnitY());
    m_pose->setPose(m_joint, joint->pose, joint->limits, joint->type);
    m_updating = false;
}

void JointInspector::report(bool ok, const QString &error)
{
    if (ok || error.isEmpty()) {
        m_error->hide();
        return;
    }
    m_error->setText(error);
    m_error->show();
    // The field goes back to the document's value; the message says what was wrong.
    refresh();
}

void JointInspector::commitName()
{
    const RigJoint *joint = m_document->rig().joint(m_joint);
    if (m_updating || !joint || m_name->text() == joint->name)
        return;
    QString error;
    const bool ok = MirroredJointEdit::rename(m_state, m_joint, m_name->text().trimmed(), &error);
    report(ok, error);
}

void JointInspector::commitHanimName()
{
    const RigJoint *joint = m_document->rig().joint(m_joint);
    const QString text = m_hanimName->text().trimmed();
    if (m_updating || !joint || text == joint->hanimName)
        return;
    QString error;
    const bool ok = MirroredJointEdit::setHanimName(m_state, m_joint, text, &error);
    report(ok, error);
}

void JointInspector::commitParent()
{
    const RigJoint *joint = m_document->rig().joint(m_joint);
    if (m_updating || !joint)
        return;
    const JointId newParent{m_parent->currentData().toUInt()};
    if (newParent == joint->parent)
        return;
    QString error;
    const bool ok =
        pushCommand(std::make_unique<ReparentJointCommand>(m_document, m_joint, newParent), &error);
    report(ok, error);
}

void JointInspector::commitOffset()
{
    const RigJoint *joint = m_document->rig().joint(m_joint);
    if (m_updating || !joint)
        return;
    Eigen::Vector3d offset = joint->offset;
    bool changed = false;
    for (int a = 0; a < 3; ++a) {
        if (m_offset[a]->value() != shown(joint->offset[a], m_offset[a]->decimals())) {
            offset[a] = m_offset[a]->value();
            changed = true;
        }
    }
    if (!changed)
        return;
    const Rig &rig = m_document->rig();
    const Eigen::Matrix4d parentFrame = restWorldMatrix(rig, joint->parent);
    const Eigen::Vector3d world = (parentFrame * offset.homogeneous()).head<3>();
    const std::vector<JointMove> moves = m_state->mirrorMode()
                                             ? mirroredJointMoves(rig, m_joint, world)
                                             : std::vector<JointMove>{{m_joint, world}};
    QString error;
    const bool ok = pushCommand(std::make_unique<MoveJointCommand>(m_document, moves), &error);
    report(ok, error);
}

void JointInspector::commitRotation()
{
    const RigJoint *joint = m_document->rig().joint(m_joint);
    if (m_updating || !joint)
        return;
    Eigen::Vector3d rotation = joint->restRotation;
    bool changed = false;
    for (int a = 0; a < 3; ++a) {
        const double degrees = joint->restRotation[a] * 180.0 / kPi;
        if (m_rotation[a]->value() != shown(degrees, m_rotation[a]->decimals())) {
            rotation[a] = m_rotation[a]->value() * kPi / 180.0;
            changed = true;
        }
    }
    if (!changed)
        return;
    QString error;
    const bool ok = MirroredJointEdit::push(
        m_state, m_joint,
        [this, rotation](JointId target, bool mirrored) -> std::unique_ptr<DocumentCommand> {
            return std::make_unique<SetRestRotationCommand>(
                m_document, target,
                mirrored ? MirroredJointEdit::mirroredRotation(rotation) : rotation);
        },
        &error);
    report(ok, error);
}

void JointInspector::commitType()
{
    const RigJoint *joint = m_document->rig().joint(m_joint);
    if (m_updating || !joint)
        return;
    const auto type = static_cast<JointType>(m_type->currentData().toInt());
    if (type == joint->type)
        return;
    QString error;
    const bool ok = MirroredJointEdit::push(
        m_state, m_joint,
        [this, type](JointId target, bool) -> std::unique_ptr<DocumentCommand> {
            const RigJoint *j = m_document->rig().joint(target);
            if (!j)
                return nullptr;
            RigJoint changed = *j;
            changed.type = type;
            return std::make_unique<SetJointPropertiesCommand>(m_document, changed);
        },
        &error);
    report(ok, error);
}

void JointInspector::commitAxis()
{
    const RigJoint *joint = m_document->rig().joint(m_joint);
    if (m_updating || !joint)
        return;
    const Eigen::Vector3d axis(m_axis[0]->value(), m_axis[1]->value(), m_axis[2]->value());
    bool changed = false;
    for (int a = 0; a < 3; ++a)
        changed = changed || shown(joint->axis[a], m_axis[a]->decimals()) != axis[a];
    if (!changed)
        return;
    QString error;
    const bool ok = MirroredJointEdit::push(
        m_state, m_joint,
        [this, axis](JointId target, bool mirrored) -> std::unique_ptr<DocumentCommand> {
            const RigJoint *j = m_document->rig().joint(target);
            if (!j)
                return nullptr;
            RigJoint changedJoint = *j;
            changedJoint.axis = mirrored ? MirroredJointEdit::mirroredAxis(axis) : axis;
            return std::make_unique<SetJointPropertiesCommand>(m_document, changedJoint);
        },
        &error);
    report(ok, error);
}

void JointInspector::commitLimits(const DofLimits &limits)
{
    if (m_updating || !m_document->rig().joint(m_joint))
        return;
    QString error;
    const bool ok = MirroredJointEdit::push(
        m_state, m_joint,
        [this, limits](JointId target, bool mirrored) -> std::unique_ptr<DocumentCommand> {
            return std::make_unique<SetDofLimitsCommand>(
                m_document, target, mirrored ? MirroredJointEdit::mirroredLimits(limits) : limits);
        },
        &error);
    report(ok, error);
}

void JointInspector::commitPose(const Eigen::Vector3d &angles, int dragId)
{
    const RigJoint *joint = m_document->rig().joint(m_joint);
    if (m_updating || !joint)
        return;
    std::vector<JointPose> poses{{m_joint, angles}};
    if (m_state->mirrorMode()) {
        const JointId partner = mirrorPartner(m_document->rig(), m_joint);
        if (partner.isValid())
            poses.push_back({partner, mirroredAnglesAcrossX(angles)});
    }
    QString error;
    const bool ok = pushCommand(
        std::make_unique<SetPoseCommand>(m_document, poses, m_state->respectLimits(), dragId),
        &error);
    report(ok, error);
}

void JointInspector::applyPreset(int preset, bool allJoints)
{
    const Rig &rig = m_document->rig();
    const LimitPreset which =
        preset == DofLimitsEditor::PaperTable ? LimitPreset::Paper : LimitPreset::HanimRom;
    const QString templateId =
        which == LimitPreset::HanimRom ? defaultRomTemplate(m_document->content()) : QString();
    LimitsEdit edit;
    QString error;
    if (!presetLimits(rig, which, templateId, &edit, &error)) {
        m_limits->showRefusal(error);
        return;
    }
    if (!allJoints)
        std::erase_if(edit.limits, [this](const auto &pair) { return pair.first != m_joint; });
    if (edit.limits.empty()) {
        const RigJoint *joint = rig.joint(m_joint);
        m_limits->showRefusal(
            tr("The preset has no limits for %1.").arg(joint ? joint->name : QString()));
        return;
    }
    const QString text = which == LimitPreset::Paper ? tr("Apply the paper's limits")
                                                     : tr("Apply H-Anim ROM limits");
    const bool ok =
        pushCommand(std::make_unique<SetDofLimitsCommand>(m_document, edit.limits, text), &error);
    report(ok, error);
    if (ok && !edit.notes.isEmpty())
        m_limits->showRefusal(edit.notes.join(QLatin1Char('\n')));
}

void JointInspector::mirrorLimits()
{
    const LimitsEdit edit = mirroredLimitsToPartners(m_document->rig(), {&m_joint, 1});
    if (edit.limits.empty()) {
        m_limits->showRefusal(edit.notes.isEmpty() ? tr("This joint has no l_/r_ partner.")
                                                   : edit.notes.join(QLatin1Char('\n')));
        return;
    }
    QString error;
    const bool ok = pushCommand(
        std::make_unique<SetDofLimitsCommand>(m_document, edit.limits, tr("Mirror limits")),
        &error);
    report(ok, error);
}

} // namespace marionette
