#pragma once

#include "editor/viewport/viewportantialiasing.h"

#include <QString>

namespace marionette {

/// The user's preferences, kept in QSettings ("preferences/..."). Plain value: load, edit, save.
struct Preferences
{
    /// Interface language: "en", "es", or empty for the system language.
    QString language;
    /// Minutes between autosaves to the recovery file; 0 turns autosave off.
    int autosaveMinutes = 3;
    /// Multisampled edges in the 3D views; read when a window's views are made (at start).
    Antialiasing antialiasing = Antialiasing::Automatic;

    static Preferences load();
    void save() const;

    /// The autosave interval in milliseconds (0 = off). The environment variable
    /// MARIONETTE_AUTOSAVE_INTERVAL_MS, when set, wins: scripted runs and tests use it so they
    /// need not wait minutes.
    int autosaveIntervalMs() const;

    friend bool operator==(const Preferences &, const Preferences &) = default;
};

} // namespace marionette
