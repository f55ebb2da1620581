#include "hanimtemplate.h"

#include "kinematics/rotation.h"

#include <QCoreApplication>
#include <QFile>
#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QJsonValue>

#include <algorithm>
#include <cmath>
#include <mutex>

// Q_INIT_RESOURCE must be used outside any namespace. marionette_model is a static library:
// without this reference the linker may drop the compiled hanim.qrc from executables.
static void initHanimResources()
{
    Q_INIT_RESOURCE(hanim);
}

namespace marionette {

namespace {

constexpr const char *kFormat = "marionette-hanim-template";
constexpr int kFormatVersion = 1;
// Far beyond any humanoid (metres): catches unit mistakes and absurd values before any math.
constexpr double kMaxCoordinate = 1.0e4;
constexpr int kMaxJoints = 1024;
constexpr int kMaxSites = 4096;

void ensureResources()
{
    static std::once_flag once;
    std::call_once(once, [] { initHanimResources(); });
}

/// Collects the first error; every message starts with the file name.
struct Parser
{
    QString fileName;
    QString error;

    bool fail(const QString &what)
    {
        if (error.isEmpty())
            error = QCoreApplication::translate("HanimTemplate", "%1: %2").arg(fileName, what);
        return false;
    }
    /// Message about one joint: "joint 3 ("l_knee"): ...".
    bool failJoint(int index, const QString &name, const QString &what)
    {
        if (name.isEmpty())
            return fail(
                QCoreApplication::translate("HanimTemplate", "joint %1: %2").arg(index).arg(what));
        return fail(QCoreApplication::translate("HanimTemplate", "joint %1 (\"%2\"): %3")
                        .arg(index)
                        .arg(name, what));
    }
};

bool readString(const QJsonObject &o, const char *key, bool required, QString *out,
                QString *problem)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined() || v.isNull()) {
        if (required) {
            *problem = QCoreApplication::translate("HanimTemplate", "\"%1\" is missing")
                           .arg(QLatin1String(key));
            return false;
        }
        out->clear();
        return true;
    }
    if (!v.isString()) {
        *problem = QCoreApplication::translate("HanimTemplate", "\"%1\" must be a string")
                       .arg(QLatin1String(key));
        return false;
    }
    *out = v.toString();
    return true;
}

bool readNumber(const QJsonValue &v, double *out)
{
    if (!v.isDouble())
        return false;
    const double d = v.toDouble();
    if (!std::isfinite(d))
        return false;
    *out = d;
    return true;
}

bool readVector(const QJsonObject &o, const char *key, Eigen::Vector3d *out, QString *problem)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (!v.isArray() || v.toArray().size() != 3) {
        *problem =
            QCoreApplication::translate("HanimTemplate", "\"%1\" must be an array of 3 numbers")
                .arg(QLatin1String(key));
        return false;
    }
    const QJsonArray a = v.toArray();
    for (int i = 0; i < 3; ++i) {
        double d = 0.0;
        if (!readNumber(a.at(i), &d)) {
            *problem = QCoreApplication::translate("HanimTemplate",
                                                   "\"%1\" must be an array of 3 finite numbers")
                           .arg(QLatin1String(key));
            return false;
        }
        if (std::abs(d) > kMaxCoordinate) {
            *problem = QCoreApplication::translate(
                           "HanimTemplate", "\"%1\" value %2 is out of range (|value| > %3 m)")
                           .arg(QLatin1String(key))
                           .arg(d)
                           .arg(kMaxCoordinate);
            return false;
        }
        (*out)[i] = d;
    }
    return true;
}

bool readLimit(const QJsonValue &v, const QString &key, AxisLimit *out, QString *problem)
{
    if (!v.isArray() || v.toArray().size() != 2) {
        *problem = QCoreApplication::translate("HanimTemplate",
                                               "limit \"%1\" must be [min, max] in degrees")
                       .arg(key);
        return false;
    }
    double lo = 0.0;
    double hi = 0.0;
    if (!readNumber(v.toArray().at(0), &lo) || !readNumber(v.toArray().at(1), &hi)) {
        *problem = QCoreApplication::translate("HanimTemplate",
                                               "limit \"%1\" must hold two finite numbers")
                       .arg(key);
        return false;
    }
    switch (AxisLimit::checkDegrees(lo, hi)) {
    case LimitIssue::None:
        break;
    case LimitIssue::NotFinite:
        *problem =
            QCoreApplication::translate("HanimTemplate", "limit \"%1\" is not finite").arg(key);
        return false;
    case LimitIssue::BeyondFullTurn:
        *problem = QCoreApplication::translate("HanimTemplate",
                                               "limit \"%1\" [%2, %3] is beyond ±360 degrees")
                       .arg(key)
                       .arg(lo)
                       .arg(hi);
        return false;
    case LimitIssue::MinGreaterThanMax:
        *problem = QCoreApplication::translate("HanimTemplate",
                                               "limit \"%1\": min %2 is greater than max %3")
                       .arg(key)
                       .arg(lo)
                       .arg(hi);
        return false;
    }
    out->min = degreesToRadians(lo);
    out->max = degreesToRadians(hi);
    return true;
}

bool readLimits(const QJsonObject &o, JointType type, DofLimits *out, QString *problem)
{
    const QJsonValue v = o.value(QLatin1String("limits_deg"));
    if (v.isUndefined() || v.isNull())
        return true; // free
    if (!v.isObject()) {
        *problem = QCoreApplication::translate("HanimTemplate", "\"limits_deg\" must be an object");
        return false;
    }
    const QJsonObject limits = v.toObject();
    for (auto it = limits.begin(); it != limits.end(); ++it) {
        const QString key = it.key();
        int axis = -1;
        if (type == JointType::Ball && key.size() == 1)
            axis = QStringLiteral("xyz").indexOf(key);
        else if (type == JointType::Hinge && key == QLatin1String("angle"))
            axis = 0;
        if (axis < 0) {
            *problem =
                QCoreApplication::translate(
                    "HanimTemplate", "\"limits_deg\" key \"%1\" does not apply to a %2 joint")
                    .arg(key, QString::fromLatin1(jointTypeName(type).data(),
                                                  jointTypeName(type).size()));
            return false;
        }
        if (!readLimit(it.value(), key, &out->axis[axis], problem))
            return false;
    }
    return true;
}

bool parseJoint(const QJsonValue &value, int index, Parser &p, HanimTemplateJoint *joint)
{
    if (!value.isObject())
        return p.failJoint(index, QString(),
                           QCoreApplication::translate("HanimTemplate", "must be an object"));
    const QJsonObject o = value.toObject();
    QString problem;
    if (!readString(o, "name", true, &joint->name, &problem))
        return p.failJoint(index, QString(), problem);
    if (joint->name.isEmpty() || joint->name.size() > 64)
        return p.failJoint(
            index, QString(),
            QCoreApplication::translate("HanimTemplate", "\"name\" must have 1 to 64 characters"));
    const QString &name = joint->name;
    if (!readString(o, "hanim1_name", false, &joint->hanim1Name, &problem) ||
        !readString(o, "parent", false, &joint->parent, &problem) ||
        !readString(o, "center_source", false, &joint->centerSource, &problem) ||
        !readString(o, "segment", false, &joint->segment, &problem) ||
        !readString(o, "limits_source", false, &joint->limitsSource, &problem))
        return p.failJoint(index, name, problem);
    const QJsonValue aliases = o.value(QLatin1String("aliases"));
    if (!aliases.isUndefined() && !aliases.isNull()) {
        if (!aliases.isArray())
            return p.failJoint(index, name,
                               QCoreApplication::translate(
                                   "HanimTemplate", "\"aliases\" must be an array of strings"));
        for (const QJsonValue &a : aliases.toArray()) {
            if (!a.isString())
                return p.failJoint(index, name,
                                   QCoreApplication::translate(
                                       "HanimTemplate", "\"aliases\" must be an array of strings"));
            joint->aliases.append(a.toString());
        }
    }
    if (!readVector(o, "center", &joint->center, &problem))
        return p.failJoint(index, name, problem);
    QString typeName;
    if (!readString(o, "type", true, &typeName, &problem))
        return p.failJoint(index, name, problem);
    const std::optional<JointType> type = jointTypeFromName(typeName.toStdString());
    if (!type)
        return p.failJoint(
            index, name,
            QCoreApplication::translate("HanimTemplate",
                                        "unknown joint type \"%1\" (expected ball, hinge or fixed)")
                .arg(typeName));
    joint->type = *type;
    if (joint->type == JointType::Hinge) {
        if (!readVector(o, "axis", &joint->axis, &problem))
            return p.failJoint(index, name, problem);
        const double norm = joint->axis.norm();
        if (!(norm > 1e-9))
            return p.failJoint(
                index, name,
                QCoreApplication::translate("HanimTemplate", "hinge \"axis\" must not be zero"));
        joint->axis /= norm;
    } else if (o.contains(QLatin1String("axis"))) {
        return p.failJoint(index, name,
                           QCoreApplication::translate(
                               "HanimTemplate", "\"axis\" is only allowed on a hinge joint"));
    }
    if (joint->type == JointType::Fixed) {
        const QJsonValue limits = o.value(QLatin1String("limits_deg"));
        if (limits.isObject() && !limits.toObject().isEmpty())
            return p.failJoint(
                index, name,
                QCoreApplication::translate("HanimTemplate", "a fixed joint cannot have limits"));
        return true;
    }
    if (!readLimits(o, joint->type, &joint->limits, &problem))
        return p.failJoint(index, name, problem);
    return true;
}

/// Resolves parents, refuses unknown parents, cycles and forests, and sorts parents-first
/// (stable, so a file already in that order keeps it).
bool buildHierarchy(Parser &p, std::vector<HanimTemplateJoint> &joints)
{
    QHash<QString, int> byName;
    for (int i = 0; i < int(joints.size()); ++i) {
        if (byName.contains(joints[i].name))
            return p.failJoint(i, joints[i].name,
                               QCoreApplication::translate(
                                   "HanimTemplate", "duplicate name (first used by joint %1)")
                                   .arg(byName.value(joints[i].name)));
        byName.insert(joints[i].name, i);
    }
    std::vector<int> parent(joints.size(), -1);
    int roots = 0;
    for (int i = 0; i < int(joints.size()); ++i) {
        const QString &pn = joints[i].parent;
        if (pn.isEmpty()) {
            ++roots;
            continue;
        }
        const auto it = byName.constFind(pn);
        if (it == byName.cend())
            return p.failJoint(
                i, joints[i].name,
                QCoreApplication::translate("HanimTemplate", "unknown parent \"%1\"").arg(pn));
        if (*it == i)
            return p.failJoint(i, joints[i].name,
                               QCoreApplication::translate("HanimTemplate", "is its own parent"));
        parent[i] = *it;
    }
    for (int i = 0; i < int(joints.size()); ++i) {
        int j = i;
        for (int steps = 0; j >= 0; ++steps) {
            if (steps > int(joints.size()))
                return p.failJoint(
                    i, joints[i].name,
                    QCoreApplication::translate("HanimTemplate", "is part of a parent cycle"));
            j = parent[j];
        }
    }
    if (roots != 1)
        return p.fail(QCoreApplication::translate(
                          "HanimTemplate", "a template needs exactly one root joint, found %1")
                          .arg(roots));
    std::vector<int> order;
    std::vector<bool> placed(joints.size(), false);
    order.reserve(joints.size());
    while (order.size() < joints.size()) {
        for (int i = 0; i < int(joints.size()); ++i) {
            if (!placed[i] && (parent[i] < 0 || placed[parent[i]])) {
                placed[i] = true;
                order.push_back(i);
            }
        }
    }
    std::vector<HanimTemplateJoint> sorted;
    sorted.reserve(joints.size());
    std::vector<int> newIndex(joints.size());
    for (int k = 0; k < int(order.size()); ++k) {
        newIndex[order[k]] = k;
        sorted.push_back(std::move(joints[order[k]]));
    }
    for (int k = 0; k < int(order.size()); ++k)
        sorted[k].parentIndex = parent[order[k]] < 0 ? -1 : newIndex[parent[order[k]]];
    joints = std::move(sorted);
    return true;
}

bool parseSites(const QJsonObject &root, Parser &p, const std::vector<HanimTemplateJoint> &joints,
                std::vector<HanimTemplateSite> *sites)
{
    const QJsonValue v = root.value(QLatin1String("sites"));
    if (v.isUndefined() || v.isNull())
        return true;
    if (!v.isArray())
        return p.fail(QCoreApplication::translate("HanimTemplate", "\"sites\" must be an array"));
    const QJsonArray array = v.toArray();
    if (array.size() > kMaxSites)
        return p.fail(
            QCoreApplication::translate("HanimTemplate", "too many sites (%1, at most %2)")
                .arg(array.size())
                .arg(kMaxSites));
    for (int i = 0; i < array.size(); ++i) {
        if (!array.at(i).isObject())
            return p.fail(
                QCoreApplication::translate("HanimTemplate", "site %1: must be an object").arg(i));
        const QJsonObject o = array.at(i).toObject();
        HanimTemplateSite site;
        QString problem;
        if (!readString(o, "name", true, &site.name, &problem) ||
            !readString(o, "hanim1_name", false, &site.hanim1Name, &problem) ||
            !readString(o, "joint", false, &site.joint, &problem) ||
            !readVector(o, "position", &site.position, &problem))
            return p.fail(
                QCoreApplication::translate("HanimTemplate", "site %1: %2").arg(i).arg(problem));
        if (!site.joint.isEmpty() &&
            std::none_of(joints.begin(), joints.end(),
                         [&](const HanimTemplateJoint &j) { return j.name == site.joint; }))
            return p.fail(QCoreApplication::translate("HanimTemplate",
                                                      "site %1 (\"%2\"): unknown joint \"%3\"")
                              .arg(i)
                              .arg(site.name, site.joint));
        sites->push_back(std::move(site));
    }
    return true;
}

/// Translated menu names of the built-in templates (the JSON holds the English text).
QString builtInDisplayName(const QString &id)
{
    static const struct
    {
        const char *id;
        const char *text;
    } names[] = {
        {"loa1", QT_TRANSLATE_NOOP("HanimTemplate", "H-Anim LOA 1 (18 joints)")},
        {"loa2", QT_TRANSLATE_NOOP("HanimTemplate", "H-Anim LOA 2 (71 joints)")},
        {"loa3", QT_TRANSLATE_NOOP("HanimTemplate", "H-Anim LOA 3 (94 joints)")},
        {"paper14", QT_TRANSLATE_NOOP("HanimTemplate", "Seed paper (14 joints)")},
    };
    for (const auto &n : names) {
        if (id == QLatin1String(n.id))
            return QCoreApplication::translate("HanimTemplate", n.text);
    }
    return QString();
}

} // namespace

QStringList HanimTemplate::availableIds()
{
    return {QStringLiteral("loa1"), QStringLiteral("loa2"), QStringLiteral("loa3"),
            QStringLiteral("paper14")};
}

bool HanimTemplate::parse(const QByteArray &json, const QString &fileName, HanimTemplate *out,
                          QString *error)
{
    Parser p{fileName, QString()};
    auto finish = [&](bool ok) {
        if (!ok && error)
            *error = p.error;
        return ok;
    };
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return finish(
            p.fail(QCoreApplication::translate("HanimTemplate", "not valid JSON at byte %1: %2")
                       .arg(parseError.offset)
                       .arg(parseError.errorString())));
    if (!doc.isObject())
        return finish(p.fail(
            QCoreApplication::translate("HanimTemplate", "the top level must be a JSON object")));
    const QJsonObject root = doc.object();
    if (root.value(QLatin1String("format")).toString() != QLatin1String(kFormat))
        return finish(
            p.fail(QCoreApplication::translate("HanimTemplate", "\"format\" must be \"%1\"")
                       .arg(QLatin1String(kFormat))));
    const QJsonValue version = root.value(QLatin1String("version"));
    if (!version.isDouble() || version.toDouble() != kFormatVersion)
        return finish(
            p.fail(QCoreApplication::translate(
                       "HanimTemplate", "unsupported \"version\" (this program reads version %1)")
                       .arg(kFormatVersion)));

    HanimTemplate t;
    QString problem;
    QString displayName;
    if (!readString(root, "id", true, &t.id, &problem) ||
        !readString(root, "display_name", false, &displayName, &problem))
        return finish(p.fail(problem));
    if (t.id.isEmpty())
        return finish(
            p.fail(QCoreApplication::translate("HanimTemplate", "\"id\" must not be empty")));
    const QJsonValue loa = root.value(QLatin1String("loa"));
    if (loa.isDouble()) {
        const double l = loa.toDouble();
        if (l != std::floor(l) || l < 0 || l > 4)
            return finish(p.fail(QCoreApplication::translate(
                "HanimTemplate", "\"loa\" must be an integer from 0 to 4 or null")));
        t.loa = int(l);
    } else if (!loa.isUndefined() && !loa.isNull()) {
        return finish(p.fail(QCoreApplication::translate(
            "HanimTemplate", "\"loa\" must be an integer from 0 to 4 or null")));
    }
    if (!readNumber(root.value(QLatin1String("height_m")), &t.height) || t.height <= 0.0 ||
        t.height > kMaxCoordinate)
        return finish(p.fail(QCoreApplication::translate(
            "HanimTemplate", "\"height_m\" must be a positive number of metres")));

    const QJsonValue jointsValue = root.value(QLatin1String("joints"));
    if (!jointsValue.isArray() || jointsValue.toArray().isEmpty())
        return finish(p.fail(
            QCoreApplication::translate("HanimTemplate", "\"joints\" must be a non-empty array")));
    const QJsonArray joints = jointsValue.toArray();
    if (joints.size() > kMaxJoints)
        return finish(
            p.fail(QCoreApplication::translate("HanimTemplate", "too many joints (%1, at most %2)")
                       .arg(joints.size())
                       .arg(kMaxJoints)));
    t.joints.resize(joints.size());
    for (int i = 0; i < joints.size(); ++i) {
        if (!parseJoint(joints.at(i), i, p, &t.joints[i]))
            return finish(false);
    }
    if (!buildHierarchy(p, t.joints) || !parseSites(root, p, t.joints, &t.sites))
        return finish(false);
    const QString translated = builtInDisplayName(t.id);
    t.displayName = !translated.isEmpty() && fileName.startsWith(QLatin1String(":/hanim/"))
                        ? translated
                        : (displayName.isEmpty() ? t.id : displayName);
    *out = std::move(t);
    return true;
}

bool HanimTemplate::loadFromFile(const QString &path, HanimTemplate *out, QString *error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error)
            *error = QCoreApplication::translate("HanimTemplate", "%1: cannot open: %2")
                         .arg(path, file.errorString());
        return false;
    }
    // A template is a few tens of kilobytes; refuse anything absurd before reading it.
    constexpr qint64 kMaxBytes = 16 * 1024 * 1024;
    if (file.size() > kMaxBytes) {
        if (error)
            *error = QCoreApplication::translate("HanimTemplate",
                                                 "%1: file too large for a template (%2 bytes)")
                         .arg(path)
                         .arg(file.size());
        return false;
    }
    return parse(file.readAll(), path, out, error);
}

bool HanimTemplate::load(const QString &id, HanimTemplate *out, QString *error)
{
    ensureResources();
    if (!availableIds().contains(id)) {
        if (error)
            *error = QCoreApplication::translate("HanimTemplate", "unknown H-Anim template \"%1\"")
                         .arg(id);
        return false;
    }
    const QString path = QStringLiteral(":/hanim/%1.json").arg(id);
    HanimTemplate t;
    if (!loadFromFile(path, &t, error))
        return false;
    if (t.id != id) {
        if (error)
            *error = QCoreApplication::translate("HanimTemplate",
                                                 "%1: \"id\" is \"%2\", expected \"%3\"")
                         .arg(path, t.id, id);
        return false;
    }
    *out = std::move(t);
    return true;
}

int HanimTemplate::indexOf(QStringView name) const
{
    for (int i = 0; i < int(joints.size()); ++i) {
        if (joints[i].name == name)
            return i;
    }
    return -1;
}

std::vector<Eigen::Vector3d> HanimTemplate::centers() const
{
    std::vector<Eigen::Vector3d> result;
    result.reserve(joints.size());
    for (const HanimTemplateJoint &j : joints)
        result.push_back(j.center);
    return result;
}

Rig HanimTemplate::toRig() const
{
    Rig rig;
    std::vector<JointId> ids(joints.size());
    for (size_t i = 0; i < joints.size(); ++i) {
        const HanimTemplateJoint &t = joints[i];
        RigJoint j;
        // The joint's own name is what MS3D stores (31 characters at most): the H-Anim 2.0 name
        // when it fits, else its H-Anim 1.1 name (e.g. "l_carpal_proximal_interphalangeal_2"
        // becomes "l_index2"). hanimName always keeps the 2.0 name.
        constexpr int kMs3dNameLength = 31;
        j.name = t.name;
        if (j.name.size() > kMs3dNameLength)
            j.name = !t.hanim1Name.isEmpty() && t.hanim1Name.size() <= kMs3dNameLength
                         ? t.hanim1Name
                         : t.name.left(kMs3dNameLength);
        j.name = rig.uniqueName(j.name);
        j.hanimName = t.name;
        j.parent = t.parentIndex >= 0 ? ids[t.parentIndex] : JointId{};
        j.offset = t.parentIndex >= 0 ? Eigen::Vector3d(t.center - joints[t.parentIndex].center)
                                      : t.center;
        j.type = t.type;
        j.axis = t.axis;
        j.limits = t.limits;
        ids[i] = rig.addJoint(std::move(j));
    }
    return rig;
}

} // namespace marionette
