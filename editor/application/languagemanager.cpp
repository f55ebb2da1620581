#include "editor/application/languagemanager.h"

#include <QCoreApplication>
#include <QEvent>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace marionette {

LanguageManager::LanguageManager(QObject *parent) : QObject(parent) {}

LanguageManager::~LanguageManager()
{
    if (m_app)
        QCoreApplication::removeTranslator(m_app.get());
    if (m_qt)
        QCoreApplication::removeTranslator(m_qt.get());
}

QStringList LanguageManager::availableLanguages()
{
    return {QStringLiteral("en"), QStringLiteral("es")};
}

QString LanguageManager::nativeName(const QString &code)
{
    // Each language is named in itself, so a user who cannot read the current one finds theirs.
    const QString name = QLocale(code).nativeLanguageName();
    return name.isEmpty() ? code : name.left(1).toUpper() + name.mid(1);
}

QString LanguageManager::setLanguage(const QString &code)
{
    QString language = code;
    if (language.isEmpty()) {
        const QString system = QLocale::system().name().section(QLatin1Char('_'), 0, 0);
        language = availableLanguages().contains(system) ? system : QStringLiteral("en");
    }
    if (!availableLanguages().contains(language))
        language = QStringLiteral("en");

    if (m_app) {
        QCoreApplication::removeTranslator(m_app.get());
        m_app.reset();
    }
    if (m_qt) {
        QCoreApplication::removeTranslator(m_qt.get());
        m_qt.reset();
    }
    m_current = language;
    if (language != QLatin1String("en"))
        install(language);
    // Qt announces a translator change only once the event loop runs, and then by posting
    // LanguageChange to the windows. Announce it in any case and deliver it now, so that every
    // widget is retranslated when this returns (before exec(), in scripted runs and tests too).
    QEvent change(QEvent::LanguageChange);
    QCoreApplication::sendEvent(QCoreApplication::instance(), &change);
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
    return m_current;
}

void LanguageManager::install(const QString &language)
{
    auto qt = std::make_unique<QTranslator>();
    if (qt->load(QLocale(language), QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt.get());
        m_qt = std::move(qt);
    }
    auto app = std::make_unique<QTranslator>();
    if (app->load(QStringLiteral(":/i18n/marionette_%1.qm").arg(language))) {
        QCoreApplication::installTranslator(app.get());
        m_app = std::move(app);
    }
}

} // namespace marionette
