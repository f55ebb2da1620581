#pragma once

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTimer;

namespace marionette {

class EditorState;
class WeightsController;
struct ChangeEvent;

/// Vertex groups, MilkShape's way, for the current joint: Assign the selected vertices (100 %
/// or a typed weight), Remove them, Select Assigned (above a threshold); the selection's vertex
/// weights (up to four joints per vertex, like MilkShape 1.8's vertex weights window: each row
/// a joint of the selection with its weight, which can be typed for all selected vertices at
/// once); and the weight tools on the selection or everything. Every edit is one undo step.
class WeightsPanel : public QWidget
{
    Q_OBJECT

public:
    WeightsPanel(EditorState *state, WeightsController *weights, QWidget *parent = nullptr);

    /// The vertex-weights table (tests read and edit it).
    QTableWidget *table() const { return m_table; }

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void refreshJoint();
    void refreshTable();
    void onDocumentChanged(const ChangeEvent &event);
    void onCellChanged(int row, int column);

    EditorState *m_state;
    WeightsController *m_weights;
    bool m_updating = false;
    QTimer *m_refresh;
    QLabel *m_joint;
    QLabel *m_weightLabel;
    QDoubleSpinBox *m_assignWeight;
    QPushButton *m_assign;
    QPushButton *m_remove;
    QPushButton *m_selectAssigned;
    QLabel *m_thresholdLabel;
    QDoubleSpinBox *m_threshold;
    QLabel *m_selectionTitle;
    QTableWidget *m_table;
    QCheckBox *m_selectedOnly;
    QPushButton *m_normalize;
    QPushButton *m_quantize;
    QPushButton *m_limit;
    QSpinBox *m_limitCount;
    QPushButton *m_clean;
    QDoubleSpinBox *m_cleanThreshold;
    QPushButton *m_smooth;
    QSpinBox *m_smoothPasses;
    QPushButton *m_mirrorLeftToRight;
    QPushButton *m_mirrorRightToLeft;
    QLabel *m_groupsTitle;
    QLabel *m_toolsTitle;
    QLabel *m_autoTitle;
    QComboBox *m_autoMethod;
    QCheckBox *m_autoSelectedJoints;
    QPushButton *m_autoCompute;
};

} // namespace marionette
