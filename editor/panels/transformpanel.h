#pragma once

#include <QWidget>

#include <array>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QGroupBox;
class QLabel;
class QPushButton;

namespace marionette {

class EditorState;
class ModellingController;

/// MilkShape's transform fields: move by, rotate by (degrees) and scale by X/Y/Z, each applied
/// to the vertex or face selection with its Apply button (one undo step); the pivot (selection
/// centre, origin or 3D cursor), grid snapping with its step, the 3D cursor's position, and how
/// far and which way Extrude goes. The settings live in EditorState::transformSettings(), shared
/// with the Move, Rotate and Scale tools.
class TransformPanel : public QWidget
{
    Q_OBJECT

public:
    TransformPanel(EditorState *state, ModellingController *modelling, QWidget *parent = nullptr);

protected:
    void changeEvent(QEvent *event) override;

private:
    using Fields = std::array<QDoubleSpinBox *, 3>;
    Fields makeFields(const char *name, double value, double minimum, double maximum, int decimals);
    void retranslateUi();
    void refresh();
    void applySettings();

    EditorState *m_state;
    ModellingController *m_modelling;
    bool m_updating = false;
    QGridLayout *m_grid;
    std::array<QLabel *, 3> m_axisLabels{};
    QLabel *m_moveLabel, *m_rotateLabel, *m_scaleLabel, *m_cursorLabel;
    Fields m_move, m_rotate, m_scale, m_cursor;
    QPushButton *m_applyMove, *m_applyRotate, *m_applyScale, *m_cursorToSelection;
    QLabel *m_pivotLabel;
    QComboBox *m_pivot;
    QCheckBox *m_snap;
    QDoubleSpinBox *m_gridStep;
    QLabel *m_extrudeLabel;
    QDoubleSpinBox *m_extrudeDistance;
    QComboBox *m_extrudeDirection;
};

} // namespace marionette
