#include "ms3dhierarchy.h"

#include <QCoreApplication>
#include <QHash>

namespace marionette {

namespace {

QString latin1(const QByteArray &bytes)
{
    return QString::fromLatin1(bytes);
}

} // namespace

bool resolveMs3dParents(const Ms3dFile &file, const QString &fileNameForMessages,
                        QList<int> *parents, IoError *error, QStringList *warnings)
{
    const qsizetype count = file.joints.size();
    QList<int> result(count, -1);

    // Exact names first; the first joint with a name wins (names should be unique).
    QHash<QByteArray, int> byName;
    QHash<QByteArray, int> byFoldedName;
    byName.reserve(count);
    byFoldedName.reserve(count);
    for (int j = 0; j < count; ++j) {
        const QByteArray &name = file.joints[j].name;
        const auto existing = byName.constFind(name);
        if (existing != byName.constEnd()) {
            if (warnings)
                warnings->append(QCoreApplication::translate(
                                     "Ms3dReader",
                                     "joint %1 has the same name '%2' as joint %3; children "
                                     "attach to joint %3")
                                     .arg(j)
                                     .arg(latin1(name))
                                     .arg(existing.value()));
            continue;
        }
        byName.insert(name, j);
        // Latin-1 lower-casing is what QByteArray's case-insensitive compare does too.
        byFoldedName.insert(latin1(name).toLower().toLatin1(), j);
    }

    for (int j = 0; j < count; ++j) {
        const Ms3dJoint &joint = file.joints[j];
        if (joint.parentName.isEmpty())
            continue;
        auto found = byName.constFind(joint.parentName);
        if (found != byName.constEnd()) {
            result[j] = found.value();
            continue;
        }
        found = byFoldedName.constFind(latin1(joint.parentName).toLower().toLatin1());
        if (found != byFoldedName.constEnd()) {
            result[j] = found.value();
            if (warnings)
                warnings->append(
                    QCoreApplication::translate(
                        "Ms3dReader", "joint '%1': parent '%2' matched joint '%3' ignoring case")
                        .arg(latin1(joint.name), latin1(joint.parentName),
                             latin1(file.joints[found.value()].name)));
            continue;
        }
        if (warnings)
            warnings->append(
                QCoreApplication::translate("Ms3dReader",
                                            "joint '%1': parent '%2' not found; treated as a root")
                    .arg(latin1(joint.name), latin1(joint.parentName)));
    }

    // Cycle detection by colouring: 0 = unvisited, 1 = on the current walk, 2 = known acyclic.
    QList<quint8> state(count, 0);
    for (int start = 0; start < count; ++start) {
        if (state[start] != 0)
            continue;
        int j = start;
        while (j >= 0 && state[j] == 0) {
            state[j] = 1;
            j = result[j];
        }
        if (j >= 0 && state[j] == 1) {
            // j is on a cycle reached from start: report its lowest-index member.
            int lowest = j;
            for (int k = result[j]; k != j; k = result[k])
                lowest = std::min(lowest, k);
            QString path = latin1(file.joints[lowest].name);
            for (int k = result[lowest]; k != lowest; k = result[k])
                path += QStringLiteral(" → ") + latin1(file.joints[k].name);
            path += QStringLiteral(" → ") + latin1(file.joints[lowest].name);
            if (error) {
                error->file = fileNameForMessages;
                error->section = QStringLiteral("joints");
                error->offset = ms3dJointRecordOffsets(file).value(lowest, -1);
                error->reason = QCoreApplication::translate(
                                    "Ms3dReader", "joint '%1' is its own ancestor (cycle %2)")
                                    .arg(latin1(file.joints[lowest].name), path);
            }
            return false;
        }
        for (int k = start; k >= 0 && state[k] == 1; k = result[k])
            state[k] = 2;
    }

    if (parents)
        *parents = std::move(result);
    return true;
}

} // namespace marionette
