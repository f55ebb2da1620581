#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

#include <memory>

class QTranslator;

namespace marionette {

/// Installs the translators of the interface language: Marionette's own (embedded, :/i18n) and
/// Qt's for the standard dialogs (from Qt's translations folder, when the system has them).
/// Switching is live: Qt sends every widget a LanguageChange event and they retranslate.
class LanguageManager : public QObject
{
    Q_OBJECT

public:
    explicit LanguageManager(QObject *parent = nullptr);
    ~LanguageManager() override;

    /// Languages Marionette is translated to ("en" is the source language).
    static QStringList availableLanguages();
    /// The language's own name ("English", "Español"), for the language chooser.
    static QString nativeName(const QString &code);

    /// Switches to `code` ("en", "es"; empty: the system language if available, else English).
    /// Returns the language now in use.
    QString setLanguage(const QString &code);
    QString currentLanguage() const { return m_current; }

private:
    void install(const QString &language);

    std::unique_ptr<QTranslator> m_app;
    std::unique_ptr<QTranslator> m_qt;
    QString m_current = QStringLiteral("en");
};

} // namespace marionette
