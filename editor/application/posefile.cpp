#include "editor/application/posefile.h"

#include "kinematics/rotation.h"
#include "model/rig.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace marionette {

bool applyPoseFile(const QString &path, Rig *rig, QString *error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = file.errorString();
        return false;
    }
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(file.readAll(), &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        *error = QCoreApplication::translate("PoseFile", "not JSON: %1 at offset %2")
                     .arg(parseError.errorString())
                     .arg(parseError.offset);
        return false;
    }
    const QJsonValue angles = document.object().value(QLatin1String("angles_deg"));
    if (!document.isObject() || !angles.isObject()) {
        *error = QCoreApplication::translate(
            "PoseFile", "expected a JSON object with an \"angles_deg\" object");
        return false;
    }
    std::vector<RigJoint> joints = rig->joints();
    const QJsonObject o = angles.toObject();
    for (auto it = o.begin(); it != o.end(); ++it) {
        JointId id = rig->findByName(it.key());
        if (!id.isValid())
            id = rig->findByHanimName(it.key());
        if (!id.isValid()) {
            *error = QCoreApplication::translate("PoseFile", "unknown joint '%1'").arg(it.key());
            return false;
        }
        QJsonArray values;
        if (it.value().isDouble())
            values.append(it.value());
        else if (it.value().isArray())
            values = it.value().toArray();
        bool ok = !values.isEmpty() && values.size() <= 3;
        bool finite = true;
        for (const QJsonValue &v : values) {
            ok = ok && v.isDouble();
            finite = finite && std::isfinite(v.toDouble());
        }
        if (!ok) {
            *error = QCoreApplication::translate(
                         "PoseFile", "joint '%1': angles must be 1 to 3 numbers (degrees)")
                         .arg(it.key());
            return false;
        }
        if (!finite) {
            *error = QCoreApplication::translate("PoseFile",
                                                 "joint '%1': an angle is not a finite number")
                         .arg(it.key());
            return false;
        }
        Eigen::Vector3d a = Eigen::Vector3d::Zero();
        for (int k = 0; k < values.size(); ++k)
            a[k] = degreesToRadians(values[k].toDouble());
        joints[rig->indexOf(id)].pose = a;
    }
    return rig->setJoints(std::move(joints), error);
}

} // namespace marionette
