#include "editor/application/preferences.h"

#include <QSettings>

#include <algorithm>

namespace marionette {

namespace {

// How the antialiasing choice is written in the settings file.
QString antialiasingKey(Antialiasing mode)
{
    switch (mode) {
    case Antialiasing::On:
        return QStringLiteral("on");
    case Antialiasing::Off:
        return QStringLiteral("off");
    case Antialiasing::Automatic:
        break;
    }
    return QStringLiteral("auto");
}

Antialiasing antialiasingFromKey(const QString &key)
{
    if (key == QLatin1String("on"))
        return Antialiasing::On;
    if (key == QLatin1String("off"))
        return Antialiasing::Off;
    return Antialiasing::Automatic; // "auto", missing or anything a hand edit left
}

} // namespace

Preferences Preferences::load()
{
    QSettings settings;
    Preferences prefs;
    prefs.language = settings.value(QStringLiteral("preferences/language")).toString();
    prefs.autosaveMinutes = std::clamp(
        settings.value(QStringLiteral("preferences/autosaveMinutes"), prefs.autosaveMinutes)
            .toInt(),
        0, 120);
    prefs.antialiasing =
        antialiasingFromKey(settings.value(QStringLiteral("preferences/antialiasing")).toString());
    return prefs;
}

void Preferences::save() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("preferences/language"), language);
    settings.setValue(QStringLiteral("preferences/autosaveMinutes"), autosaveMinutes);
    settings.setValue(QStringLiteral("preferences/antialiasing"), antialiasingKey(antialiasing));
}

int Preferences::autosaveIntervalMs() const
{
    bool ok = false;
    const int fromEnv = qEnvironmentVariableIntValue("MARIONETTE_AUTOSAVE_INTERVAL_MS", &ok);
    if (ok && fromEnv >= 0)
        return fromEnv;
    return autosaveMinutes * 60 * 1000;
}

} // namespace marionette
