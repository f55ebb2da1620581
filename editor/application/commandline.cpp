#include "editor/application/commandline.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QRegularExpression>

namespace marionette {

bool CommandLine::parseView(const QString &name, std::optional<ViewKind> *view)
{
    const QString n = name.toLower();
    if (n == QLatin1String("quad"))
        *view = std::nullopt;
    else if (n == QLatin1String("front"))
        *view = ViewKind::Front;
    else if (n == QLatin1String("side"))
        *view = ViewKind::Side;
    else if (n == QLatin1String("top"))
        *view = ViewKind::Top;
    else if (n == QLatin1String("perspective"))
        *view = ViewKind::Perspective;
    else
        return false;
    return true;
}

bool CommandLine::parseShading(const QString &name, ShadingMode *mode)
{
    const QString n = name.toLower();
    if (n == QLatin1String("solid"))
        *mode = ShadingMode::Solid;
    else if (n == QLatin1String("wireframe"))
        *mode = ShadingMode::Wireframe;
    else if (n == QLatin1String("solid-wireframe"))
        *mode = ShadingMode::SolidWireframe;
    else if (n == QLatin1String("xray"))
        *mode = ShadingMode::XRay;
    else if (n == QLatin1String("textured"))
        *mode = ShadingMode::Textured;
    else
        return false;
    return true;
}

bool CommandLine::parseSize(const QString &text, QSize *size)
{
    static const QRegularExpression re(QStringLiteral("^(\\d{1,5})[xX](\\d{1,5})$"));
    const QRegularExpressionMatch match = re.match(text.trimmed());
    if (!match.hasMatch())
        return false;
    const int w = match.captured(1).toInt();
    const int h = match.captured(2).toInt();
    if (w < 16 || h < 16 || w > 8192 || h > 8192)
        return false;
    *size = QSize(w, h);
    return true;
}

CommandLine::Outcome CommandLine::parse(const QStringList &arguments, CommandLineOptions *out,
                                        QString *message)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "CommandLine", "Modelling and rigging editor for H-Anim humanoid virtual agents."));
    const QCommandLineOption helpOption = parser.addHelpOption();
    const QCommandLineOption versionOption = parser.addVersionOption();
    const QCommandLineOption screenshotOption(
        QStringLiteral("screenshot"),
        QCoreApplication::translate("CommandLine",
                                    "Render the views of FILE to the PNG <out> and exit."),
        QStringLiteral("out"));
    const QCommandLineOption viewOption(
        QStringLiteral("view"),
        QCoreApplication::translate("CommandLine",
                                    "View to render: front, side, top, perspective or quad."),
        QStringLiteral("view"), QStringLiteral("quad"));
    const QCommandLineOption sizeOption(
        QStringLiteral("size"),
        QCoreApplication::translate("CommandLine", "Screenshot size in pixels, e.g. 1280x800."),
        QStringLiteral("WxH"), QStringLiteral("1280x800"));
    const QCommandLineOption shadingOption(
        QStringLiteral("shading"),
        QCoreApplication::translate(
            "CommandLine", "Shading: solid, wireframe, solid-wireframe, xray or textured."),
        QStringLiteral("mode"), QStringLiteral("solid"));
    const QCommandLineOption windowOption(
        QStringLiteral("window"),
        QCoreApplication::translate("CommandLine",
                                    "Screenshot the whole main window instead of the views."));
    const QCommandLineOption importOption(
        QStringLiteral("import"),
        QCoreApplication::translate("CommandLine", "Import the mesh <mesh> after opening."),
        QStringLiteral("mesh"));
    const QCommandLineOption weightsOption(
        QStringLiteral("weights"),
        QCoreApplication::translate(
            "CommandLine",
            "Colour the mesh by the weights of <joint> (joint or H-Anim name; \"influences\": by "
            "influence count)."),
        QStringLiteral("joint"));
    const QCommandLineOption poseOption(
        QStringLiteral("pose"),
        QCoreApplication::translate(
            "CommandLine",
            "Pose the skeleton from <pose.json> ({\"angles_deg\": {joint: [x, y, z]}}, the format "
            "of marionette-cli pose) before rendering."),
        QStringLiteral("pose.json"));
    const QCommandLineOption limitsOption(
        QStringLiteral("limits"),
        QCoreApplication::translate("CommandLine",
                                    "Draw the limit gizmo of <joint> (joint or H-Anim name)."),
        QStringLiteral("joint"));
    parser.addOptions({screenshotOption, viewOption, sizeOption, shadingOption, windowOption,
                       importOption, weightsOption, poseOption, limitsOption});
    parser.addPositionalArgument(
        QStringLiteral("FILE"),
        QCoreApplication::translate("CommandLine",
                                    "Project (.ms3d) or mesh to open; none: the sample humanoid."),
        QStringLiteral("[FILE]"));

    if (!parser.parse(arguments)) {
        *message = parser.errorText();
        return Outcome::UsageError;
    }
    if (parser.isSet(helpOption)) {
        *message = parser.helpText();
        return Outcome::Exit;
    }
    if (parser.isSet(versionOption)) {
        *message = QStringLiteral("%1 %2\n").arg(QCoreApplication::applicationName(),
                                                 QCoreApplication::applicationVersion());
        return Outcome::Exit;
    }
    CommandLineOptions options;
    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1) {
        *message =
            QCoreApplication::translate("CommandLine", "Expected at most one FILE, got %1: %2")
                .arg(positional.size())
                .arg(positional.join(QLatin1Char(' ')));
        return Outcome::UsageError;
    }
    if (!positional.isEmpty())
        options.file = positional.first();
    options.screenshotPath = parser.value(screenshotOption);
    if (parser.isSet(screenshotOption) && options.screenshotPath.isEmpty()) {
        *message = QCoreApplication::translate("CommandLine", "--screenshot needs a file name.");
        return Outcome::UsageError;
    }
    if (!parseView(parser.value(viewOption), &options.view)) {
        *message = QCoreApplication::translate(
                       "CommandLine",
                       "Unknown view '%1' (expected front, side, top, perspective or quad).")
                       .arg(parser.value(viewOption));
        return Outcome::UsageError;
    }
    if (!parseSize(parser.value(sizeOption), &options.size)) {
        *message = QCoreApplication::translate(
                       "CommandLine",
                       "Bad --size '%1' (expected WxH, each between 16 and 8192, e.g. 1280x800).")
                       .arg(parser.value(sizeOption));
        return Outcome::UsageError;
    }
    if (!parseShading(parser.value(shadingOption), &options.shading)) {
        *message = QCoreApplication::translate(
                       "CommandLine",
                       "Unknown shading '%1' (expected solid, wireframe, solid-wireframe, xray or "
                       "textured).")
                       .arg(parser.value(shadingOption));
        return Outcome::UsageError;
    }
    options.wholeWindow = parser.isSet(windowOption);
    options.importMesh = parser.value(importOption);
    options.weightsJoint = parser.value(weightsOption);
    if (parser.isSet(weightsOption) && options.weightsJoint.isEmpty()) {
        *message = QCoreApplication::translate("CommandLine", "--weights needs a joint name.");
        return Outcome::UsageError;
    }
    options.posePath = parser.value(poseOption);
    if (parser.isSet(poseOption) && options.posePath.isEmpty()) {
        *message = QCoreApplication::translate("CommandLine", "--pose needs a file name.");
        return Outcome::UsageError;
    }
    options.limitsJoint = parser.value(limitsOption);
    if (parser.isSet(limitsOption) && options.limitsJoint.isEmpty()) {
        *message = QCoreApplication::translate("CommandLine", "--limits needs a joint name.");
        return Outcome::UsageError;
    }
    *out = options;
    return Outcome::Run;
}

} // namespace marionette
