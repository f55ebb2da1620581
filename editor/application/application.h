#pragma once

namespace marionette {

/// Process-wide setup shared by main() and the GUI tests, so both run the same editor.
class Application
{
public:
    /// Registers the embedded resources (icons, translations). The editor is a static library:
    /// without an explicit reference the linker would drop the resource objects.
    static void initResources();
    /// Organisation, application and display name, version, desktop file name, window icon.
    /// These decide where QSettings and QStandardPaths::AppDataLocation live.
    static void setIdentity();
};

} // namespace marionette
