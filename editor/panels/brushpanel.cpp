#include "editor/panels/brushpanel.h"

#include "editor/application/editorstate.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>

#include <cmath>
#include <initializer_list>

namespace marionette {

BrushPanel::BrushPanel(EditorState *state, QWidget *parent)
    : QWidget(parent), m_state(state), m_form(new QFormLayout(this)), m_radius(new QSpinBox(this)),
      m_strength(new QDoubleSpinBox(this)), m_weight(new QDoubleSpinBox(this)),
      m_spacing(new QSpinBox(this)), m_falloff(new QComboBox(this)), m_mode(new QComboBox(this)),
      m_frontFaces(new QCheckBox(this)), m_accumulate(new QCheckBox(this)),
      m_autoNormalize(new QCheckBox(this)), m_mirror(new QCheckBox(this))
{
    setObjectName(QStringLiteral("brushPanel"));
    m_radius->setObjectName(QStringLiteral("brushRadius"));
    m_radius->setRange(2, 2000);
    m_strength->setObjectName(QStringLiteral("brushStrength"));
    m_strength->setRange(0.0, 100.0);
    m_strength->setDecimals(0);
    m_weight->setObjectName(QStringLiteral("brushWeight"));
    m_weight->setRange(0.0, 100.0);
    m_weight->setDecimals(0);
    m_spacing->setObjectName(QStringLiteral("brushSpacing"));
    m_spacing->setRange(1, 500);
    m_falloff->setObjectName(QStringLiteral("brushFalloff"));
    m_mode->setObjectName(QStringLiteral("brushMode"));
    m_frontFaces->setObjectName(QStringLiteral("brushFrontFaces"));
    m_accumulate->setObjectName(QStringLiteral("brushAccumulate"));
    m_autoNormalize->setObjectName(QStringLiteral("brushAutoNormalize"));
    m_mirror->setObjectName(QStringLiteral("brushMirror"));
    for (int i = 0; i < 5; ++i)
        m_falloff->addItem(QString());
    for (int i = 0; i < 6; ++i)
        m_mode->addItem(QString());
    // Labels get their text in retranslateUi() (rows 0..5, in this order).
    for (QWidget *field : std::initializer_list<QWidget *>{m_radius, m_strength, m_weight,
                                                           m_spacing, m_falloff, m_mode})
        m_form->addRow(new QLabel(this), field);
    m_form->addRow(m_frontFaces);
    m_form->addRow(m_accumulate);
    m_form->addRow(m_autoNormalize);
    m_form->addRow(m_mirror);

    for (QSpinBox *box : {m_radius, m_spacing})
        connect(box, &QSpinBox::valueChanged, this, &BrushPanel::apply);
    for (QDoubleSpinBox *box : {m_strength, m_weight})
        connect(box, &QDoubleSpinBox::valueChanged, this, &BrushPanel::apply);
    for (QComboBox *box : {m_falloff, m_mode})
        connect(box, &QComboBox::currentIndexChanged, this, &BrushPanel::apply);
    for (QCheckBox *box : {m_frontFaces, m_accumulate, m_autoNormalize, m_mirror})
        connect(box, &QCheckBox::toggled, this, &BrushPanel::apply);
    connect(state, &EditorState::brushSettingsChanged, this, &BrushPanel::refresh);
    retranslateUi();
    refresh();
}

void BrushPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void BrushPanel::retranslateUi()
{
    const QString labels[] = {tr("Radius"),  tr("Strength"), tr("Weight"),
                              tr("Spacing"), tr("Falloff"),  tr("Mode")};
    for (int row = 0; row < 6; ++row) {
        if (auto *label =
                qobject_cast<QLabel *>(m_form->itemAt(row, QFormLayout::LabelRole)->widget()))
            label->setText(labels[row]);
    }
    m_radius->setSuffix(tr(" px"));
    m_radius->setToolTip(tr("Brush radius on the screen (F in the views resizes it)"));
    m_strength->setSuffix(tr(" %"));
    m_strength->setToolTip(tr("How much of the weight one dab applies at the brush centre"));
    m_weight->setSuffix(tr(" %"));
    m_weight->setToolTip(tr("The weight the brush paints towards (or adds, or subtracts)"));
    m_spacing->setSuffix(tr(" % of the radius"));
    m_spacing->setToolTip(tr("Distance between dabs along a stroke"));
    const QString falloffs[] = {tr("Smooth"), tr("Sphere"), tr("Linear"), tr("Sharp"),
                                tr("Constant")};
    for (int i = 0; i < 5; ++i)
        m_falloff->setItemText(i, falloffs[i]);
    const QString modes[] = {tr("Mix"),     tr("Add"),    tr("Subtract"),
                             tr("Lighten"), tr("Darken"), tr("Blur")};
    for (int i = 0; i < 6; ++i)
        m_mode->setItemText(i, modes[i]);
    m_frontFaces->setText(tr("Front faces only"));
    m_accumulate->setText(tr("Accumulate"));
    m_accumulate->setToolTip(
        tr("Off: one coat per stroke, however often the brush passes. On: every dab adds up"));
    m_autoNormalize->setText(tr("Auto-normalise"));
    m_autoNormalize->setToolTip(
        tr("The other unlocked joints of a vertex share the rest of its weight in proportion"));
    m_mirror->setText(tr("X-mirror"));
    m_mirror->setToolTip(tr("Paint the l_/r_ partner joint on the mirrored vertices too"));
}

void BrushPanel::refresh()
{
    m_updating = true;
    const WeightBrushSettings &s = m_state->brushSettings();
    m_radius->setValue(int(std::lround(m_state->brushPixelRadius())));
    m_strength->setValue(s.strength * 100.0);
    m_weight->setValue(s.weight * 100.0);
    m_spacing->setValue(int(std::lround(s.spacing * 100.0)));
    m_falloff->setCurrentIndex(int(s.falloff));
    m_mode->setCurrentIndex(int(s.mode));
    m_frontFaces->setChecked(s.frontFacesOnly);
    m_accumulate->setChecked(s.accumulate);
    m_autoNormalize->setChecked(s.autoNormalize);
    m_mirror->setChecked(s.xMirror);
    m_updating = false;
}

void BrushPanel::apply()
{
    if (m_updating)
        return;
    WeightBrushSettings s = m_state->brushSettings();
    s.strength = m_strength->value() / 100.0;
    s.weight = m_weight->value() / 100.0;
    s.spacing = m_spacing->value() / 100.0;
    s.falloff = BrushFalloff(m_falloff->currentIndex());
    s.mode = BrushMode(m_mode->currentIndex());
    s.frontFacesOnly = m_frontFaces->isChecked();
    s.accumulate = m_accumulate->isChecked();
    s.autoNormalize = m_autoNormalize->isChecked();
    s.xMirror = m_mirror->isChecked();
    const QSignalBlocker block(this);
    m_state->setBrushPixelRadius(m_radius->value());
    m_state->setBrushSettings(s);
}

} // namespace marionette
