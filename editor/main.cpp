// marionette: the editor. `marionette [--screenshot OUT.png] [--view V] [--size WxH] [FILE]`.
#include "editor/application/application.h"
#include "editor/application/commandline.h"
#include "editor/application/editorstate.h"
#include "editor/application/languagemanager.h"
#include "editor/application/mainwindow.h"
#include "editor/application/preferences.h"
#include "editor/application/screenshotrenderer.h"
#include "editor/viewport/viewportwidget.h"

#include <QApplication>
#include <QTextStream>
#include <QTimer>

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    marionette::Application::initResources();
    marionette::Application::setIdentity();

    marionette::LanguageManager languages;
    const marionette::Preferences preferences = marionette::Preferences::load();
    languages.setLanguage(preferences.language);
    marionette::setViewportAntialiasing(preferences.antialiasing);

    marionette::CommandLineOptions options;
    QString message;
    switch (marionette::CommandLine::parse(QCoreApplication::arguments(), &options, &message)) {
    case marionette::CommandLine::Outcome::Exit:
        QTextStream(stdout) << message;
        return 0;
    case marionette::CommandLine::Outcome::UsageError:
        QTextStream(stderr) << "marionette: " << message << "\n"
                            << QCoreApplication::translate("CommandLine",
                                                           "Try 'marionette --help'.")
                            << "\n";
        return 2;
    case marionette::CommandLine::Outcome::Run:
        break;
    }

    if (options.screenshot()) {
        // A picture is made once and kept: smooth edges even on a software renderer, where
        // the editor leaves them off for speed, unless the user turned them off.
        if (preferences.antialiasing == marionette::Antialiasing::Automatic)
            marionette::setViewportAntialiasing(marionette::Antialiasing::On);
        return marionette::ScreenshotRenderer::run(options);
    }

    marionette::MainWindow window(&languages);
    // --view and --shading also choose how the editor's views start.
    if (options.view)
        window.viewport()->maximiseView(*options.view);
    window.editorState()->setShadingMode(options.shading);
    window.show();
    // After the window is up: the recovery offer and any error dialog have a parent to sit on.
    QTimer::singleShot(0, &window, [&window, options] {
        // Autosave first: recovered work is then written to this session's recovery file at
        // once (a session never offers its own file, only those of dead sessions).
        window.startAutosave();
        window.offerRecovery();
        if (!options.file.isEmpty())
            window.openFile(options.file);
        if (!options.importMesh.isEmpty())
            window.importFile(options.importMesh);
    });
    return app.exec();
}
