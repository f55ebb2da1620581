#pragma once

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QSpinBox;
class QToolButton;

namespace marionette {

class AnimationController;
class Document;
class EditorState;
class PoseActions;
struct ChangeEvent;

/// The timeline (MilkShape's animation bar): Set Key, Delete Key and Play buttons, a slider to
/// scrub the frames, the current frame, the frame count and the frame rate, how many keys sit on
/// the current frame, and the pose library (named poses kept as frames). Everything goes through
/// the AnimationController.
class TimelinePanel : public QWidget
{
    Q_OBJECT

public:
    TimelinePanel(EditorState *state, AnimationController *controller, PoseActions *actions,
                  QWidget *parent = nullptr);

    QSlider *frameSlider() const { return m_slider; }
    QSpinBox *frameBox() const { return m_frame; }
    QSpinBox *frameCountBox() const { return m_count; }
    QDoubleSpinBox *fpsBox() const { return m_fps; }
    QLabel *keysLabel() const { return m_keys; }
    /// The pose library: type a name and Store, or pick a stored pose to go to its frame.
    QComboBox *poseLibraryBox() const { return m_poses; }
    QToolButton *storePoseButton() const { return m_store; }

protected:
    void changeEvent(QEvent *event) override;

private:
    void refresh();
    void retranslateUi();

    EditorState *m_state;
    AnimationController *m_controller;
    Document *m_document = nullptr;
    QSlider *m_slider;
    QSpinBox *m_frame;
    QLabel *m_countLabel;
    QSpinBox *m_count;
    QLabel *m_fpsLabel;
    QDoubleSpinBox *m_fps;
    QLabel *m_keys;
    QComboBox *m_poses;
    QToolButton *m_store;
    int m_dragId = 0;
    bool m_updating = false;
};

} // namespace marionette
