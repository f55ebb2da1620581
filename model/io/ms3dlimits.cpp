// checkMs3dLimits (declared in ms3dwriter.h): what the writer refuses before writing anything.

#include "ms3dwriter.h"

#include "ms3dcursor.h"
#include "ms3dhierarchy.h"

#include <QCoreApplication>

#include <limits>

namespace marionette {

namespace {

/// Gives the free functions below the translation context "Ms3dWriter".
class Ms3dWriter
{
    Q_DECLARE_TR_FUNCTIONS(Ms3dWriter)
};

QString latin1(const QByteArray &bytes)
{
    return QString::fromLatin1(bytes);
}

bool allFinite(const float *values, int n)
{
    for (int i = 0; i < n; ++i)
        if (!ms3dFinite(values[i]))
            return false;
    return true;
}

// The checks below run over every element of big models: the message (a translated string
// with arguments) is only built once a check has failed, hence the callables.

/// Checks one fixed-size string field; what() names it for the message.
template <typename What>
bool checkName(const QByteArray &name, int maxLength, What what, QString *problem)
{
    if (name.size() > maxLength) {
        *problem = Ms3dWriter::tr("%1 '%2' is %3 bytes long: MS3D holds at most %4")
                       .arg(what(), latin1(name))
                       .arg(name.size())
                       .arg(maxLength);
        return false;
    }
    if (name.contains('\0')) {
        *problem = Ms3dWriter::tr("%1 '%2' contains a NUL byte").arg(what(), latin1(name));
        return false;
    }
    return true;
}

template <typename What> bool checkCount(qsizetype count, int limit, What what, QString *problem)
{
    if (count <= limit)
        return true;
    *problem = Ms3dWriter::tr("%1 %2: MS3D holds at most %3").arg(count).arg(what()).arg(limit);
    return false;
}

/// index must be in [0, limit), or -1 when minusOneAllowed.
template <typename What>
bool checkIndex(int index, qsizetype limit, bool minusOneAllowed, What what, const char *items,
                QString *problem)
{
    if ((minusOneAllowed && index == -1) || (index >= 0 && index < limit))
        return true;
    *problem = Ms3dWriter::tr("%1: index %2 is out of range (%3 %4)")
                   .arg(what())
                   .arg(index)
                   .arg(limit)
                   .arg(Ms3dWriter::tr(items));
    return false;
}

/// Comment texts carry an s32 length.
constexpr qsizetype MaxCommentLength = std::numeric_limits<qint32>::max();

bool checkComments(const QList<Ms3dComment> &list, qsizetype limit, const char *kind,
                   const char *items, QString *problem)
{
    const auto what = [&](qsizetype i) {
        return QStringLiteral("%1 %2").arg(Ms3dWriter::tr(kind)).arg(i);
    };
    for (qsizetype i = 0; i < list.size(); ++i) {
        if (!checkIndex(
                list[i].index, limit, false, [&] { return what(i); }, items, problem))
            return false;
        if (!checkCount(
                list[i].text.size(), int(MaxCommentLength),
                [&] { return Ms3dWriter::tr("bytes in %1").arg(what(i)); }, problem))
            return false;
    }
    return true;
}

bool fail(QString *problem, const QString &message)
{
    *problem = message;
    return false;
}

/// What a name or count is, for messages (only evaluated on failure).
auto text(const char *source)
{
    return [source] { return Ms3dWriter::tr(source); };
}

bool checkGeometry(const Ms3dFile &file, QString *problem)
{
    const qsizetype V = file.vertices.size();
    const qsizetype T = file.triangles.size();
    const qsizetype G = file.groups.size();
    const qsizetype M = file.materials.size();
    const qsizetype J = file.joints.size();
    for (qsizetype i = 0; i < V; ++i) {
        const Ms3dVertex &v = file.vertices[i];
        if (!allFinite(v.position, 3))
            return fail(problem,
                        Ms3dWriter::tr("vertex %1: the position is not a finite number").arg(i));
        if (!checkIndex(
                v.boneId, J, true, [&] { return Ms3dWriter::tr("vertex %1 joint").arg(i); },
                QT_TRANSLATE_NOOP("Ms3dWriter", "joints"), problem))
            return false;
    }
    for (qsizetype i = 0; i < T; ++i) {
        const Ms3dTriangle &t = file.triangles[i];
        for (int k = 0; k < 3; ++k)
            if (!checkIndex(
                    t.vertexIndices[k], V, false,
                    [&] { return Ms3dWriter::tr("triangle %1 vertex").arg(i); },
                    QT_TRANSLATE_NOOP("Ms3dWriter", "vertices"), problem))
                return false;
        if (!checkIndex(
                t.groupIndex, G, false, [&] { return Ms3dWriter::tr("triangle %1 group").arg(i); },
                QT_TRANSLATE_NOOP("Ms3dWriter", "groups"), problem))
            return false;
        if (!allFinite(&t.normals[0][0], 9) || !allFinite(t.s, 3) || !allFinite(t.t, 3))
            return fail(problem, Ms3dWriter::tr("triangle %1: a normal or texture coordinate is "
                                                "not a finite number")
                                     .arg(i));
    }
    for (qsizetype g = 0; g < G; ++g) {
        const Ms3dGroup &group = file.groups[g];
        if (!checkName(group.name, Ms3dLimits::MaxNameLength,
                       text(QT_TRANSLATE_NOOP("Ms3dWriter", "group name")), problem) ||
            !checkCount(
                group.triangleIndices.size(), Ms3dLimits::MaxGroupTriangles,
                [&] { return Ms3dWriter::tr("triangles in group '%1'").arg(latin1(group.name)); },
                problem) ||
            !checkIndex(
                group.materialIndex, M, true,
                [&] { return Ms3dWriter::tr("group %1 material").arg(g); },
                QT_TRANSLATE_NOOP("Ms3dWriter", "materials"), problem))
            return false;
        for (quint16 t : group.triangleIndices)
            if (!checkIndex(
                    t, T, false, [&] { return Ms3dWriter::tr("group %1 triangle").arg(g); },
                    QT_TRANSLATE_NOOP("Ms3dWriter", "triangles"), problem))
                return false;
    }
    for (qsizetype m = 0; m < M; ++m) {
        const Ms3dMaterial &material = file.materials[m];
        if (!checkName(material.name, Ms3dLimits::MaxNameLength,
                       text(QT_TRANSLATE_NOOP("Ms3dWriter", "material name")), problem) ||
            !checkName(material.texture, Ms3dLimits::MaxPathLength,
                       text(QT_TRANSLATE_NOOP("Ms3dWriter", "texture path")), problem) ||
            !checkName(material.alphaMap, Ms3dLimits::MaxPathLength,
                       text(QT_TRANSLATE_NOOP("Ms3dWriter", "alpha map path")), problem))
            return false;
        if (!allFinite(material.ambient, 4) || !allFinite(material.diffuse, 4) ||
            !allFinite(material.specular, 4) || !allFinite(material.emissive, 4) ||
            !ms3dFinite(material.shininess) || !ms3dFinite(material.transparency))
            return fail(problem,
                        Ms3dWriter::tr("material %1: a value is not a finite number").arg(m));
    }
    return true;
}

bool checkAnimation(const Ms3dFile &file, QString *problem)
{
    if (!ms3dFinite(file.keyframer.fps) || !ms3dFinite(file.keyframer.currentTime))
        return fail(problem,
                    Ms3dWriter::tr("the frame rate or current time is not a finite number"));
    for (const Ms3dJoint &joint : file.joints) {
        const auto keysOn = [&](const char *what) {
            return [&joint, what] { return Ms3dWriter::tr(what).arg(latin1(joint.name)); };
        };
        if (!checkName(joint.name, Ms3dLimits::MaxNameLength,
                       text(QT_TRANSLATE_NOOP("Ms3dWriter", "joint name")), problem) ||
            !checkName(joint.parentName, Ms3dLimits::MaxNameLength,
                       text(QT_TRANSLATE_NOOP("Ms3dWriter", "parent name")), problem) ||
            !checkCount(joint.rotationKeys.size(), Ms3dLimits::MaxKeysPerChannel,
                        keysOn(QT_TRANSLATE_NOOP("Ms3dWriter", "rotation keys on joint '%1'")),
                        problem) ||
            !checkCount(joint.translationKeys.size(), Ms3dLimits::MaxKeysPerChannel,
                        keysOn(QT_TRANSLATE_NOOP("Ms3dWriter", "translation keys on joint '%1'")),
                        problem))
            return false;
        bool finite = allFinite(joint.rotation, 3) && allFinite(joint.position, 3);
        for (const Ms3dKey &key : joint.rotationKeys)
            finite = finite && ms3dFinite(key.time) && allFinite(key.v, 3);
        for (const Ms3dKey &key : joint.translationKeys)
            finite = finite && ms3dFinite(key.time) && allFinite(key.v, 3);
        if (!finite)
            return fail(problem, Ms3dWriter::tr("joint '%1': a rest value or key is not a finite "
                                                "number")
                                     .arg(latin1(joint.name)));
    }
    IoError hierarchyError;
    if (!resolveMs3dParents(file, QString(), nullptr, &hierarchyError, nullptr))
        return fail(problem, hierarchyError.reason);
    return true;
}

bool checkExtensions(const Ms3dFile &file, QString *problem)
{
    const qsizetype V = file.vertices.size();
    const qsizetype J = file.joints.size();
    // The optional blocks are positional: each needs all the blocks before it.
    const bool present[] = {file.comments.present, file.vertexExtra.present,
                            file.jointExtra.present, file.modelExtra.present};
    const char *names[] = {QT_TRANSLATE_NOOP("Ms3dWriter", "comments"),
                           QT_TRANSLATE_NOOP("Ms3dWriter", "vertex extra"),
                           QT_TRANSLATE_NOOP("Ms3dWriter", "joint extra"),
                           QT_TRANSLATE_NOOP("Ms3dWriter", "model extra")};
    for (int b = 1; b < 4; ++b)
        if (present[b] && !present[b - 1])
            return fail(problem, Ms3dWriter::tr("the %1 block is present but the %2 block before "
                                                "it is not (the blocks have no IDs, only an "
                                                "order)")
                                     .arg(Ms3dWriter::tr(names[b]), Ms3dWriter::tr(names[b - 1])));
    if (file.comments.present &&
        (!checkComments(file.comments.groupComments, file.groups.size(),
                        QT_TRANSLATE_NOOP("Ms3dWriter", "group comment"),
                        QT_TRANSLATE_NOOP("Ms3dWriter", "groups"), problem) ||
         !checkComments(file.comments.materialComments, file.materials.size(),
                        QT_TRANSLATE_NOOP("Ms3dWriter", "material comment"),
                        QT_TRANSLATE_NOOP("Ms3dWriter", "materials"), problem) ||
         !checkComments(file.comments.jointComments, J,
                        QT_TRANSLATE_NOOP("Ms3dWriter", "joint comment"),
                        QT_TRANSLATE_NOOP("Ms3dWriter", "joints"), problem)))
        return false;
    if (file.comments.present && file.comments.hasModelComment &&
        !checkCount(file.comments.modelComment.size(), int(MaxCommentLength),
                    text(QT_TRANSLATE_NOOP("Ms3dWriter", "bytes in the model comment")), problem))
        return false;
    if (file.vertexExtra.present) {
        if (file.vertexExtra.records.size() != V)
            return fail(problem,
                        Ms3dWriter::tr("the vertex extra block has %1 records for %2 vertices")
                            .arg(file.vertexExtra.records.size())
                            .arg(V));
        if (ms3dVertexExtraRecordSize(file.vertexExtra.subVersion) == 0)
            return fail(problem, Ms3dWriter::tr("vertex extra sub-version %1 is unknown")
                                     .arg(file.vertexExtra.subVersion));
        for (qsizetype i = 0; i < V; ++i)
            for (int k = 0; k < 3; ++k)
                if (!checkIndex(
                        file.vertexExtra.records[i].boneIds[k], J, true,
                        [&] { return Ms3dWriter::tr("vertex %1 extra joint").arg(i); },
                        QT_TRANSLATE_NOOP("Ms3dWriter", "joints"), problem))
                    return false;
    }
    if (file.jointExtra.present) {
        if (file.jointExtra.colors.size() != J)
            return fail(problem,
                        Ms3dWriter::tr("the joint extra block has %1 colours for %2 joints")
                            .arg(file.jointExtra.colors.size())
                            .arg(J));
        for (const auto &color : file.jointExtra.colors)
            if (!allFinite(color.data(), 3))
                return fail(problem, Ms3dWriter::tr("a joint colour is not a finite number"));
    }
    if (file.modelExtra.present &&
        (!ms3dFinite(file.modelExtra.jointSize) || !ms3dFinite(file.modelExtra.alphaRef)))
        return fail(problem,
                    Ms3dWriter::tr("the joint size or alpha reference is not a finite number"));
    return true;
}

} // namespace

bool checkMs3dLimits(const Ms3dFile &file, QString *problem)
{
    QString local;
    if (!problem)
        problem = &local;
    return checkCount(file.vertices.size(), Ms3dLimits::MaxVertices,
                      text(QT_TRANSLATE_NOOP("Ms3dWriter", "vertices")), problem) &&
           checkCount(file.triangles.size(), Ms3dLimits::MaxTriangles,
                      text(QT_TRANSLATE_NOOP("Ms3dWriter", "triangles")), problem) &&
           checkCount(file.groups.size(), Ms3dLimits::MaxGroups,
                      text(QT_TRANSLATE_NOOP("Ms3dWriter", "groups")), problem) &&
           checkCount(file.materials.size(), Ms3dLimits::MaxMaterials,
                      text(QT_TRANSLATE_NOOP("Ms3dWriter", "materials")), problem) &&
           checkCount(file.joints.size(), Ms3dLimits::MaxJoints,
                      text(QT_TRANSLATE_NOOP("Ms3dWriter", "joints")), problem) &&
           checkGeometry(file, problem) && checkAnimation(file, problem) &&
           checkExtensions(file, problem);
}

} // namespace marionette
