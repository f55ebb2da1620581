#include "skeletonjson.h"

#include "jsonutil.h"

#include "kinematics/rotation.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>

#include <cmath>

namespace skeletonjson {

using namespace marionette;

namespace {

// Translation context "SkeletonJson" for lupdate and QCoreApplication::translate().
class Text
{
    Q_DECLARE_TR_FUNCTIONS(SkeletonJson)
};

QString jointLabel(int index, const QString &name)
{
    return name.isEmpty() ? Text::tr("joint #%1").arg(index) : Text::tr("joint '%1'").arg(name);
}

const char *const kAxisNames[3] = {"x", "y", "z"};

bool parseLimits(const QJsonValue &value, const QString &who, DofLimits *limits, QString *error)
{
    if (value.isUndefined() || value.isNull())
        return true;
    if (!value.isObject()) {
        *error = Text::tr("%1: 'limits_deg' must be an object like {\"x\": [min, max]}").arg(who);
        return false;
    }
    const QJsonObject o = value.toObject();
    for (int axis = 0; axis < 3; ++axis) {
        const QString key = QLatin1String(kAxisNames[axis]);
        const QJsonValue v = o.value(key);
        if (v.isUndefined())
            continue;
        const QJsonArray a = v.toArray();
        if (!v.isArray() || a.size() != 2 || !a[0].isDouble() || !a[1].isDouble()) {
            *error = Text::tr("%1: 'limits_deg.%2' must be [min, max] in degrees").arg(who, key);
            return false;
        }
        const double lo = a[0].toDouble(), hi = a[1].toDouble();
        switch (AxisLimit::checkDegrees(lo, hi)) {
        case LimitIssue::None:
            break;
        case LimitIssue::NotFinite:
            *error = Text::tr("%1: 'limits_deg.%2' is not a finite number").arg(who, key);
            return false;
        case LimitIssue::BeyondFullTurn:
            *error = Text::tr("%1: 'limits_deg.%2' [%3, %4] is beyond ±360 degrees")
                         .arg(who, key)
                         .arg(lo)
                         .arg(hi);
            return false;
        case LimitIssue::MinGreaterThanMax:
            *error = Text::tr("%1: 'limits_deg.%2' min %3 is greater than max %4")
                         .arg(who, key)
                         .arg(lo)
                         .arg(hi);
            return false;
        }
        AxisLimit::fromDegrees(lo, hi, &limits->axis[axis], nullptr);
    }
    return true;
}

/// "locked": ["x", "z"] (a hinge locks "x"); in "swing_twist", ["twist", "swing"].
bool parseLockNames(const QJsonValue &value, const QString &who, const QString &key,
                    const QStringList &names, std::vector<bool> *locked, QString *error)
{
    locked->assign(names.size(), false);
    if (value.isUndefined())
        return true;
    bool ok = value.isArray();
    for (const QJsonValue &v : value.toArray()) {
        const int i = names.indexOf(v.toString());
        ok = ok && v.isString() && i >= 0;
        if (ok)
            (*locked)[i] = true;
    }
    if (!ok)
        *error = Text::tr("%1: '%2' must be an array of names from: %3")
                     .arg(who, key, names.join(QStringLiteral(", ")));
    return ok;
}

bool unitVector(const QJsonValue &value, Eigen::Vector3d *out)
{
    return jsonutil::readVector3(value, out) && out->norm() > 1e-12 && out->allFinite() &&
           (*out = out->normalized(), true);
}

/// "swing_twist": {"twist_axis": [x, y, z], "swing_axis": [x, y, z] (optional),
/// "twist_deg": [min, max], "swing_deg": [+u, +v, -u, -v] or one number, "locked": [...]}.
bool parseSwingTwist(const QJsonValue &value, const QString &who, SwingTwistLimit *out,
                     QString *error)
{
    if (!value.isObject()) {
        *error = Text::tr("%1: 'swing_twist' must be an object").arg(who);
        return false;
    }
    const QJsonObject o = value.toObject();
    Eigen::Vector3d twistAxis;
    if (!unitVector(o.value(QLatin1String("twist_axis")), &twistAxis)) {
        *error = Text::tr("%1: 'swing_twist.twist_axis' must be 3 numbers, not all zero (the "
                          "bone's direction)")
                     .arg(who);
        return false;
    }
    SwingTwistLimit st = SwingTwistLimit::aroundAxis(twistAxis);
    const QJsonValue swingAxis = o.value(QLatin1String("swing_axis"));
    if (!swingAxis.isUndefined()) {
        Eigen::Vector3d u;
        if (!jsonutil::readVector3(swingAxis, &u) ||
            (u - u.dot(st.twistAxis) * st.twistAxis).norm() < 1e-9 * std::max(1.0, u.norm())) {
            *error = Text::tr("%1: 'swing_twist.swing_axis' must be 3 numbers not along the twist "
                              "axis")
                         .arg(who);
            return false;
        }
        st.swingAxis = (u - u.dot(st.twistAxis) * st.twistAxis).normalized();
    }
    const QJsonValue twist = o.value(QLatin1String("twist_deg"));
    if (!twist.isUndefined()) {
        const QJsonArray a = twist.toArray();
        const double lo = a.size() == 2 ? a[0].toDouble(NAN) : NAN;
        const double hi = a.size() == 2 ? a[1].toDouble(NAN) : NAN;
        if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi || lo < -180 || hi > 180) {
            *error = Text::tr("%1: 'swing_twist.twist_deg' must be [min, max] with -180 <= min "
                              "<= max <= 180")
                         .arg(who);
            return false;
        }
        st.twist = {degreesToRadians(lo), degreesToRadians(hi)};
    }
    const QJsonValue swing = o.value(QLatin1String("swing_deg"));
    if (!swing.isUndefined()) {
        QJsonArray a = swing.toArray();
        if (swing.isDouble())
            a = {swing, swing, swing, swing};
        bool ok = a.size() == 4;
        for (int k = 0; ok && k < 4; ++k) {
            const double h = a[k].toDouble(NAN);
            ok = std::isfinite(h) && h >= 0 && h <= 180;
            st.swing[k] = degreesToRadians(h);
        }
        if (!ok) {
            *error = Text::tr("%1: 'swing_twist.swing_deg' must be 4 half-angles (towards +u, +v, "
                              "-u, -v) or one, each from 0 to 180 degrees")
                         .arg(who);
            return false;
        }
    }
    std::vector<bool> locked;
    if (!parseLockNames(o.value(QLatin1String("locked")), who, QStringLiteral("swing_twist.locked"),
                        {QStringLiteral("twist"), QStringLiteral("swing")}, &locked, error))
        return false;
    st.twistLocked = locked[0];
    st.swingLocked = locked[1];
    *out = st;
    return true;
}

bool parseJoint(const QJsonValue &value, int index, JointDescription *j, QString *error)
{
    if (!value.isObject()) {
        *error = Text::tr("joint #%1: not an object").arg(index);
        return false;
    }
    const QJsonObject o = value.toObject();
    const QJsonValue name = o.value(QLatin1String("name"));
    if (!name.isString()) {
        *error = Text::tr("joint #%1: 'name' is missing or not a string").arg(index);
        return false;
    }
    j->name = name.toString().toStdString();
    const QString who = jointLabel(index, name.toString());

    const QJsonValue parent = o.value(QLatin1String("parent"));
    if (parent.isString()) {
        j->parent = parent.toString().toStdString();
        if (j->parent.empty()) {
            *error = Text::tr("%1: 'parent' is empty (use null for a root)").arg(who);
            return false;
        }
    } else if (!parent.isNull() && !parent.isUndefined()) {
        *error = Text::tr("%1: 'parent' must be a joint name or null").arg(who);
        return false;
    }

    const QJsonValue offset = o.value(QLatin1String("offset"));
    if (!offset.isUndefined() && !jsonutil::readVector3(offset, &j->offset)) {
        *error = Text::tr("%1: 'offset' must be an array of 3 numbers (metres)").arg(who);
        return false;
    }
    const QJsonValue rest = o.value(QLatin1String("rest_rotation_deg"));
    Eigen::Vector3d restDeg = Eigen::Vector3d::Zero();
    if (!rest.isUndefined() && !jsonutil::readVector3(rest, &restDeg)) {
        *error =
            Text::tr("%1: 'rest_rotation_deg' must be an array of 3 numbers (degrees)").arg(who);
        return false;
    }
    j->restRotation = restDeg.unaryExpr([](double d) { return degreesToRadians(d); });

    const QJsonValue type = o.value(QLatin1String("type"));
    if (!type.isUndefined()) {
        if (!type.isString()) {
            *error = Text::tr("%1: 'type' must be a string: ball, hinge or fixed").arg(who);
            return false;
        }
        const auto t = jointTypeFromName(type.toString().toStdString());
        if (!t) {
            *error = Text::tr("%1: unknown type '%2' (expected ball, hinge or fixed)")
                         .arg(who, type.toString());
            return false;
        }
        j->type = *t;
    }
    const QJsonValue axis = o.value(QLatin1String("axis"));
    if (!axis.isUndefined() && !jsonutil::readVector3(axis, &j->axis)) {
        *error = Text::tr("%1: 'axis' must be an array of 3 numbers").arg(who);
        return false;
    }
    if (!parseLimits(o.value(QLatin1String("limits_deg")), who, &j->limits, error))
        return false;
    std::vector<bool> locked;
    if (!parseLockNames(o.value(QLatin1String("locked")), who, QStringLiteral("locked"),
                        {QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")}, &locked,
                        error))
        return false;
    for (int k = 0; k < 3; ++k)
        j->limits.locked[k] = locked[k];
    const QJsonValue swingTwist = o.value(QLatin1String("swing_twist"));
    if (!swingTwist.isUndefined()) {
        if (!parseSwingTwist(swingTwist, who, &j->limits.swingTwist, error))
            return false;
        j->limits.mode = LimitMode::SwingTwist;
    }
    const QJsonValue mode = o.value(QLatin1String("limit_mode"));
    if (!mode.isUndefined()) {
        const auto m = limitModeFromName(mode.toString().toStdString());
        if (!m) {
            *error = Text::tr("%1: 'limit_mode' must be euler_box or swing_twist").arg(who);
            return false;
        }
        if (*m == LimitMode::SwingTwist && swingTwist.isUndefined()) {
            *error = Text::tr("%1: 'limit_mode' swing_twist needs a 'swing_twist' object").arg(who);
            return false;
        }
        j->limits.mode = *m;
    }
    return true;
}

} // namespace

bool parse(const QJsonDocument &document, SkeletonDescription *out, QString *error)
{
    if (!document.isObject()) {
        *error = Text::tr("expected a JSON object with a \"joints\" array");
        return false;
    }
    const QJsonValue joints = document.object().value(QLatin1String("joints"));
    if (!joints.isArray()) {
        *error = Text::tr("'joints' is missing or not an array");
        return false;
    }
    SkeletonDescription d;
    const QJsonArray a = joints.toArray();
    d.joints.resize(a.size());
    for (int i = 0; i < a.size(); ++i) {
        if (!parseJoint(a[i], i, &d.joints[i], error))
            return false;
    }
    *out = std::move(d);
    return true;
}

std::optional<Skeleton> build(const SkeletonDescription &description, QString *error)
{
    SkeletonError e;
    std::optional<Skeleton> skeleton = Skeleton::build(description, nullptr, &e);
    if (skeleton)
        return skeleton;
    const QString who = jointLabel(e.joint, QString::fromStdString(e.jointName));
    const QString detail = QString::fromStdString(e.detail);
    switch (e.issue) {
    case SkeletonIssue::EmptyName:
        *error = Text::tr("%1: empty name").arg(who);
        break;
    case SkeletonIssue::DuplicateName:
        *error = Text::tr("%1: duplicate name (also joint #%2)").arg(who, detail);
        break;
    case SkeletonIssue::UnknownParent:
        *error = Text::tr("%1: unknown parent '%2'").arg(who, detail);
        break;
    case SkeletonIssue::Cycle:
        *error = Text::tr("%1: cycle in the parent chain (%2)").arg(who, detail);
        break;
    case SkeletonIssue::NotFinite:
        *error = Text::tr("%1: a value is not finite (%2)").arg(who, detail);
        break;
    case SkeletonIssue::ZeroHingeAxis:
        *error = Text::tr("%1: hinge axis has zero length").arg(who);
        break;
    case SkeletonIssue::InvalidLimits:
        *error = Text::tr("%1: invalid limits (%2)").arg(who, detail);
        break;
    case SkeletonIssue::None:
        *error = QString::fromStdString(e.message());
        break;
    }
    return std::nullopt;
}

std::optional<Skeleton> readFile(const QString &path, QString *error)
{
    QJsonDocument document;
    if (!jsonutil::readFile(path, &document, error))
        return std::nullopt;
    SkeletonDescription description;
    if (!parse(document, &description, error))
        return std::nullopt;
    return build(description, error);
}

QJsonDocument write(const SkeletonDescription &description)
{
    auto vector = [](const Eigen::Vector3d &v) { return QJsonArray{v.x(), v.y(), v.z()}; };
    QJsonArray joints;
    for (const JointDescription &j : description.joints) {
        QJsonObject o;
        o.insert(QLatin1String("name"), QString::fromStdString(j.name));
        o.insert(QLatin1String("parent"), j.parent.empty()
                                              ? QJsonValue(QJsonValue::Null)
                                              : QJsonValue(QString::fromStdString(j.parent)));
        o.insert(QLatin1String("offset"), vector(j.offset));
        o.insert(QLatin1String("rest_rotation_deg"),
                 vector(j.restRotation.unaryExpr([](double r) { return radiansToDegrees(r); })));
        o.insert(QLatin1String("type"),
                 QString::fromLatin1(jointTypeName(j.type).data(),
                                     qsizetype(jointTypeName(j.type).size())));
        if (j.type == JointType::Hinge)
            o.insert(QLatin1String("axis"), vector(j.axis));
        QJsonObject limits;
        for (int axis = 0; axis < 3; ++axis) {
            const AxisLimit &l = j.limits.axis[axis];
            if (!l.isFree())
                limits.insert(QLatin1String(kAxisNames[axis]),
                              QJsonArray{l.minDegrees(), l.maxDegrees()});
        }
        if (!limits.isEmpty())
            o.insert(QLatin1String("limits_deg"), limits);
        QJsonArray locked;
        for (int axis = 0; axis < 3; ++axis) {
            if (j.limits.locked[axis])
                locked.append(QLatin1String(kAxisNames[axis]));
        }
        if (!locked.isEmpty())
            o.insert(QLatin1String("locked"), locked);
        const SwingTwistLimit &st = j.limits.swingTwist;
        if (j.limits.mode == LimitMode::SwingTwist || !(st == SwingTwistLimit())) {
            QJsonObject s;
            s.insert(QLatin1String("twist_axis"), vector(st.twistAxis));
            s.insert(QLatin1String("swing_axis"), vector(st.swingAxis));
            if (!st.twist.isFree())
                s.insert(QLatin1String("twist_deg"),
                         QJsonArray{st.twist.minDegrees(), st.twist.maxDegrees()});
            s.insert(QLatin1String("swing_deg"),
                     QJsonArray{radiansToDegrees(st.swing[0]), radiansToDegrees(st.swing[1]),
                                radiansToDegrees(st.swing[2]), radiansToDegrees(st.swing[3])});
            QJsonArray stLocked;
            if (st.twistLocked)
                stLocked.append(QLatin1String("twist"));
            if (st.swingLocked)
                stLocked.append(QLatin1String("swing"));
            if (!stLocked.isEmpty())
                s.insert(QLatin1String("locked"), stLocked);
            o.insert(QLatin1String("swing_twist"), s);
            if (j.limits.mode != LimitMode::SwingTwist)
                o.insert(QLatin1String("limit_mode"), QLatin1String("euler_box"));
        }
        joints.append(o);
    }
    return QJsonDocument(QJsonObject{{QLatin1String("joints"), joints}});
}

} // namespace skeletonjson
