#include "transformpanel.h"

#include "editor/application/editorstate.h"
#include "editor/application/modellingcontroller.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>

namespace marionette {

TransformPanel::TransformPanel(EditorState *state, ModellingController *modelling, QWidget *parent)
    : QWidget(parent), m_state(state), m_modelling(modelling)
{
    setObjectName(QStringLiteral("transformPanel"));
    m_grid = new QGridLayout(this);
    for (int k = 0; k < 3; ++k) {
        m_axisLabels[k] = new QLabel(this);
        m_axisLabels[k]->setAlignment(Qt::AlignCenter);
        m_grid->addWidget(m_axisLabels[k], 0, k + 1);
    }
    int row = 1;
    auto addRow = [&](QLabel *&label, Fields &fields, const char *name, double value, double lo,
                      double hi, int decimals, QPushButton *&button, const char *buttonName) {
        label = new QLabel(this);
        fields = makeFields(name, value, lo, hi, decimals);
        button = new QPushButton(this);
        button->setObjectName(QLatin1String(buttonName));
        m_grid->addWidget(label, row, 0);
        for (int k = 0; k < 3; ++k)
            m_grid->addWidget(fields[k], row, k + 1);
        m_grid->addWidget(button, row, 4);
        ++row;
    };
    addRow(m_moveLabel, m_move, "move", 0.0, -1e6, 1e6, 4, m_applyMove, "applyMove");
    addRow(m_rotateLabel, m_rotate, "rotate", 0.0, -3600.0, 3600.0, 2, m_applyRotate,
           "applyRotate");
    addRow(m_scaleLabel, m_scale, "scale", 1.0, -1000.0, 1000.0, 4, m_applyScale, "applyScale");
    addRow(m_cursorLabel, m_cursor, "cursor", 0.0, -1e6, 1e6, 4, m_cursorToSelection,
           "cursorToSelection");

    m_pivotLabel = new QLabel(this);
    m_pivot = new QComboBox(this);
    m_pivot->setObjectName(QStringLiteral("pivot"));
    m_pivot->addItems({QString(), QString(), QString()});
    m_grid->addWidget(m_pivotLabel, row, 0);
    m_grid->addWidget(m_pivot, row, 1, 1, 4);
    ++row;
    m_snap = new QCheckBox(this);
    m_snap->setObjectName(QStringLiteral("gridSnap"));
    m_gridStep = new QDoubleSpinBox(this);
    m_gridStep->setObjectName(QStringLiteral("gridStep"));
    m_gridStep->setDecimals(4);
    m_gridStep->setRange(0.0001, 1000.0);
    m_gridStep->setValue(0.05);
    m_grid->addWidget(m_snap, row, 0, 1, 2);
    m_grid->addWidget(m_gridStep, row, 2, 1, 3);
    ++row;
    m_extrudeLabel = new QLabel(this);
    m_extrudeDistance = new QDoubleSpinBox(this);
    m_extrudeDistance->setObjectName(QStringLiteral("extrudeDistance"));
    m_extrudeDistance->setDecimals(4);
    m_extrudeDistance->setRange(-1e4, 1e4);
    m_extrudeDirection = new QComboBox(this);
    m_extrudeDirection->setObjectName(QStringLiteral("extrudeDirection"));
    m_extrudeDirection->addItems({QString(), QString()});
    m_grid->addWidget(m_extrudeLabel, row, 0);
    m_grid->addWidget(m_extrudeDistance, row, 1, 1, 2);
    m_grid->addWidget(m_extrudeDirection, row, 3, 1, 2);
    ++row;
    m_grid->setRowStretch(row, 1);
    for (QWidget *w : std::initializer_list<QWidget *>{m_gridStep, m_extrudeDistance, m_pivot,
                                                       m_extrudeDirection}) {
        w->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
        w->setMinimumWidth(48);
    }

    auto values = [](const Fields &fields) {
        return Eigen::Vector3d(fields[0]->value(), fields[1]->value(), fields[2]->value());
    };
    connect(m_applyMove, &QPushButton::clicked, this,
            [this, values] { m_modelling->moveBy(values(m_move)); });
    connect(m_applyRotate, &QPushButton::clicked, this,
            [this, values] { m_modelling->rotateBy(values(m_rotate)); });
    connect(m_applyScale, &QPushButton::clicked, this,
            [this, values] { m_modelling->scaleBy(values(m_scale)); });
    connect(m_cursorToSelection, &QPushButton::clicked, m_modelling,
            &ModellingController::cursorToSelection);
    for (QDoubleSpinBox *box : m_cursor) {
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, values] {
            if (!m_updating)
                m_state->setCursor3d(values(m_cursor));
        });
    }
    connect(m_pivot, &QComboBox::currentIndexChanged, this, &TransformPanel::applySettings);
    connect(m_snap, &QCheckBox::toggled, this, &TransformPanel::applySettings);
    connect(m_gridStep, &QDoubleSpinBox::valueChanged, this, &TransformPanel::applySettings);
    connect(m_extrudeDistance, &QDoubleSpinBox::valueChanged, this, &TransformPanel::applySettings);
    connect(m_extrudeDirection, &QComboBox::currentIndexChanged, this,
            &TransformPanel::applySettings);
    connect(state, &EditorState::transformSettingsChanged, this, &TransformPanel::refresh);
    connect(state, &EditorState::cursor3dChanged, this, &TransformPanel::refresh);
    retranslateUi();
    refresh();
}

TransformPanel::Fields TransformPanel::makeFields(const char *name, double value, double minimum,
                                                  double maximum, int decimals)
{
    Fields fields{};
    const char *axes[] = {"X", "Y", "Z"};
    for (int k = 0; k < 3; ++k) {
        auto *box = new QDoubleSpinBox(this);
        box->setObjectName(QLatin1String(name) + QLatin1String(axes[k]));
        box->setRange(minimum, maximum);
        box->setDecimals(decimals);
        box->setValue(value);
        box->setKeyboardTracking(false);
        // Three fields, a label and a button fit the dock's width: the wide range must not set
        // the width (typed values and the wheel still work without the arrows).
        box->setButtonSymbols(QAbstractSpinBox::NoButtons);
        box->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
        box->setMinimumWidth(48);
        fields[k] = box;
    }
    return fields;
}

void TransformPanel::refresh()
{
    m_updating = true;
    const TransformSettings &s = m_state->transformSettings();
    m_pivot->setCurrentIndex(int(s.pivot));
    m_snap->setChecked(s.gridStep > 0.0);
    if (s.gridStep > 0.0)
        m_gridStep->setValue(s.gridStep);
    m_gridStep->setEnabled(s.gridStep > 0.0);
    m_extrudeDistance->setValue(s.extrudeDistance);
    m_extrudeDirection->setCurrentIndex(s.extrudeDirection == ExtrudeDirection::Fixed ? 1 : 0);
    const Eigen::Vector3d cursor = m_state->cursor3d();
    for (int k = 0; k < 3; ++k)
        m_cursor[k]->setValue(cursor[k]);
    m_updating = false;
}

void TransformPanel::applySettings()
{
    if (m_updating)
        return;
    TransformSettings s = m_state->transformSettings();
    s.pivot = TransformPivot(std::max(0, m_pivot->currentIndex()));
    s.gridStep = m_snap->isChecked() ? m_gridStep->value() : 0.0;
    s.extrudeDistance = m_extrudeDistance->value();
    s.extrudeDirection = m_extrudeDirection->currentIndex() == 1 ? ExtrudeDirection::Fixed
                                                                 : ExtrudeDirection::FaceNormals;
    m_state->setTransformSettings(s);
}

void TransformPanel::retranslateUi()
{
    m_axisLabels[0]->setText(tr("X"));
    m_axisLabels[1]->setText(tr("Y"));
    m_axisLabels[2]->setText(tr("Z"));
    m_moveLabel->setText(tr("Move by"));
    m_rotateLabel->setText(tr("Rotate by (°)"));
    m_scaleLabel->setText(tr("Scale by"));
    m_cursorLabel->setText(tr("3D cursor"));
    for (QPushButton *b : {m_applyMove, m_applyRotate, m_applyScale})
        b->setText(tr("Apply"));
    m_cursorToSelection->setText(tr("To Selection"));
    m_cursorToSelection->setToolTip(tr("Move the 3D cursor to the centre of the selection"));
    m_pivotLabel->setText(tr("Pivot"));
    m_pivot->setItemText(0, tr("Selection centre"));
    m_pivot->setItemText(1, tr("Origin"));
    m_pivot->setItemText(2, tr("3D cursor"));
    m_snap->setText(tr("Snap to grid, step"));
    m_extrudeLabel->setText(tr("Extrude by"));
    m_extrudeDirection->setItemText(0, tr("Along normals"));
    m_extrudeDirection->setItemText(1, tr("Towards the view"));
}

void TransformPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace marionette
