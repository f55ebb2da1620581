#pragma once

#include "editor/application/dhchain.h"

#include <QWidget>

#include <optional>

class QCheckBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace marionette {

class Document;
class EditorState;
struct ChangeEvent;

/// The DH table panel (issue 8 §7): for the chain picked with Pose ▸ DH Chain from Selection,
/// θ, d, a and α of every link with its joint value q in the current pose and the joint and
/// axis that drive it, then T = A_1…A_n next to the end joint's FK in the root's parent frame
/// (they agree). The link frames are drawn in the views (EditorState::setDhFrames()) and follow
/// the pose. The table is derived from the joints; "Edit as a robot chain" detaches it from
/// them: θ, d, a, α and q become editable, links can be added and removed, and T and the frames
/// follow the table (from the root's parent frame). The skeleton is never changed by it.
class DhPanel : public QWidget
{
    Q_OBJECT

public:
    DhPanel(EditorState *state, QWidget *parent = nullptr);

    /// The chain between the selected joints (the first and the last selected, whichever is
    /// above the other; one joint: from its skeleton root). False with a message when there is
    /// none.
    bool showSelectedChain(QString *error);
    /// The chain from `root` to `end`.
    bool showChain(JointId root, JointId end, QString *error);
    void clear();

    const std::optional<DhChain> &chain() const { return m_chain; }
    QTableWidget *table() const { return m_table; }
    /// Robot-chain editing on or off (off derives the table from the joints again).
    void setRobotMode(bool on);
    bool robotMode() const { return m_robot; }
    void addRobotLink();
    void removeRobotLink();

protected:
    void changeEvent(QEvent *event) override;

private:
    void documentChanged(const ChangeEvent &event);
    void refresh();
    /// The chain again from the joints (same root and end); false, and the panel cleared, when
    /// they no longer make one.
    bool rebuildFromJoints();
    /// A robot-mode cell edited: the table value, T and the frames follow (a bad number is put
    /// back with a message).
    void cellEdited(int row, int column);
    /// T and the frames of the robot chain from its links and q.
    void recomputeRobotChain();
    void retranslateUi();

    EditorState *m_state;
    Document *m_document = nullptr;
    std::optional<DhChain> m_chain;
    QLabel *m_title;
    QTableWidget *m_table;
    QLabel *m_matrices;
    QCheckBox *m_robotMode;
    QPushButton *m_addLink;
    QPushButton *m_removeLink;
    QLabel *m_problem;
    bool m_robot = false;
    bool m_filling = false; // refresh() is writing the cells
};

} // namespace marionette
