#include "marionetteblock.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace marionette {
namespace {

// Plain-text delimiters: MilkShape shows the model comment as text, so a reader of the comment
// sees what the block is and where the user's own text ends.
constexpr char kBegin[] = "-----BEGIN MARIONETTE PROJECT DATA v";
constexpr char kBeginEnd[] = "-----";
constexpr char kEnd[] = "-----END MARIONETTE PROJECT DATA-----";

QJsonArray vec(const Eigen::Vector3d &v)
{
    return {v.x(), v.y(), v.z()};
}

bool readVec(const QJsonValue &value, Eigen::Vector3d *out)
{
    const QJsonArray a = value.toArray();
    if (a.size() != 3)
        return false;
    for (int i = 0; i < 3; ++i) {
        if (!a[i].isDouble() || !std::isfinite(a[i].toDouble()))
            return false;
        (*out)[i] = a[i].toDouble();
    }
    return true;
}

QJsonArray pair(const AxisLimit &a)
{
    return {a.min, a.max};
}

bool readPair(const QJsonValue &value, AxisLimit *out)
{
    const QJsonArray a = value.toArray();
    if (a.size() != 2 || !a[0].isDouble() || !a[1].isDouble())
        return false;
    out->min = a[0].toDouble();
    out->max = a[1].toDouble();
    return true;
}

/// The limits: "limits_rad" (the box ranges, also a hinge's), and only when they are not the
/// defaults "locks" (["x", "z"]), "limit_mode" ("swing_twist") and "swing_twist" (axes, twist
/// and swing half-angles in radians, its own "locks": ["twist", "swing"]).
void encodeLimits(const DofLimits &limits, QJsonObject *o)
{
    QJsonArray ranges;
    for (const AxisLimit &a : limits.axis)
        ranges.append(pair(a));
    (*o)[QStringLiteral("limits_rad")] = ranges;
    QJsonArray locks;
    for (int k = 0; k < 3; ++k) {
        if (limits.locked[k])
            locks.append(QString(QChar(u'x' + k)));
    }
    if (!locks.isEmpty())
        (*o)[QStringLiteral("locks")] = locks;
    if (limits.mode != LimitMode::EulerBox)
        (*o)[QStringLiteral("limit_mode")] = QString::fromLatin1(limitModeName(limits.mode).data());
    const SwingTwistLimit &st = limits.swingTwist;
    if (!(st == SwingTwistLimit())) {
        QJsonArray stLocks;
        if (st.twistLocked)
            stLocks.append(QStringLiteral("twist"));
        if (st.swingLocked)
            stLocks.append(QStringLiteral("swing"));
        (*o)[QStringLiteral("swing_twist")] =
            QJsonObject{{QStringLiteral("twist_axis"), vec(st.twistAxis)},
                        {QStringLiteral("swing_axis"), vec(st.swingAxis)},
                        {QStringLiteral("twist_rad"), pair(st.twist)},
                        {QStringLiteral("swing_rad"),
                         QJsonArray{st.swing[0], st.swing[1], st.swing[2], st.swing[3]}},
                        {QStringLiteral("locks"), stLocks}};
    }
}

/// Inverse of encodeLimits(); a block without the optional keys (version 1) reads as box
/// limits without locks. False when something is present but wrong (validate() is the caller's).
bool decodeLimits(const QJsonObject &o, DofLimits *limits)
{
    const QJsonArray ranges = o.value(QStringLiteral("limits_rad")).toArray();
    if (ranges.size() != 3)
        return false;
    for (int k = 0; k < 3; ++k) {
        if (!readPair(ranges[k], &limits->axis[k]))
            return false;
    }
    const QJsonValue locks = o.value(QStringLiteral("locks"));
    if (!locks.isUndefined()) {
        if (!locks.isArray())
            return false;
        for (const QJsonValue &v : locks.toArray()) {
            const QString name = v.toString();
            if (name.size() != 1 || name[0] < u'x' || name[0] > u'z')
                return false;
            limits->locked[name[0].unicode() - u'x'] = true;
        }
    }
    const QJsonValue mode = o.value(QStringLiteral("limit_mode"));
    if (!mode.isUndefined()) {
        const auto m = limitModeFromName(mode.toString().toStdString());
        if (!m)
            return false;
        limits->mode = *m;
    }
    const QJsonValue swingTwist = o.value(QStringLiteral("swing_twist"));
    if (swingTwist.isUndefined())
        return true;
    const QJsonObject st = swingTwist.toObject();
    SwingTwistLimit &out = limits->swingTwist;
    const QJsonArray swing = st.value(QStringLiteral("swing_rad")).toArray();
    if (!readVec(st.value(QStringLiteral("twist_axis")), &out.twistAxis) ||
        !readVec(st.value(QStringLiteral("swing_axis")), &out.swingAxis) ||
        !readPair(st.value(QStringLiteral("twist_rad")), &out.twist) || swing.size() != 4)
        return false;
    for (int k = 0; k < 4; ++k) {
        if (!swing[k].isDouble())
            return false;
        out.swing[k] = swing[k].toDouble();
    }
    for (const QJsonValue &v : st.value(QStringLiteral("locks")).toArray()) {
        if (v.toString() == QLatin1String("twist"))
            out.twistLocked = true;
        else if (v.toString() == QLatin1String("swing"))
            out.swingLocked = true;
        else
            return false;
    }
    return true;
}

QJsonObject encodeJoint(const MarionetteJointData &j)
{
    QJsonObject o;
    o[QStringLiteral("name")] = j.name;
    if (!j.hanimName.isEmpty())
        o[QStringLiteral("hanim")] = j.hanimName;
    o[QStringLiteral("type")] = QString::fromLatin1(jointTypeName(j.type).data());
    o[QStringLiteral("axis")] = vec(j.axis);
    encodeLimits(j.limits, &o);
    o[QStringLiteral("pose_rad")] = vec(j.pose);
    o[QStringLiteral("offset")] = vec(j.offset);
    o[QStringLiteral("rest_rotation_rad")] = vec(j.restRotation);
    return o;
}

bool decodeJoint(const QJsonObject &o, MarionetteJointData *j, QString *problem)
{
    j->name = o.value(QStringLiteral("name")).toString();
    j->hanimName = o.value(QStringLiteral("hanim")).toString();
    const auto type = jointTypeFromName(o.value(QStringLiteral("type")).toString().toStdString());
    if (!type) {
        *problem = QCoreApplication::translate("MarionetteBlock", "joint '%1': unknown joint type")
                       .arg(j->name);
        return false;
    }
    j->type = *type;
    if (!readVec(o.value(QStringLiteral("axis")), &j->axis) || j->axis.norm() < 1e-12 ||
        !readVec(o.value(QStringLiteral("pose_rad")), &j->pose) ||
        !readVec(o.value(QStringLiteral("offset")), &j->offset) ||
        !readVec(o.value(QStringLiteral("rest_rotation_rad")), &j->restRotation)) {
        *problem =
            QCoreApplication::translate(
                "MarionetteBlock", "joint '%1': a vector is missing or not three finite numbers")
                .arg(j->name);
        return false;
    }
    if (!decodeLimits(o, &j->limits)) {
        *problem = QCoreApplication::translate(
                       "MarionetteBlock",
                       "joint '%1': the limits are not three [min, max] pairs with valid locks "
                       "and swing-twist values")
                       .arg(j->name);
        return false;
    }
    std::string why;
    if (!j->limits.validate(&why)) {
        *problem = QCoreApplication::translate("MarionetteBlock", "joint '%1': %2")
                       .arg(j->name, QString::fromStdString(why));
        return false;
    }
    return true;
}

QJsonObject encodeImage(const ReferenceImage &r)
{
    QJsonObject o;
    o[QStringLiteral("id")] = static_cast<qint64>(r.id);
    o[QStringLiteral("view")] = referenceViewName(r.view);
    o[QStringLiteral("name")] = r.name;
    o[QStringLiteral("centre")] = QJsonArray{r.centre.x(), r.centre.y()};
    o[QStringLiteral("width")] = r.width;
    o[QStringLiteral("opacity")] = r.opacity;
    o[QStringLiteral("visible")] = r.visible;
    o[QStringLiteral("locked")] = r.locked;
    o[QStringLiteral("data")] = QString::fromLatin1(r.bytes.toBase64());
    return o;
}

bool decodeImage(const QJsonObject &o, ReferenceImage *r, QString *problem)
{
    r->name = o.value(QStringLiteral("name")).toString();
    const auto view = referenceViewFromName(o.value(QStringLiteral("view")).toString());
    const QJsonArray centre = o.value(QStringLiteral("centre")).toArray();
    const double id = o.value(QStringLiteral("id")).toDouble(-1);
    r->width = o.value(QStringLiteral("width")).toDouble(NAN);
    r->opacity = o.value(QStringLiteral("opacity")).toDouble(NAN);
    if (!view || centre.size() != 2 || !centre[0].isDouble() || !centre[1].isDouble() ||
        !(id >= 1 && id < 4294967296.0) || !std::isfinite(r->width) || r->width <= 0 ||
        !(r->opacity >= 0 && r->opacity <= 1)) {
        *problem = QCoreApplication::translate("MarionetteBlock",
                                               "reference image '%1': its placement is damaged")
                       .arg(r->name);
        return false;
    }
    r->id = static_cast<std::uint32_t>(id);
    r->view = *view;
    r->centre = QPointF(centre[0].toDouble(), centre[1].toDouble());
    if (!std::isfinite(r->centre.x()) || !std::isfinite(r->centre.y())) {
        *problem = QCoreApplication::translate("MarionetteBlock",
                                               "reference image '%1': its placement is damaged")
                       .arg(r->name);
        return false;
    }
    r->visible = o.value(QStringLiteral("visible")).toBool(true);
    r->locked = o.value(QStringLiteral("locked")).toBool(false);
    const auto decoded =
        QByteArray::fromBase64Encoding(o.value(QStringLiteral("data")).toString().toLatin1(),
                                       QByteArray::AbortOnBase64DecodingErrors);
    if (!decoded || decoded.decoded.isEmpty()) {
        *problem = QCoreApplication::translate(
                       "MarionetteBlock",
                       "reference image '%1' (%2 view): its image data is missing or damaged")
                       .arg(r->name, referenceViewName(r->view));
        return false;
    }
    r->bytes = decoded.decoded;
    return true;
}

} // namespace

QJsonObject MarionetteBlock::toJson() const
{
    QJsonObject root;
    root[QStringLiteral("format")] = QStringLiteral("marionette");
    root[QStringLiteral("version")] = kVersion;
    root[QStringLiteral("template")] = hanimTemplate;
    root[QStringLiteral("hanim_frame")] = inHanimFrame;
    root[QStringLiteral("units_per_metre")] = unitsPerMetre;
    QJsonArray jointArray;
    for (const MarionetteJointData &j : joints)
        jointArray.append(encodeJoint(j));
    root[QStringLiteral("joints")] = jointArray;
    QJsonArray images;
    for (const ReferenceImage &r : referenceImages)
        images.append(encodeImage(r));
    root[QStringLiteral("reference_images")] = images;
    if (!namedPoses.empty()) {
        QJsonArray poses;
        for (const NamedPose &p : namedPoses)
            poses.append(
                QJsonObject{{QStringLiteral("name"), p.name}, {QStringLiteral("frame"), p.frame}});
        root[QStringLiteral("poses")] = poses;
    }
    return root;
}

QByteArray MarionetteBlock::encode() const
{
    const QJsonObject root = toJson();
    // Compact JSON is plain ASCII except for non-ASCII names (UTF-8): the comment keeps bytes.
    QByteArray out = kBegin + QByteArray::number(kVersion) + kBeginEnd + '\n';
    out += QJsonDocument(root).toJson(QJsonDocument::Compact);
    out += '\n';
    out += kEnd;
    return out;
}

QByteArray MarionetteBlock::join(const QByteArray &userText, const QByteArray &encodedBlock)
{
    if (encodedBlock.isEmpty())
        return userText;
    if (userText.isEmpty())
        return encodedBlock;
    return userText + '\n' + encodedBlock;
}

bool MarionetteBlock::extract(const QByteArray &comment, QByteArray *userText,
                              MarionetteBlock *block, QStringList *warnings)
{
    const qsizetype begin = comment.lastIndexOf(kBegin);
    const qsizetype end = begin < 0 ? -1 : comment.indexOf(kEnd, begin);
    if (begin < 0 || end < 0) {
        *userText = comment;
        return false;
    }
    // The user's text is everything outside the block, minus the one separating newline.
    QByteArray before = comment.left(begin);
    if (before.endsWith('\n'))
        before.chop(1);
    *userText = before + comment.mid(end + qsizetype(sizeof(kEnd) - 1));

    auto warn = [warnings](const QString &message) {
        if (warnings)
            warnings->append(message);
    };
    const qsizetype jsonStart = comment.indexOf('\n', begin);
    if (jsonStart < 0 || jsonStart > end) {
        warn(QCoreApplication::translate(
            "MarionetteBlock",
            "the Marionette data block is damaged (no content); only the MilkShape data was read"));
        return true;
    }
    QJsonParseError parseError;
    const QJsonDocument json =
        QJsonDocument::fromJson(comment.mid(jsonStart + 1, end - jsonStart - 1), &parseError);
    if (json.isNull() || !json.isObject()) {
        warn(QCoreApplication::translate(
                 "MarionetteBlock",
                 "the Marionette data block is damaged (%1); only the MilkShape data was read")
                 .arg(parseError.errorString()));
        return true;
    }
    fromJson(json.object(), block, warnings);
    return true;
}

bool MarionetteBlock::fromJson(const QJsonObject &root, MarionetteBlock *block,
                               QStringList *warnings)
{
    auto warn = [warnings](const QString &message) {
        if (warnings)
            warnings->append(message);
    };
    const int version = root.value(QStringLiteral("version")).toInt(0);
    if (version < 1) {
        warn(QCoreApplication::translate(
            "MarionetteBlock",
            "the Marionette data block has no valid version; only the MilkShape data was read"));
        return false;
    }
    if (version > kVersion)
        warn(QCoreApplication::translate(
                 "MarionetteBlock",
                 "the Marionette data block was written by a newer version (%1); what this "
                 "version understands was read")
                 .arg(version));
    block->hanimTemplate = root.value(QStringLiteral("template")).toString();
    block->inHanimFrame = root.value(QStringLiteral("hanim_frame")).toBool(false);
    block->unitsPerMetre = root.value(QStringLiteral("units_per_metre")).toDouble(1.0);
    if (!std::isfinite(block->unitsPerMetre) || block->unitsPerMetre <= 0) {
        warn(QCoreApplication::translate(
            "MarionetteBlock",
            "the Marionette data block has invalid units; 1 unit per metre assumed"));
        block->unitsPerMetre = 1.0;
    }
    for (const QJsonValue &value : root.value(QStringLiteral("joints")).toArray()) {
        MarionetteJointData joint;
        QString problem;
        if (decodeJoint(value.toObject(), &joint, &problem))
            block->joints.push_back(joint);
        else
            warn(QCoreApplication::translate("MarionetteBlock", "Marionette data of %1 ignored")
                     .arg(problem));
    }
    for (const QJsonValue &value : root.value(QStringLiteral("poses")).toArray()) {
        const QJsonObject p = value.toObject();
        const NamedPose pose{p.value(QStringLiteral("name")).toString(),
                             p.value(QStringLiteral("frame")).toInt(0)};
        const bool duplicate =
            std::any_of(block->namedPoses.begin(), block->namedPoses.end(),
                        [&](const NamedPose &other) { return other.name == pose.name; });
        if (pose.name.isEmpty() || pose.frame < 1 || duplicate ||
            !p.value(QStringLiteral("frame")).isDouble())
            warn(QCoreApplication::translate("MarionetteBlock",
                                             "named pose '%1' ignored: it needs a unique name and "
                                             "a frame of 1 or more")
                     .arg(pose.name));
        else
            block->namedPoses.push_back(pose);
    }
    for (const QJsonValue &value : root.value(QStringLiteral("reference_images")).toArray()) {
        ReferenceImage image;
        QString problem;
        if (decodeImage(value.toObject(), &image, &problem))
            block->referenceImages.push_back(image);
        else
            warn(problem);
    }
    return true;
}

} // namespace marionette
