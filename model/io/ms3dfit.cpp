#include "ms3dfit.h"

#include "ms3dfile.h"
#include "ms3dnames.h"

#include "model/documentcontent.h"
#include "model/meshproperties.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QSet>

namespace marionette {
namespace {

QString tr(const char *text)
{
    // Every literal passed here is marked QT_TRANSLATE_NOOP("Ms3dFit", ...) or written as a
    // QCoreApplication::translate() call, so lupdate files it under this context.
    return QCoreApplication::translate("Ms3dFit", text);
}

bool storablePath(const QString &path)
{
    if (path.size() > Ms3dLimits::MaxPathLength)
        return false;
    for (QChar c : path) {
        if (c.unicode() == 0 || c.unicode() > 0xff)
            return false;
    }
    return true;
}

// A path MS3D can hold: the file name alone (textures are looked up beside the project too),
// made storable; empty when even that does not fit.
QString shortenedPath(const QString &path)
{
    const QString name = Ms3dNames::safe(
        QFileInfo(QString(path).replace(QLatin1Char('\\'), QLatin1Char('/'))).fileName());
    return storablePath(name) ? name : QString();
}

void countProblem(std::vector<Ms3dFitProblem> *out, Ms3dFitProblem::Kind kind, qint64 count,
                  int limit, const char *text)
{
    if (count > limit)
        out->push_back({kind, -1, tr(text).arg(count).arg(limit), false});
}

} // namespace

std::vector<Ms3dFitProblem> ms3dFitProblems(const DocumentContent &content)
{
    using Kind = Ms3dFitProblem::Kind;
    std::vector<Ms3dFitProblem> out;
    const Mesh &mesh = content.mesh;
    countProblem(&out, Kind::Vertices, meshprops::sourceVertexCount(mesh), Ms3dLimits::MaxVertices,
                 QT_TRANSLATE_NOOP("Ms3dFit", "%1 vertices: MS3D holds at most %2"));
    countProblem(&out, Kind::Triangles, qint64(mesh.n_faces()), Ms3dLimits::MaxTriangles,
                 QT_TRANSLATE_NOOP("Ms3dFit", "%1 triangles: MS3D holds at most %2"));
    countProblem(&out, Kind::Groups, qint64(content.groups.size()), Ms3dLimits::MaxGroups,
                 QT_TRANSLATE_NOOP("Ms3dFit", "%1 groups: MS3D holds at most %2"));
    countProblem(&out, Kind::Materials, qint64(content.materials.size()), Ms3dLimits::MaxMaterials,
                 QT_TRANSLATE_NOOP("Ms3dFit", "%1 materials: MS3D holds at most %2"));
    countProblem(&out, Kind::Joints, content.rig.jointCount(), Ms3dLimits::MaxJoints,
                 QT_TRANSLATE_NOOP("Ms3dFit", "%1 joints: MS3D holds at most %2"));
    {
        std::vector<qint64> perGroup(content.groups.size(), 0);
        for (int g : meshprops::faceGroup(mesh)) {
            if (g >= 0 && size_t(g) < perGroup.size())
                ++perGroup[size_t(g)];
        }
        for (size_t g = 0; g < perGroup.size(); ++g) {
            if (perGroup[g] > Ms3dLimits::MaxGroupTriangles)
                out.push_back(
                    {Kind::GroupTriangles, int(g),
                     QCoreApplication::translate(
                         "Ms3dFit", "group “%1” has %2 triangles: MS3D holds at most %3 per group")
                         .arg(content.groups[g].name)
                         .arg(perGroup[g])
                         .arg(Ms3dLimits::MaxGroupTriangles),
                     false});
        }
    }
    for (size_t g = 0; g < content.groups.size(); ++g) {
        if (!Ms3dNames::fits(content.groups[g].name))
            out.push_back(
                {Kind::GroupName, int(g),
                 QCoreApplication::translate(
                     "Ms3dFit", "group name “%1”: MS3D stores at most 31 Latin-1 characters")
                     .arg(content.groups[g].name),
                 true});
    }
    for (size_t m = 0; m < content.materials.size(); ++m) {
        const Material &material = content.materials[m];
        if (!Ms3dNames::fits(material.name))
            out.push_back(
                {Kind::MaterialName, int(m),
                 QCoreApplication::translate(
                     "Ms3dFit", "material name “%1”: MS3D stores at most 31 Latin-1 characters")
                     .arg(material.name),
                 true});
        for (const QString *path : {&material.texture, &material.alphaMap}) {
            if (!storablePath(*path))
                out.push_back(
                    {Kind::TexturePath, int(m),
                     QCoreApplication::translate(
                         "Ms3dFit", "texture path “%1”: MS3D stores at most 127 Latin-1 characters")
                         .arg(*path),
                     !shortenedPath(*path).isEmpty()});
        }
    }
    QSet<QString> jointNames;
    for (int i = 0; i < content.rig.jointCount(); ++i) {
        const RigJoint &j = content.rig.joints()[size_t(i)];
        if (j.name.isEmpty() || !Ms3dNames::fits(j.name) || jointNames.contains(j.name))
            out.push_back(
                {Kind::JointName, i,
                 QCoreApplication::translate(
                     "Ms3dFit",
                     "joint name “%1”: MS3D needs a unique name of at most 31 Latin-1 characters")
                     .arg(j.name),
                 true});
        jointNames.insert(j.name);
        const auto keys = content.animation.keys.constFind(j.id);
        if (keys != content.animation.keys.cend() &&
            (keys->rotation.size() > size_t(Ms3dLimits::MaxKeysPerChannel) ||
             keys->translation.size() > size_t(Ms3dLimits::MaxKeysPerChannel)))
            out.push_back({Kind::Keys, i,
                           QCoreApplication::translate(
                               "Ms3dFit", "joint “%1” has more than %2 keys in a channel")
                               .arg(j.name)
                               .arg(Ms3dLimits::MaxKeysPerChannel),
                           false});
    }
    const auto weights = meshprops::weights(mesh);
    const int vertexCount = std::min<int>(meshprops::sourceVertexCount(mesh), int(weights.size()));
    for (int v = 0; v < vertexCount; ++v) {
        if (!weights[v].isQuantisedToPercent()) {
            out.push_back(
                {Kind::Weights, v,
                 QCoreApplication::translate(
                     "Ms3dFit", "vertex %1 has weights that are not whole percents (MS3D stores "
                                "whole percents)")
                     .arg(v),
                 true});
            break; // one line says it; the fit rounds them all
        }
    }
    return out;
}

Ms3dFit planMs3dFit(const DocumentContent &content)
{
    Ms3dFit fit;
    // `base` is what the fix starts from (an empty joint name starts as "joint").
    auto names = [&](const QStringList &list, const QStringList &base, bool unique,
                     const char *what, std::vector<std::pair<int, QString>> *changes) {
        const QStringList fixedNames = Ms3dNames::fixed(base, unique, nullptr);
        for (qsizetype i = 0; i < list.size(); ++i) {
            if (fixedNames[i] == list[i])
                continue;
            changes->emplace_back(int(i), fixedNames[i]);
            fit.report << tr(what).arg(list[i], fixedNames[i]);
        }
    };
    QStringList list;
    for (const MeshGroup &g : content.groups)
        list << g.name;
    names(list, list, false, "group “%1” renamed “%2”", &fit.groupNames);
    list.clear();
    for (const Material &m : content.materials)
        list << m.name;
    names(list, list, false, "material “%1” renamed “%2”", &fit.materialNames);
    list.clear();
    QStringList base;
    for (const RigJoint &j : content.rig.joints()) {
        list << j.name;
        base << (j.name.isEmpty() ? QStringLiteral("joint") : j.name);
    }
    std::vector<std::pair<int, QString>> jointChanges;
    names(list, base, true, "joint “%1” renamed “%2”", &jointChanges);
    for (const auto &[index, name] : jointChanges)
        fit.jointNames.emplace_back(content.rig.joints()[size_t(index)].id, name);
    for (size_t m = 0; m < content.materials.size(); ++m) {
        const Material &material = content.materials[m];
        const std::pair<const QString *, std::vector<std::pair<int, QString>> *> paths[] = {
            {&material.texture, &fit.texturePaths}, {&material.alphaMap, &fit.alphaMapPaths}};
        for (const auto &[path, changes] : paths) {
            if (storablePath(*path))
                continue;
            const QString shortened = shortenedPath(*path);
            if (shortened.isEmpty())
                continue;
            changes->emplace_back(int(m), shortened);
            fit.report << QCoreApplication::translate("Ms3dFit",
                                                      "texture path “%1” shortened to “%2”")
                              .arg(*path, shortened);
        }
    }
    const auto weights = meshprops::weights(content.mesh);
    for (size_t v = 0; v < weights.size(); ++v) {
        const SkinInfluences quantised = weights[v].quantisedToPercent();
        if (quantised == weights[v])
            continue;
        fit.weightVertices.push_back(int(v));
        fit.weights.push_back(quantised);
    }
    if (!fit.weightVertices.empty())
        fit.report << QCoreApplication::translate("Ms3dFit",
                                                  "%n vertices: weights rounded to whole percents",
                                                  nullptr, int(fit.weightVertices.size()));
    return fit;
}

void applyMs3dFit(const Ms3dFit &fit, DocumentContent *content)
{
    for (const auto &[g, name] : fit.groupNames)
        content->groups[size_t(g)].name = name;
    for (const auto &[m, name] : fit.materialNames)
        content->materials[size_t(m)].name = name;
    for (const auto &[m, path] : fit.texturePaths)
        content->materials[size_t(m)].texture = path;
    for (const auto &[m, path] : fit.alphaMapPaths)
        content->materials[size_t(m)].alphaMap = path;
    for (const auto &[id, name] : fit.jointNames) {
        if (const RigJoint *joint = content->rig.joint(id)) {
            RigJoint renamed = *joint;
            renamed.name = name;
            content->rig.setJoint(renamed);
        }
    }
    auto weights = meshprops::weights(content->mesh);
    for (size_t i = 0; i < fit.weightVertices.size(); ++i)
        weights[size_t(fit.weightVertices[i])] = fit.weights[i];
}

} // namespace marionette
