#include "timelinepanel.h"

#include "editor/application/animationcontroller.h"
#include "editor/application/editorstate.h"
#include "editor/application/poseactions.h"
#include "model/changeevent.h"
#include "model/document.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>

namespace marionette {

namespace {

/// Ids of frame-slider drags (SetPoseCommand merges a drag's poses into one undo step).
int nextDragId()
{
    static int id = 0x7000000;
    return ++id;
}

QToolButton *button(QAction *action, QWidget *parent)
{
    auto *b = new QToolButton(parent);
    b->setDefaultAction(action);
    b->setAutoRaise(true);
    return b;
}

} // namespace

TimelinePanel::TimelinePanel(EditorState *state, AnimationController *controller,
                             PoseActions *actions, QWidget *parent)
    : QWidget(parent), m_state(state), m_controller(controller),
      m_slider(new QSlider(Qt::Horizontal, this)), m_frame(new QSpinBox(this)),
      m_countLabel(new QLabel(this)), m_count(new QSpinBox(this)), m_fpsLabel(new QLabel(this)),
      m_fps(new QDoubleSpinBox(this)), m_keys(new QLabel(this)), m_poses(new QComboBox(this)),
      m_store(new QToolButton(this))
{
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->addWidget(button(actions->setKey, this));
    layout->addWidget(button(actions->deleteKey, this));
    layout->addWidget(button(actions->playStop, this));
    m_slider->setObjectName(QStringLiteral("timelineSlider"));
    m_slider->setTickPosition(QSlider::TicksBelow);
    layout->addWidget(m_slider, 1);
    m_frame->setObjectName(QStringLiteral("timelineFrame"));
    m_frame->setKeyboardTracking(false);
    layout->addWidget(m_frame);
    layout->addWidget(m_countLabel);
    m_count->setObjectName(QStringLiteral("timelineFrameCount"));
    m_count->setRange(1, 100000);
    m_count->setKeyboardTracking(false);
    layout->addWidget(m_count);
    layout->addWidget(m_fpsLabel);
    m_fps->setObjectName(QStringLiteral("timelineFps"));
    m_fps->setRange(1.0, 1000.0);
    m_fps->setDecimals(1);
    m_fps->setKeyboardTracking(false);
    layout->addWidget(m_fps);
    m_keys->setObjectName(QStringLiteral("timelineKeys"));
    m_keys->setMinimumWidth(m_keys->fontMetrics().horizontalAdvance(QStringLiteral("000 keys")));
    layout->addWidget(m_keys);
    m_poses->setObjectName(QStringLiteral("poseLibrary"));
    m_poses->setEditable(true);
    m_poses->setInsertPolicy(QComboBox::NoInsert);
    m_poses->setMinimumContentsLength(12);
    layout->addWidget(m_poses);
    m_store->setObjectName(QStringLiteral("storePose"));
    layout->addWidget(m_store);
    connect(m_store, &QToolButton::clicked, this,
            [this] { m_controller->storeNamedPose(m_poses->currentText()); });
    connect(m_poses->lineEdit(), &QLineEdit::returnPressed, this,
            [this] { m_controller->storeNamedPose(m_poses->currentText()); });
    connect(m_poses, &QComboBox::activated, this, [this](int index) {
        if (!m_updating && index >= 0)
            m_controller->recallNamedPose(m_poses->itemText(index));
    });

    connect(m_slider, &QSlider::sliderPressed, this, [this] { m_dragId = nextDragId(); });
    connect(m_slider, &QSlider::sliderReleased, this, [this] { m_dragId = 0; });
    connect(m_slider, &QSlider::valueChanged, this, [this](int frame) {
        if (!m_updating)
            m_controller->setCurrentFrame(frame, m_slider->isSliderDown() ? m_dragId : 0);
    });
    connect(m_frame, &QSpinBox::valueChanged, this, [this](int frame) {
        if (!m_updating)
            m_controller->setCurrentFrame(frame);
    });
    connect(m_count, &QSpinBox::valueChanged, this, [this](int frames) {
        if (!m_updating)
            m_controller->setFrameCount(frames);
    });
    connect(m_fps, &QDoubleSpinBox::valueChanged, this, [this](double fps) {
        if (!m_updating)
            m_controller->setFramesPerSecond(fps);
    });
    connect(controller, &AnimationController::currentFrameChanged, this, &TimelinePanel::refresh);
    connect(state, &EditorState::documentChanged, this, [this](Document *document) {
        if (m_document)
            disconnect(m_document, nullptr, this, nullptr);
        m_document = document;
        if (document)
            connect(document, &Document::changed, this, [this](const ChangeEvent &event) {
                if (event.touches(ChangeEvent::Animation))
                    refresh();
            });
        refresh();
    });
    if (Document *document = state->document()) {
        m_document = document;
        connect(document, &Document::changed, this, [this](const ChangeEvent &event) {
            if (event.touches(ChangeEvent::Animation))
                refresh();
        });
    }
    retranslateUi();
    refresh();
}

void TimelinePanel::refresh()
{
    m_updating = true;
    const Document *document = m_state->document();
    const int frames = document ? std::max(1, document->content().animation.totalFrames) : 1;
    m_slider->setRange(1, frames);
    m_frame->setRange(1, frames);
    m_slider->setValue(m_controller->currentFrame());
    m_frame->setValue(m_controller->currentFrame());
    m_count->setValue(frames);
    m_fps->setValue(document ? document->content().animation.fps : 24.0);
    m_keys->setText(tr("%n keys", nullptr, m_controller->keysAtCurrentFrame()));
    QStringList names;
    if (document) {
        for (const NamedPose &pose : document->content().animation.namedPoses)
            names << pose.name;
    }
    QStringList shown;
    for (int i = 0; i < m_poses->count(); ++i)
        shown << m_poses->itemText(i);
    if (names != shown) {
        const QString typed = m_poses->currentText();
        m_poses->clear();
        m_poses->addItems(names);
        m_poses->setCurrentText(typed);
    }
    m_updating = false;
}

void TimelinePanel::retranslateUi()
{
    m_countLabel->setText(tr("of"));
    m_fpsLabel->setText(tr("fps"));
    m_slider->setToolTip(tr("Current frame: drag to scrub"));
    m_count->setToolTip(tr("Frame count"));
    m_fps->setToolTip(tr("Frames per second"));
    m_keys->setToolTip(tr("Keys at the current frame (all joints)"));
    m_poses->lineEdit()->setPlaceholderText(tr("Pose name"));
    m_poses->setToolTip(tr("Pose library: pick a stored pose to go to its frame, or type a name "
                           "and press Store"));
    m_store->setText(tr("Store"));
    m_store->setToolTip(tr("Store every joint's pose under this name (a frame of the timeline)"));
    refresh();
}

void TimelinePanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace marionette
