#pragma once

#include "model/jointid.h"

#include <Eigen/Core>

#include <QWidget>

#include <array>

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QStackedWidget;

namespace marionette {

class Document;
class DofLimitsEditor;
class EditorState;
class PoseEditor;
struct ChangeEvent;
struct DofLimits;

/// The joint inspector: name, H-Anim name, parent, offset, rest rotation (degrees), joint type,
/// hinge axis, DOF limits and pose of the current joint. Each field commits when its edit is
/// finished (Enter or leaving the field), as one undo command; in mirror mode the l_/r_ partner
/// gets the mirrored edit in the same undo step. A refused edit shows the reason under the form and
/// puts the field back. Disabled when no joint is selected.
class JointInspector : public QWidget
{
    Q_OBJECT

public:
    explicit JointInspector(EditorState *state, QWidget *parent = nullptr);

    /// The joint shown (invalid when none).
    JointId joint() const { return m_joint; }
    /// The message of the last refused edit, empty when the last edit went through.
    QString errorText() const;

    QLineEdit *nameEdit() const { return m_name; }
    QLineEdit *hanimNameEdit() const { return m_hanimName; }
    QComboBox *parentBox() const { return m_parent; }
    QDoubleSpinBox *offsetBox(int axis) const { return m_offset[axis]; }
    QDoubleSpinBox *rotationBox(int axis) const { return m_rotation[axis]; }
    QComboBox *typeBox() const { return m_type; }
    QDoubleSpinBox *axisBox(int axis) const { return m_axis[axis]; }
    DofLimitsEditor *limitsEditor() const { return m_limits; }
    PoseEditor *poseEditor() const { return m_pose; }

protected:
    void changeEvent(QEvent *event) override;

private:
    void onDocumentChanged(const ChangeEvent &event);
    void refresh();
    void fillParents();
    void commitName();
    void commitHanimName();
    void commitParent();
    void commitOffset();
    void commitRotation();
    void commitType();
    void commitAxis();
    void commitLimits(const DofLimits &limits);
    void commitPose(const Eigen::Vector3d &angles, int dragId);
    void applyPreset(int preset, bool allJoints);
    void mirrorLimits();
    /// Shows the outcome of an edit: nothing when it went through, else the reason.
    void report(bool ok, const QString &error);
    void retranslateUi();

    EditorState *m_state;
    Document *m_document;
    JointId m_joint;
    QStackedWidget *m_stack;
    QLabel *m_placeholder;
    QFormLayout *m_form;
    QLineEdit *m_name;
    QLineEdit *m_hanimName;
    QComboBox *m_parent;
    std::array<QDoubleSpinBox *, 3> m_offset{};
    std::array<QDoubleSpinBox *, 3> m_rotation{};
    QComboBox *m_type;
    QWidget *m_axisRow;
    std::array<QDoubleSpinBox *, 3> m_axis{};
    DofLimitsEditor *m_limits;
    PoseEditor *m_pose;
    QLabel *m_error;
    bool m_updating = false;
};

} // namespace marionette
