#include "editor/application/preferences.h"

#include <QSettings>

#include <algorithm>

namespace marionette {

Preferences Preferences::load()
{
    QSettings settings;
    Preferences prefs;
    prefs.language = settings.value(QStringLiteral("preferences/language")).toString();
    prefs.autosaveMinutes = std::clamp(
        settings.value(QStringLiteral("preferences/autosaveMinutes"), prefs.autosaveMinutes)
            .toInt(),
        0, 120);
    return prefs;
}

void Preferences::save() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("preferences/language"), language);
    settings.setValue(QStringLiteral("preferences/autosaveMinutes"), autosaveMinutes);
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
