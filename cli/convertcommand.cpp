#include "convertcommand.h"

#include "clicommand.h"
#include "cliio.h"
#include "modelfiles.h"

#include "model/documentcontent.h"
#include "model/io/formatregistry.h"
#include "model/meshproperties.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>

using namespace marionette;

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(ConvertCommand)
};

} // namespace

int convertCommand(const QStringList &arguments)
{
    const QString command = QStringLiteral("convert");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        Text::tr("marionette-cli convert: reads IN and writes OUT, formats chosen by extension."));
    parser.addPositionalArgument(
        QStringLiteral("IN"),
        Text::tr("File to read (%1).").arg(modelfiles::extensionList(FileFormat::Read)));
    parser.addPositionalArgument(
        QStringLiteral("OUT"),
        Text::tr("File to write (%1).").arg(modelfiles::extensionList(FileFormat::Write)));
    const QCommandLineOption compatibleOption(
        QStringLiteral("compatible"),
        Text::tr("MS3D output that every MS3D reader accepts (no comments; Assimp refuses "
                 "them), without Marionette's project data."));
    parser.addOption(compatibleOption);
    const QString synopsis = Text::tr("marionette-cli convert IN OUT [--compatible]");
    if (const int code = cliio::parseArguments(parser, command, synopsis, arguments,
                                               {QStringLiteral("IN"), QStringLiteral("OUT")});
        code >= 0)
        return code;
    const QString in = parser.positionalArguments().at(0);
    const QString out = parser.positionalArguments().at(1);

    // Refuse an output type before reading a large input for nothing.
    if (!modelfiles::checkWritable(out))
        return CliBadInput;
    WriteOptions options;
    options.compatible = parser.isSet(compatibleOption);
    options.sourceDirectory = QFileInfo(in).absolutePath(); // where textures are found
    if (options.compatible && !modelfiles::isProjectFile(out))
        modelfiles::printWarnings(out, {Text::tr("--compatible only changes MS3D output; "
                                                 "ignored")});
    DocumentContent content;
    if (!modelfiles::read(in, &content))
        return CliBadInput;
    // MS3D stores whole percents: weights from other formats (glTF's floats) are rounded the way
    // the MS3D codec rounds them, and the user is told how many vertices changed.
    const FileFormat *writer = FormatRegistry::instance().formatForPath(out, FileFormat::Write);
    if (writer && writer->id() == QLatin1String("ms3d")) {
        int rounded = 0;
        for (SkinInfluences &w : meshprops::weights(content.mesh)) {
            if (!w.isQuantisedToPercent()) {
                w = w.quantisedToPercent();
                ++rounded;
            }
        }
        if (rounded > 0)
            modelfiles::printWarnings(
                out,
                {Text::tr("%n vertices' weights rounded to whole percents, as MS3D stores them",
                          nullptr, rounded)});
    }
    if (!modelfiles::write(out, content, options))
        return CliBadInput;
    modelfiles::warnAboutMeshOnlyOutput(out, content);
    return CliSuccess;
}
