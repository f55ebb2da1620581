#pragma once

#include "editor/application/preferences.h"

#include <QDialog>

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QSpinBox;

namespace marionette {

/// Edit the preferences: interface language (applied live), the autosave interval and smooth
/// edges in the 3D views (from the next start).
class PreferencesDialog : public QDialog
{
    Q_OBJECT

public:
    explicit PreferencesDialog(const Preferences &preferences, QWidget *parent = nullptr);

    /// The values as the user left them.
    Preferences preferences() const;

    QComboBox *languageBox() const { return m_language; }
    QSpinBox *autosaveBox() const { return m_autosave; }
    QComboBox *antialiasingBox() const { return m_antialiasing; }
    QDialogButtonBox *buttons() const { return m_buttons; }

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();

    QComboBox *m_language;
    QSpinBox *m_autosave;
    QComboBox *m_antialiasing;
    QLabel *m_languageLabel;
    QLabel *m_autosaveLabel;
    QLabel *m_antialiasingLabel;
    QDialogButtonBox *m_buttons;
};

} // namespace marionette
