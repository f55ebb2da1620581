#pragma once

#include "model/changeevent.h"

#include <QWidget>

class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QTreeWidget;

namespace marionette {

class EditorState;
class ModellingController;

/// The MS3D mesh groups: a list (name, triangle count, material, hidden) and, for the current
/// group, its name (checked with Ms3dNameValidator as it is typed), material and comment, with
/// Select (its faces), Regroup (a new group from the selected faces), Split (into connected
/// parts), Duplicate and Delete. Unticking Visible hides the group (its MS3D flag). Each change
/// is one undo step through ModellingController.
class GroupsPanel : public QWidget
{
    Q_OBJECT

public:
    GroupsPanel(EditorState *state, ModellingController *modelling, QWidget *parent = nullptr);

    /// The group the fields show, -1 for none.
    int currentGroup() const;
    void setCurrentGroup(int group);

    void selectGroupFaces();
    void regroup();
    void split();
    void duplicate();
    void remove();

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void rebuild();
    void showCurrent();
    void rename();
    void setComment();
    void setMaterial(int comboIndex);
    void documentChanged(const ChangeEvent &event);

    EditorState *m_state;
    ModellingController *m_modelling;
    bool m_updating = false;
    QTreeWidget *m_list;
    QFormLayout *m_form;
    QLineEdit *m_name;
    QLabel *m_nameProblem;
    QComboBox *m_material;
    QLineEdit *m_comment;
    QPushButton *m_select, *m_regroup, *m_split, *m_duplicate, *m_delete;
};

} // namespace marionette
