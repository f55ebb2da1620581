#include "bvhwriter.h"

#include "model/documentcontent.h"

#include "kinematics/pose.h"
#include "kinematics/rotation.h"

#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QRegularExpression>
#include <QSet>

#include <algorithm>
#include <cmath>

namespace marionette {
namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(BvhFormat)
};

QByteArray number(double x)
{
    if (std::abs(x) < 5e-7)
        x = 0.0;
    return QByteArray::number(x, 'f', 6);
}

/// Keys of one channel sorted by time, invalid or repeated times dropped (the last one kept).
std::vector<AnimationKey> usableKeys(const std::vector<AnimationKey> &keys)
{
    std::vector<AnimationKey> out;
    for (const AnimationKey &k : keys) {
        if (std::isfinite(k.time) && std::isfinite(k.value[0]) && std::isfinite(k.value[1]) &&
            std::isfinite(k.value[2]))
            out.push_back(k);
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const AnimationKey &a, const AnimationKey &b) { return a.time < b.time; });
    std::vector<AnimationKey> unique;
    for (const AnimationKey &k : out) {
        if (!unique.empty() && unique.back().time == k.time)
            unique.back() = k;
        else
            unique.push_back(k);
    }
    return unique;
}

/// Position of `t` among the keys: index of the key at or before it and the blend towards the
/// next one (0 outside the keys, which hold the first or last).
void locate(const std::vector<AnimationKey> &keys, float t, size_t *k, double *blend)
{
    *blend = 0;
    if (t <= keys.front().time) {
        *k = 0;
        return;
    }
    if (t >= keys.back().time) {
        *k = keys.size() - 1;
        return;
    }
    const auto next =
        std::upper_bound(keys.begin(), keys.end(), t,
                         [](float time, const AnimationKey &key) { return time < key.time; });
    *k = size_t(next - keys.begin()) - 1;
    *blend = (t - keys[*k].time) / double(next->time - keys[*k].time);
}

Eigen::Vector3d value(const AnimationKey &k)
{
    return {k.value[0], k.value[1], k.value[2]};
}

Eigen::Matrix3d rotationAt(const std::vector<AnimationKey> &keys, float t)
{
    if (keys.empty())
        return Eigen::Matrix3d::Identity();
    size_t k;
    double blend;
    locate(keys, t, &k, &blend);
    const Eigen::Quaterniond a(ballRotation(value(keys[k])));
    if (blend == 0)
        return a.toRotationMatrix();
    const Eigen::Quaterniond b(ballRotation(value(keys[k + 1])));
    return a.slerp(blend, b).toRotationMatrix(); // Eigen's slerp takes the shorter arc
}

Eigen::Vector3d translationAt(const std::vector<AnimationKey> &keys, float t)
{
    if (keys.empty())
        return Eigen::Vector3d::Zero();
    size_t k;
    double blend;
    locate(keys, t, &k, &blend);
    if (blend == 0)
        return value(keys[k]);
    return (1 - blend) * value(keys[k]) + blend * value(keys[k + 1]);
}

struct BvhJoint
{
    int rigIndex = -1; ///< -1: the extra root
    QByteArray name;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    bool positions = false;
    std::vector<int> children; ///< indices into the BvhJoint list
    std::vector<AnimationKey> rotation, translation;
};

void writeHierarchy(QByteArray &out, const std::vector<BvhJoint> &joints, int index, int depth,
                    const Rig &rig)
{
    const QByteArray indent(depth, '\t');
    const BvhJoint &j = joints[index];
    out += indent + (depth == 0 ? "ROOT " : "JOINT ") + j.name + '\n' + indent + "{\n";
    out += indent + "\tOFFSET " + number(j.offset.x()) + ' ' + number(j.offset.y()) + ' ' +
           number(j.offset.z()) + '\n';
    out += indent + (j.positions ? "\tCHANNELS 6 Xposition Yposition Zposition Zrotation "
                                   "Yrotation Xrotation\n"
                                 : "\tCHANNELS 3 Zrotation Yrotation Xrotation\n");
    for (int child : j.children)
        writeHierarchy(out, joints, child, depth + 1, rig);
    if (j.children.empty()) {
        // An end site half the bone's length beyond the joint, along the bone (in its frame).
        Eigen::Vector3d end(0, 0, 0);
        if (j.rigIndex >= 0) {
            const RigJoint &r = rig.joints()[j.rigIndex];
            end = 0.5 * ballRotation(r.restRotation).transpose() * r.offset;
        }
        out += indent + "\tEnd Site\n" + indent + "\t{\n" + indent + "\t\tOFFSET " +
               number(end.x()) + ' ' + number(end.y()) + ' ' + number(end.z()) + '\n' + indent +
               "\t}\n";
    }
    out += indent + "}\n";
}

} // namespace

QByteArray writeBvh(const DocumentContent &content, bool posed, QString *problem,
                    QStringList *warnings)
{
    const Rig &rig = content.rig;
    if (rig.isEmpty()) {
        *problem = Text::tr("the document has no skeleton to write");
        return {};
    }
    std::vector<BvhJoint> joints;
    std::vector<JointId> roots = rig.children(JointId{});
    QSet<QByteArray> names;
    auto uniqueName = [&names](QString name) {
        name.replace(QRegularExpression(QStringLiteral("\\s")), QStringLiteral("_"));
        QByteArray base = name.toUtf8();
        if (base.isEmpty())
            base = "joint";
        QByteArray unique = base;
        for (int k = 1; names.contains(unique); ++k)
            unique = base + '_' + QByteArray::number(k);
        names.insert(unique);
        return unique;
    };
    if (roots.size() > 1) {
        BvhJoint root;
        root.name = uniqueName(QStringLiteral("marionette_root"));
        root.positions = true;
        joints.push_back(root);
        if (warnings)
            warnings->append(Text::tr("the skeleton has %1 roots; BVH allows one, so an extra root "
                                      "joint holds them")
                                 .arg(roots.size()));
    }
    std::vector<int> bvhIndexOfRig(rig.jointCount(), -1);
    float lastTime = 0;
    for (int i = 0; i < rig.jointCount(); ++i) { // parents first
        const RigJoint &r = rig.joints()[i];
        BvhJoint j;
        j.rigIndex = i;
        j.name = uniqueName(r.name);
        j.offset = r.offset;
        if (const auto it = content.animation.keys.constFind(r.id);
            it != content.animation.keys.cend()) {
            j.rotation = usableKeys(it->rotation);
            j.translation = usableKeys(it->translation);
            for (const auto *channel : {&j.rotation, &j.translation})
                if (!channel->empty())
                    lastTime = std::max(lastTime, channel->back().time);
        }
        const int parent = rig.indexOf(r.parent);
        j.positions = parent < 0 || !j.translation.empty();
        const int index = static_cast<int>(joints.size());
        bvhIndexOfRig[i] = index;
        if (parent >= 0)
            joints[bvhIndexOfRig[parent]].children.push_back(index);
        else if (roots.size() > 1)
            joints[0].children.push_back(index);
        joints.push_back(std::move(j));
    }

    QByteArray out = "HIERARCHY\n";
    writeHierarchy(out, joints, 0, 0, rig);

    const bool animated =
        content.animation.rotationKeyCount() + content.animation.translationKeyCount() > 0;
    const double fps = std::isfinite(content.animation.fps) && content.animation.fps > 0
                           ? content.animation.fps
                           : 24.0;
    const int frames = animated ? std::max(1, int(std::lround(lastTime * fps)) + 1) : 1;
    out += "MOTION\nFrames: " + QByteArray::number(frames) +
           "\nFrame Time: " + QByteArray::number(1.0 / fps, 'f', 6) + '\n';
    // Channel values in the order the hierarchy lists them (depth first, as written).
    std::vector<int> listed;
    std::vector<int> stack{0};
    while (!stack.empty()) {
        const int j = stack.back();
        stack.pop_back();
        listed.push_back(j);
        for (auto it = joints[j].children.rbegin(); it != joints[j].children.rend(); ++it)
            stack.push_back(*it);
    }
    for (int f = 0; f < frames; ++f) {
        const float t = float(f / fps);
        QByteArray line;
        for (int index : listed) {
            const BvhJoint &j = joints[index];
            Eigen::Vector3d position = j.offset;
            Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
            if (j.rigIndex >= 0) {
                const RigJoint &r = rig.joints()[j.rigIndex];
                const Eigen::Matrix3d rest = ballRotation(r.restRotation);
                if (animated) {
                    // MS3D keys: Local = T(offset)·R(rest)·T(key)·R(key) (format doc §5.2).
                    position = r.offset + rest * translationAt(j.translation, t);
                    rotation = rest * rotationAt(j.rotation, t);
                } else {
                    rotation = jointLocalMatrix(r.offset, r.restRotation, r.type, r.axis,
                                                posed ? r.pose : Eigen::Vector3d::Zero().eval())
                                   .topLeftCorner<3, 3>();
                }
            }
            if (j.positions)
                line += number(position.x()) + ' ' + number(position.y()) + ' ' +
                        number(position.z()) + ' ';
            const Eigen::Vector3d angles = ballAnglesFromRotation(rotation);
            line += number(radiansToDegrees(angles.z())) + ' ' +
                    number(radiansToDegrees(angles.y())) + ' ' +
                    number(radiansToDegrees(angles.x())) + ' ';
        }
        line.chop(1);
        out += line + '\n';
    }
    return out;
}

} // namespace marionette
