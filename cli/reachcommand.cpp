#include "reachcommand.h"

#include "clicommand.h"
#include "cliio.h"
#include "modelfiles.h"
#include "posejson.h"

#include "model/documentcontent.h"
#include "model/io/pointcloudwriter.h"
#include "model/meshbuilder.h"

#include "kinematics/kinematicchain.h"
#include "kinematics/reachjob.h"
#include "kinematics/voxelhull.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QHash>
#include <QJsonArray>
#include <QJsonObject>

using namespace marionette;

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(ReachCommand)
};

QJsonArray triple(const Eigen::Vector3d &v)
{
    return {v.x(), v.y(), v.z()};
}

/// The hull's squares as a triangle mesh, corners shared between squares.
void hullMesh(const VoxelHull &hull, Mesh *mesh)
{
    MeshBuilder builder;
    QHash<quint64, int> corners;
    auto vertex = [&](const Eigen::Vector3d &p) {
        const Eigen::Vector3d g = (p - hull.origin) / hull.voxelSize;
        const quint64 key = quint64(std::llround(g.x())) | (quint64(std::llround(g.y())) << 21) |
                            (quint64(std::llround(g.z())) << 42);
        const auto it = corners.constFind(key);
        if (it != corners.cend())
            return *it;
        const int v = builder.addVertex(OpenMesh::Vec3f(float(p.x()), float(p.y()), float(p.z())));
        corners.insert(key, v);
        return v;
    };
    for (const auto &square : hull.surface()) {
        const int a = vertex(square[0]), b = vertex(square[1]), c = vertex(square[2]),
                  d = vertex(square[3]);
        builder.addTriangle(a, b, c);
        builder.addTriangle(a, c, d);
    }
    builder.finish(mesh);
}

} // namespace

int reachCommand(const QStringList &arguments)
{
    const QString command = QStringLiteral("reach");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        Text::tr("marionette-cli reach: the reach envelope of a joint: where random poses of the "
                 "joints above it, within their limits, put it."));
    parser.addPositionalArgument(QStringLiteral("IN"),
                                 Text::tr("Skeleton (SKEL.json) or rigged model (.ms3d)."));
    parser.addPositionalArgument(QStringLiteral("OUT"), Text::tr("Point cloud to write (.ply)."));
    const QCommandLineOption effectorOption(
        QStringLiteral("effector"), Text::tr("Joint whose reach is sampled."), Text::tr("joint"));
    const QCommandLineOption samplesOption(QStringLiteral("samples"),
                                           Text::tr("Number of random poses (1 to 10000000)."),
                                           Text::tr("n"));
    const QCommandLineOption chainOption(
        QStringLiteral("chain"),
        Text::tr("Number of joints above the effector that move (default: up to the first pinned "
                 "joint or the root)."),
        Text::tr("n"));
    const QCommandLineOption pinOption(
        QStringLiteral("pin"), Text::tr("Joint that stays where it is (repeat, or commas)."),
        Text::tr("joint"));
    const QCommandLineOption seedOption(QStringLiteral("seed"),
                                        Text::tr("Random seed (default 1)."), Text::tr("n"));
    const QCommandLineOption poseOption(
        QStringLiteral("pose"), Text::tr("Pose of the joints that do not move (POSE.json)."),
        Text::tr("file"));
    const QCommandLineOption hullOption(
        QStringLiteral("hull"), Text::tr("Also write the voxel hull's surface (a mesh file)."),
        Text::tr("file"));
    const QCommandLineOption voxelOption(
        QStringLiteral("voxel"),
        Text::tr("Voxel size of the hull in model units (default: 1/40 of the cloud's extent)."),
        Text::tr("size"));
    parser.addOptions({effectorOption, samplesOption, chainOption, pinOption, seedOption,
                       poseOption, hullOption, voxelOption});
    const QString synopsis =
        Text::tr("marionette-cli reach IN --effector J --samples N OUT.ply [--chain N] [--pin J…] "
                 "[--seed S] [--hull HULL.obj [--voxel SIZE]]");
    if (const int code = cliio::parseArguments(parser, command, synopsis, arguments,
                                               {QStringLiteral("IN"), QStringLiteral("OUT")});
        code >= 0)
        return code;
    if (!parser.isSet(effectorOption) || !parser.isSet(samplesOption)) {
        cliio::printUsageError(command, Text::tr("--effector and --samples are required"), parser);
        return CliBadUsage;
    }
    bool ok = false;
    const long long samples = parser.value(samplesOption).toLongLong(&ok);
    if (!ok || samples < 1 || samples > 10000000) {
        cliio::printUsageError(
            command, Text::tr("--samples must be a whole number from 1 to 10000000"), parser);
        return CliBadUsage;
    }
    int chainLength = 0;
    if (parser.isSet(chainOption)) {
        chainLength = parser.value(chainOption).toInt(&ok);
        if (!ok || chainLength < 1) {
            cliio::printUsageError(command, Text::tr("--chain must be a whole number of 1 or more"),
                                   parser);
            return CliBadUsage;
        }
    }
    qulonglong seed = 1;
    if (parser.isSet(seedOption)) {
        seed = parser.value(seedOption).toULongLong(&ok);
        if (!ok) {
            cliio::printUsageError(command, Text::tr("--seed must be a whole number of 0 or more"),
                                   parser);
            return CliBadUsage;
        }
    }
    double voxel = 0.0;
    if (parser.isSet(voxelOption)) {
        voxel = parser.value(voxelOption).toDouble(&ok);
        if (!ok || !(voxel > 0.0) || !std::isfinite(voxel) || !parser.isSet(hullOption)) {
            cliio::printUsageError(
                command, Text::tr("--voxel must be a positive size, with --hull"), parser);
            return CliBadUsage;
        }
    }
    const QString in = parser.positionalArguments().at(0);
    const QString out = parser.positionalArguments().at(1);
    const QString hullPath = parser.value(hullOption);
    if (!out.endsWith(QLatin1String(".ply"), Qt::CaseInsensitive)) {
        cliio::printUsageError(command, Text::tr("OUT must be a .ply file"), parser);
        return CliBadUsage;
    }
    if (!hullPath.isEmpty() &&
        (!modelfiles::checkWritable(hullPath) || modelfiles::isProjectFile(hullPath))) {
        if (modelfiles::isProjectFile(hullPath))
            cliio::printUsageError(command, Text::tr("--hull must be a mesh file"), parser);
        return modelfiles::isProjectFile(hullPath) ? CliBadUsage : CliBadInput;
    }

    const std::optional<Skeleton> skeleton = modelfiles::loadSkeleton(in);
    if (!skeleton)
        return CliBadInput;
    const int effector = skeleton->indexOf(parser.value(effectorOption).toStdString());
    if (effector < 0) {
        cliio::printInputError(in, Text::tr("no joint '%1'").arg(parser.value(effectorOption)));
        return CliBadInput;
    }
    std::vector<int> pinned;
    for (const QString &name : cliio::listValues(parser, pinOption.names().first())) {
        const int j = skeleton->indexOf(name.toStdString());
        if (j < 0) {
            cliio::printInputError(in, Text::tr("no joint '%1'").arg(name));
            return CliBadInput;
        }
        pinned.push_back(j);
    }
    Pose pose = Pose::rest(*skeleton);
    QString error;
    if (parser.isSet(poseOption) &&
        !posejson::readFile(parser.value(poseOption), *skeleton, &pose, &error)) {
        cliio::printInputError(parser.value(poseOption), error);
        return CliBadInput;
    }

    const int count = skeleton->jointCount();
    std::vector<Eigen::Matrix4d> world(count);
    std::vector<int> chain(count);
    std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(samples));
    ReachJob job;
    job.skeleton = &*skeleton;
    job.endEffector = effector;
    job.chainLength = chainLength;
    job.pinned = pinned;
    job.seed = seed;
    job.angles = pose.angles;
    job.world = world;
    job.chain = chain;
    job.points = points;
    const ChainSelection selection{effector, -1, chainLength, pinned};
    const int chainCount = buildMovingChain(*skeleton, selection, chain);
    if (chainCount < 2) {
        cliio::printUsageError(
            command,
            Text::tr("no joint can move '%1' (it is a root, or the pins block every joint above "
                     "it)")
                .arg(parser.value(effectorOption)),
            parser);
        return CliBadUsage;
    }
    job.run();

    IoError ioError;
    if (!writePointCloudPly(out, points, &ioError)) {
        modelfiles::printIoError(out, ioError);
        return CliBadInput;
    }
    Eigen::Vector3d lo = points[0], hi = points[0];
    for (const Eigen::Vector3d &p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    QJsonArray chainNames;
    for (int c = 0; c + 1 < chainCount; ++c)
        chainNames.append(QString::fromStdString(skeleton->names()[chain[c]]));
    QJsonObject hullJson;
    if (!hullPath.isEmpty()) {
        const double size = voxel > 0 ? voxel : std::max((hi - lo).maxCoeff() / 40.0, 1e-6);
        const VoxelHull hull = voxelHull(points, size);
        DocumentContent hullContent;
        hullMesh(hull, &hullContent.mesh);
        if (!modelfiles::write(hullPath, hullContent))
            return CliBadInput;
        hullJson = {{QStringLiteral("output"), hullPath},
                    {QStringLiteral("voxel"), hull.voxelSize},
                    {QStringLiteral("voxels"), hull.solidCount},
                    {QStringLiteral("volume"), hull.volume()}};
    }
    cliio::printJson({{QStringLiteral("output"), out},
                      {QStringLiteral("effector"), parser.value(effectorOption)},
                      {QStringLiteral("samples"), static_cast<qint64>(samples)},
                      {QStringLiteral("chain"), chainNames},
                      {QStringLiteral("min"), triple(lo)},
                      {QStringLiteral("max"), triple(hi)},
                      {QStringLiteral("hull"), hullJson.isEmpty() ? QJsonValue() : hullJson}});
    return CliSuccess;
}
