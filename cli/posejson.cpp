#include "posejson.h"

#include "jsonutil.h"

#include "kinematics/rotation.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>

#include <cmath>

namespace posejson {

using namespace marionette;

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(PoseJson)
};

} // namespace

bool parse(const QJsonDocument &document, const Skeleton &skeleton, Pose *out, QString *error)
{
    if (!document.isObject()) {
        *error = Text::tr("expected a JSON object with an \"angles_deg\" object");
        return false;
    }
    const QJsonValue angles = document.object().value(QLatin1String("angles_deg"));
    if (!angles.isObject()) {
        *error = Text::tr("'angles_deg' is missing or not an object");
        return false;
    }
    Pose pose = Pose::rest(skeleton);
    const QJsonObject o = angles.toObject();
    for (auto it = o.begin(); it != o.end(); ++it) {
        const int joint = skeleton.indexOf(it.key().toStdString());
        if (joint < 0) {
            *error = Text::tr("unknown joint '%1'").arg(it.key());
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
            *error = Text::tr("joint '%1': angles must be 1 to 3 numbers (degrees)").arg(it.key());
            return false;
        }
        if (!finite) {
            *error = Text::tr("joint '%1': an angle is not a finite number").arg(it.key());
            return false;
        }
        Eigen::Vector3d a = Eigen::Vector3d::Zero();
        for (int k = 0; k < values.size(); ++k)
            a[k] = degreesToRadians(values[k].toDouble());
        pose.angles[joint] = a;
    }
    *out = std::move(pose);
    return true;
}

bool readFile(const QString &path, const Skeleton &skeleton, Pose *out, QString *error)
{
    QJsonDocument document;
    return jsonutil::readFile(path, &document, error) && parse(document, skeleton, out, error);
}

QJsonObject anglesJson(const Pose &pose, const Skeleton &skeleton)
{
    QJsonObject angles;
    for (int source = 0; source < skeleton.jointCount(); ++source) {
        // In file order (QJsonObject sorts its keys anyway when printed).
        int i = 0;
        while (skeleton.sourceIndices()[i] != source)
            ++i;
        const int dofs = degreesOfFreedom(skeleton.types()[i]);
        if (dofs == 0)
            continue;
        QJsonArray values;
        for (int k = 0; k < dofs; ++k)
            values.append(radiansToDegrees(pose.angles[i][k]));
        angles.insert(QString::fromStdString(skeleton.names()[i]), values);
    }
    return angles;
}

bool writeFile(const QString &path, const Pose &pose, const Skeleton &skeleton, QString *error)
{
    const QJsonObject o{{QLatin1String("angles_deg"), anglesJson(pose, skeleton)}};
    return jsonutil::writeFile(path, QJsonDocument(o), error);
}

} // namespace posejson
