#pragma once

#include "editor/application/editorstate.h"

#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>

namespace marionette {

/// What `marionette [options] [FILE]` asks for.
struct CommandLineOptions
{
    /// Project or mesh to open; empty: the sample humanoid.
    QString file;
    /// Mesh to import into the document after it opened (like dropping it on the window).
    QString importMesh;
    /// --screenshot OUT.png: render and exit instead of opening the editor.
    QString screenshotPath;
    /// The view to render: nullopt for the quad layout.
    std::optional<ViewKind> view;
    QSize size{1280, 800};
    /// --window: grab the whole main window (menus, panels) instead of only the 3D views.
    bool wholeWindow = false;
    /// --shading: how the mesh is drawn in the screenshot.
    ShadingMode shading = ShadingMode::Solid;
    /// --weights JOINT: colour the mesh by JOINT's weights (the heat map); "influences" colours by
    /// influence count instead. Empty: no weight colours.
    QString weightsJoint;
    /// --pose POSE.json: pose the skeleton (the `marionette-cli pose` format) before rendering.
    QString posePath;
    /// --limits JOINT: draw JOINT's limit gizmo (joint or H-Anim name).
    QString limitsJoint;

    bool screenshot() const { return !screenshotPath.isEmpty(); }
};

/// Parses the command line with QCommandLineParser.
class CommandLine
{
public:
    enum class Outcome {
        Run,        ///< options are valid: go on
        Exit,       ///< --help or --version was printed (exit 0)
        UsageError, ///< bad usage: *message names the problem (exit 2)
    };

    /// `arguments` includes the program name first (QCoreApplication::arguments()). On Exit,
    /// *message is the text to print on stdout.
    static Outcome parse(const QStringList &arguments, CommandLineOptions *out, QString *message);

    /// "front", "side", "top", "perspective" -> view; "quad" -> nullopt; false when unknown.
    static bool parseView(const QString &name, std::optional<ViewKind> *view);
    /// "solid", "wireframe", "solid-wireframe", "xray" -> mode; false when unknown.
    static bool parseShading(const QString &name, ShadingMode *mode);
    /// "WxH" with 16 <= W, H <= 8192.
    static bool parseSize(const QString &text, QSize *size);
};

} // namespace marionette
