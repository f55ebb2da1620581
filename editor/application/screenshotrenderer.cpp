#include "editor/application/screenshotrenderer.h"

#include "editor/application/commandline.h"
#include "editor/application/editorstate.h"
#include "editor/application/mainwindow.h"
#include "editor/application/posefile.h"
#include "editor/application/samplecontent.h"
#include "editor/application/userprompts.h"
#include "editor/viewport/viewportwidget.h"

#include "model/document.h"
#include "model/io/formatregistry.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QImage>
#include <QScreen>
#include <QTextStream>
#include <QWindow>

namespace marionette {

namespace {

int fail(const QString &message)
{
    QTextStream(stderr) << "marionette: " << message << "\n";
    return 1;
}

/// Processes events until `window` is exposed (or `timeoutMs` passed).
bool waitExposed(QWindow *window, int timeoutMs)
{
    QElapsedTimer timer;
    timer.start();
    while (window && !window->isExposed() && timer.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return window && window->isExposed();
}

void showViews(ViewportWidget *viewport, const CommandLineOptions &options)
{
    if (options.view)
        viewport->maximiseView(*options.view);
    else
        viewport->showQuad();
    viewport->frameAll();
}

bool save(const QImage &image, const QString &path, QString *error)
{
    if (image.isNull()) {
        *error = QCoreApplication::translate("ScreenshotRenderer",
                                             "the views did not render (no frame in time)");
        return false;
    }
    if (!image.save(path, "PNG")) {
        *error = QCoreApplication::translate("ScreenshotRenderer", "cannot write %1")
                     .arg(QDir::toNativeSeparators(path));
        return false;
    }
    return true;
}

/// The joint called `name` (joint or H-Anim name) in `state`'s document, or an error naming the
/// file.
JointId namedJoint(const CommandLineOptions &options, EditorState *state, const QString &name,
                   QString *error)
{
    const Rig &rig = state->document()->rig();
    JointId joint = rig.findByName(name);
    if (!joint.isValid())
        joint = rig.findByHanimName(name);
    if (!joint.isValid())
        *error =
            QCoreApplication::translate("ScreenshotRenderer", "%1 has no joint called %2")
                .arg(options.file.isEmpty()
                         ? QCoreApplication::translate("ScreenshotRenderer", "the sample humanoid")
                         : QDir::toNativeSeparators(options.file),
                     name);
    return joint;
}

/// Applies --limits: JOINT's limit gizmo (its frame drawn as the pose has it).
bool showLimits(const CommandLineOptions &options, EditorState *state, QString *error)
{
    if (options.limitsJoint.isEmpty())
        return true;
    const JointId joint = namedJoint(options, state, options.limitsJoint, error);
    if (!joint.isValid())
        return false;
    state->selectJoint(joint);
    state->setLimitGizmoDisplay(LimitGizmoDisplay::Selected);
    return true;
}

/// Applies --pose to `content`: false and an error naming the pose file.
bool applyPose(const CommandLineOptions &options, DocumentContent *content, QString *error)
{
    if (options.posePath.isEmpty())
        return true;
    QString problem;
    if (applyPoseFile(options.posePath, &content->rig, &problem))
        return true;
    *error = QStringLiteral("%1: %2").arg(QDir::toNativeSeparators(options.posePath), problem);
    return false;
}

/// Applies --weights to `state`: the heat map of a joint (by name or H-Anim name) selected as
/// the current one, or the influence counts. False with a message for an unknown joint.
bool showWeights(const CommandLineOptions &options, EditorState *state, QString *error)
{
    if (options.weightsJoint.isEmpty())
        return true;
    if (options.weightsJoint == QLatin1String("influences")) {
        state->setWeightDisplay(WeightDisplay::InfluenceCount);
        return true;
    }
    const Rig &rig = state->document()->rig();
    JointId joint = rig.findByName(options.weightsJoint);
    if (!joint.isValid())
        joint = rig.findByHanimName(options.weightsJoint);
    if (!joint.isValid()) {
        *error =
            QCoreApplication::translate("ScreenshotRenderer", "%1 has no joint called %2")
                .arg(options.file.isEmpty()
                         ? QCoreApplication::translate("ScreenshotRenderer", "the sample humanoid")
                         : QDir::toNativeSeparators(options.file),
                     options.weightsJoint);
        return false;
    }
    state->selectJoint(joint);
    state->setWeightDisplay(WeightDisplay::ActiveJoint);
    return true;
}

} // namespace

int ScreenshotRenderer::run(const CommandLineOptions &options)
{
    DocumentContent content;
    if (options.file.isEmpty()) {
        content = SampleContent::make();
    } else {
        IoError error;
        QStringList warnings;
        if (!FormatRegistry::readFile(options.file, &content, &error, &warnings))
            return fail(error.message());
        for (const QString &warning : warnings)
            QTextStream(stderr) << "marionette: " << options.file << ": " << warning << "\n";
    }

    QString error;
    if (!applyPose(options, &content, &error))
        return fail(error);
    if (options.wholeWindow) {
        // The whole editor, as a user sees it (menus, panels): for the README.
        MainWindow window;
        window.prompts()->setMessageHandler(
            [](UserPrompts::Severity, const QString &, const QString &text) {
                QTextStream(stderr) << "marionette: " << text << "\n";
            });
        window.document()->resetContent(std::move(content), options.file);
        if (!options.importMesh.isEmpty() && !window.importFile(options.importMesh))
            return 1;
        window.editorState()->setShadingMode(options.shading);
        if (!showWeights(options, window.editorState(), &error) ||
            !showLimits(options, window.editorState(), &error))
            return fail(error);
        window.resize(options.size);
        window.show();
        if (!waitExposed(window.windowHandle(), 10000))
            return fail(
                QCoreApplication::translate("ScreenshotRenderer", "the window was never shown"));
        showViews(window.viewport(), options);
        // One rendered frame proves the 3D views are drawn before the screen is grabbed.
        if (window.viewport()->captureFrame().isNull())
            return fail(QCoreApplication::translate("ScreenshotRenderer",
                                                    "the views did not render (no frame in time)"));
        QCoreApplication::processEvents();
        const QImage image = window.screen()->grabWindow(window.winId()).toImage();
        if (!save(image, options.screenshotPath, &error))
            return fail(error);
        return 0;
    }

    Document document;
    document.resetContent(std::move(content), options.file);
    EditorState state;
    state.setDocument(&document);
    state.setShadingMode(options.shading);
    if (!showWeights(options, &state, &error) || !showLimits(options, &state, &error))
        return fail(error);
    ViewportWidget viewport(&state);
    // Missing or broken textures: the faces draw in their material colour, the file is named.
    QObject::connect(&viewport, &ViewportWidget::textureProblems, [](const QStringList &problems) {
        for (const QString &problem : problems)
            QTextStream(stderr) << "marionette: " << problem << "\n";
    });
    viewport.resize(options.size);
    viewport.show();
    if (!waitExposed(viewport.windowHandle(), 10000))
        return fail(
            QCoreApplication::translate("ScreenshotRenderer", "the views were never shown"));
    showViews(&viewport, options);
    // The first frames after showing may come before the scene's buffers are uploaded: render
    // one to warm up, then the one that is saved.
    viewport.captureFrame();
    if (!save(viewport.captureFrame(), options.screenshotPath, &error))
        return fail(error);
    return 0;
}

} // namespace marionette
