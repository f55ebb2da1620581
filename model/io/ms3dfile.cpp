#include "ms3dfile.h"

namespace marionette {

int ms3dVertexExtraRecordSize(qint32 subVersion)
{
    switch (subVersion) {
    case 1:
        return 6;
    case 2:
        return 10;
    case 3:
        return 14;
    default:
        return 0;
    }
}

QList<qint64> ms3dJointRecordOffsets(const Ms3dFile &file)
{
    // The layout has no chunk headers: a joint's offset follows from the size of everything
    // before it (format doc §2 and §10).
    qint64 offset =
        14 + 2 + 15 * qint64(file.vertices.size()) + 2 + 70 * qint64(file.triangles.size());
    offset += 2;
    for (const Ms3dGroup &group : file.groups)
        offset += 36 + 2 * qint64(group.triangleIndices.size());
    offset += 2 + 361 * qint64(file.materials.size()) + 12 + 2;
    QList<qint64> offsets;
    offsets.reserve(file.joints.size());
    for (const Ms3dJoint &joint : file.joints) {
        offsets.append(offset);
        offset += 93 + 16 * (qint64(joint.rotationKeys.size()) + joint.translationKeys.size());
    }
    return offsets;
}

} // namespace marionette
