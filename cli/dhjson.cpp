#include "dhjson.h"

#include "jsonutil.h"

#include "kinematics/rotation.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>

namespace dhjson {

using namespace marionette;

namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(DhJson)
};

bool number(const QJsonObject &o, const char *key, int index, double *out, QString *error)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined()) {
        *out = 0.0;
        return true;
    }
    if (!v.isDouble()) {
        *error = Text::tr("link #%1: '%2' must be a number").arg(index).arg(QLatin1String(key));
        return false;
    }
    *out = v.toDouble();
    return true;
}

} // namespace

bool parse(const QJsonDocument &document, std::vector<DhLink> *links, std::vector<double> *q,
           QString *error)
{
    if (!document.isObject()) {
        *error = Text::tr("expected a JSON object with a \"links\" array");
        return false;
    }
    const QJsonValue value = document.object().value(QLatin1String("links"));
    if (!value.isArray()) {
        *error = Text::tr("'links' is missing or not an array");
        return false;
    }
    const QJsonArray a = value.toArray();
    std::vector<DhLink> outLinks(a.size());
    std::vector<double> outQ(a.size(), 0.0);
    for (int i = 0; i < a.size(); ++i) {
        if (!a[i].isObject()) {
            *error = Text::tr("link #%1: not an object").arg(i);
            return false;
        }
        const QJsonObject o = a[i].toObject();
        DhLink &l = outLinks[i];
        double thetaDeg, alphaDeg, qValue;
        if (!number(o, "theta_deg", i, &thetaDeg, error) || !number(o, "d", i, &l.d, error) ||
            !number(o, "a", i, &l.a, error) || !number(o, "alpha_deg", i, &alphaDeg, error) ||
            !number(o, "q", i, &qValue, error))
            return false;
        l.theta = degreesToRadians(thetaDeg);
        l.alpha = degreesToRadians(alphaDeg);
        const QJsonValue type = o.value(QLatin1String("type"));
        if (!type.isUndefined()) {
            const auto t =
                type.isString() ? dhJointTypeFromName(type.toString().toStdString()) : std::nullopt;
            if (!t) {
                *error = Text::tr("link #%1: 'type' must be \"revolute\" or \"prismatic\"").arg(i);
                return false;
            }
            l.type = *t;
        }
        outQ[i] = l.type == DhJointType::Revolute ? degreesToRadians(qValue) : qValue;
    }
    *links = std::move(outLinks);
    *q = std::move(outQ);
    return true;
}

bool readFile(const QString &path, std::vector<DhLink> *links, std::vector<double> *q,
              QString *error)
{
    QJsonDocument document;
    return jsonutil::readFile(path, &document, error) && parse(document, links, q, error);
}

} // namespace dhjson
