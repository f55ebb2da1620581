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
      m_languageLabel(new QLabel(this)), m_autosaveLabel(new QLabel(this)),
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

    auto *form = new QFormLayout;
    form->addRow(m_languageLabel, m_language);
    form->addRow(m_autosaveLabel, m_autosave);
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
}

void PreferencesDialog::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QDialog::changeEvent(event);
}

} // namespace marionette
