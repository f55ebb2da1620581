#pragma once

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QSpinBox;

namespace marionette {

class EditorState;

/// The weight brush's settings (EditorState::brushSettings()): radius in screen pixels,
/// strength, weight, spacing, falloff, blend mode, front faces only, accumulate, auto-normalise
/// and x-mirror. Changes apply to the next stroke; nothing here is an undo step.
class BrushPanel : public QWidget
{
    Q_OBJECT

public:
    explicit BrushPanel(EditorState *state, QWidget *parent = nullptr);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void refresh();
    void apply();

    EditorState *m_state;
    bool m_updating = false;
    QFormLayout *m_form;
    QSpinBox *m_radius;
    QDoubleSpinBox *m_strength;
    QDoubleSpinBox *m_weight;
    QSpinBox *m_spacing;
    QComboBox *m_falloff;
    QComboBox *m_mode;
    QCheckBox *m_frontFaces;
    QCheckBox *m_accumulate;
    QCheckBox *m_autoNormalize;
    QCheckBox *m_mirror;
};

} // namespace marionette
