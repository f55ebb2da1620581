#include "editor/application/preferencesdialog.h"

#include "editor/application/languagemanager.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>
#include <QVBoxLayout>

namespace marionette {

PreferencesDialog::PreferencesDialog(const Preferences &preferences, QWidget *parent)
    : QDialog(parent), m_language(new QComboBox(this)), m_autosave(new QSpinBox(this)),
      m_antialiasing(new QComboBox(this)), m_languageLabel(new QLabel(this)),
      m_autosaveLabel(new QLabel(this)), m_antialiasingLabel(new QLabel(this)),
      m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this))
{
    setObjectName(QStringLiteral("preferencesDialog"));
    m_language->setObjectName(QStringLiteral("languageBox"));
    m_autosave->setObjectName(QStringLiteral("autosaveBox"));
    m_language->addItem(QString(), QString());
    for (const QString &code : LanguageManager::availableLanguages())
        m_language->addItem(LanguageManager::nativeName(code), code);
    m_language->setCurrentIndex(std::max(0, m_language->findData(preferences.language)));
    m_autosave->setRange(0, 120);
    m_autosave->setValue(preferences.autosaveMinutes);
    m_antialiasing->setObjectName(QStringLiteral("antialiasingBox"));
    for (Antialiasing mode : {Antialiasing::Automatic, Antialiasing::On, Antialiasing::Off})
        m_antialiasing->addItem(QString(), int(mode));
    m_antialiasing->setCurrentIndex(
        std::max(0, m_antialiasing->findData(int(preferences.antialiasing))));

    auto *form = new QFormLayout;
    form->addRow(m_languageLabel, m_language);
    form->addRow(m_autosaveLabel, m_autosave);
    form->addRow(m_antialiasingLabel, m_antialiasing);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addStretch(1);
    layout->addWidget(m_buttons);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    retranslateUi();
}

Preferences PreferencesDialog::preferences() const
{
    Preferences prefs;
    prefs.language = m_language->currentData().toString();
    prefs.autosaveMinutes = m_autosave->value();
    prefs.antialiasing = Antialiasing(m_antialiasing->currentData().toInt());
    return prefs;
}

void PreferencesDialog::retranslateUi()
{
    setWindowTitle(tr("Preferences"));
    m_languageLabel->setText(tr("Language"));
    m_language->setItemText(0, tr("System default"));
    m_autosaveLabel->setText(tr("Autosave every"));
    m_autosave->setSuffix(tr(" min"));
    m_autosave->setSpecialValueText(tr("Never"));
    m_autosave->setToolTip(
        tr("Unsaved work is written to a recovery file this often; after a crash Marionette "
           "offers to recover it"));
    m_antialiasingLabel->setText(tr("Smooth edges"));
    m_antialiasing->setItemText(0, tr("Automatic"));
    m_antialiasing->setItemText(1, tr("On"));
    m_antialiasing->setItemText(2, tr("Off"));
    const QString renderer = openGlRendererName();
    m_antialiasing->setToolTip(
        tr("Multisampling in the 3D views. Automatic leaves it off on a software OpenGL "
           "renderer, where it makes every frame much slower. This computer's renderer: %1. "
           "Takes effect the next time Marionette starts.")
            .arg(renderer.isEmpty() ? tr("unknown") : renderer));
}

void PreferencesDialog::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QDialog::changeEvent(event);
}

} // namespace marionette
