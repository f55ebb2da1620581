#include "gltfskeletonimport.h"

#include "gltfaccessors.h"
#include "gltfjson.h"

#include "model/hanim/hanimnames.h"

#include "kinematics/rotation.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>
#include <QSet>

#include <algorithm>
#include <cmath>

namespace marionette {
namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(GltfFormat)
};

/// A world matrix without scale: translation and the nearest rotation.
Eigen::Matrix4d rigid(const Eigen::Matrix4d &m)
{
    Eigen::Matrix4d r = Eigen::Matrix4d::Identity();
    r.topLeftCorner<3, 3>() = gltfRotationOf(m.topLeftCorner<3, 3>());
    r.topRightCorner<3, 1>() = m.topRightCorner<3, 1>();
    return r;
}

Eigen::Matrix4d rigidInverse(const Eigen::Matrix4d &m)
{
    Eigen::Matrix4d r = Eigen::Matrix4d::Identity();
    r.topLeftCorner<3, 3>() = m.topLeftCorner<3, 3>().transpose();
    r.topRightCorner<3, 1>() = -(r.topLeftCorner<3, 3>() * m.topRightCorner<3, 1>());
    return r;
}

bool readLimit(const QJsonValue &value, AxisLimit *out)
{
    const QJsonArray a = value.toArray();
    if (a.size() != 2 || !a[0].isDouble() || !a[1].isDouble())
        return false;
    const AxisLimit limit{a[0].toDouble(), a[1].toDouble()};
    if (!(limit.min <= limit.max) || limit.min < -kFullTurnRad || limit.max > kFullTurnRad)
        return false;
    *out = limit;
    return true;
}

/// Joint type, hinge axis and limits from the node extras Marionette writes; false (and the
/// joint left a free ball) when they are missing or do not make sense.
bool readJointExtras(const QJsonObject &o, RigJoint *j)
{
    const auto type =
        jointTypeFromName(o.value(QStringLiteral("jointType")).toString().toStdString());
    if (!type)
        return false;
    RigJoint r = *j;
    r.type = *type;
    const QJsonObject limits = o.value(QStringLiteral("dofLimitsRad")).toObject();
    if (r.type == JointType::Hinge) {
        const QJsonArray axis = o.value(QStringLiteral("hingeAxis")).toArray();
        if (axis.size() != 3)
            return false;
        r.axis = {axis[0].toDouble(), axis[1].toDouble(), axis[2].toDouble()};
        if (!r.axis.allFinite() || r.axis.norm() < 1e-12)
            return false;
        if (limits.contains(QStringLiteral("angle")) &&
            !readLimit(limits.value(QStringLiteral("angle")), &r.limits.axis[0]))
            return false;
    } else if (r.type == JointType::Ball) {
        const char *names[] = {"x", "y", "z"};
        for (int a = 0; a < 3; ++a) {
            if (limits.contains(QLatin1String(names[a])) &&
                !readLimit(limits.value(QLatin1String(names[a])), &r.limits.axis[a]))
                return false;
        }
    }
    *j = r;
    return true;
}

/// How a joint node's animated local TRS becomes a rest-relative MS3D key: the local transform
/// in the parent joint's (unscaled) frame is A·t + b for a translation t and Rp·R(q) for a
/// rotation q (the nodes between the joint and its parent joint are static).
struct KeyFrame
{
    Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    Eigen::Matrix3d rp = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d restInverse = Eigen::Matrix3d::Identity();
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

void importAnimation(const tinygltf::Model &model, const std::vector<KeyFrame> &frames,
                     const std::vector<int> &jointIndexOfNode, const std::vector<RigJoint> &joints,
                     Animation *out, QStringList *warnings)
{
    auto warn = [warnings](const QString &message) {
        if (warnings)
            warnings->append(message);
    };
    if (model.animations.empty())
        return;
    if (model.animations.size() > 1)
        warn(Text::tr("only the first of %1 animations was read").arg(model.animations.size()));
    const tinygltf::Animation &animation = model.animations[0];
    int ignored = 0, approximated = 0;
    float lastTime = 0.0f;
    for (const tinygltf::AnimationChannel &channel : animation.channels) {
        const bool rotation = channel.target_path == "rotation";
        const bool translation = channel.target_path == "translation";
        const int joint =
            channel.target_node >= 0 && std::size_t(channel.target_node) < jointIndexOfNode.size()
                ? jointIndexOfNode[std::size_t(channel.target_node)]
                : -1;
        if ((!rotation && !translation) || joint < 0 || channel.sampler < 0 ||
            std::size_t(channel.sampler) >= animation.samplers.size()) {
            ++ignored;
            continue;
        }
        const tinygltf::AnimationSampler &sampler =
            animation.samplers[std::size_t(channel.sampler)];
        std::vector<float> times, values;
        QString problem;
        const int width = rotation ? 4 : 3;
        if (!readGltfFloats(model, sampler.input, 1, &times, &problem) ||
            !readGltfFloats(model, sampler.output, width, &values, &problem)) {
            warn(Text::tr("an animation channel was skipped: %1").arg(problem));
            continue;
        }
        const bool cubic = sampler.interpolation == "CUBICSPLINE";
        if (values.size() != times.size() * std::size_t(width) * (cubic ? 3 : 1)) {
            warn(Text::tr("an animation channel was skipped: its input and output counts differ"));
            continue;
        }
        if (sampler.interpolation != "LINEAR")
            ++approximated;
        const KeyFrame &f = frames[std::size_t(joint)];
        JointKeys &keys = (*out).keys[joints[std::size_t(joint)].id];
        for (std::size_t k = 0; k < times.size(); ++k) {
            const float *v = &values[(cubic ? 3 * k + 1 : k) * std::size_t(width)];
            AnimationKey key;
            key.time = times[k];
            lastTime = std::max(lastTime, times[k]);
            Eigen::Vector3d result;
            if (rotation) {
                Eigen::Quaterniond q(v[3], v[0], v[1], v[2]);
                if (q.norm() < 1e-12)
                    continue;
                const Eigen::Matrix3d r = f.restInverse * f.rp * q.normalized().toRotationMatrix();
                result = ballAnglesFromRotation(r);
            } else {
                const Eigen::Vector3d t(v[0], v[1], v[2]);
                result = f.restInverse * (f.a * t + f.b - f.offset);
            }
            key.value = {float(result.x()), float(result.y()), float(result.z())};
            (rotation ? keys.rotation : keys.translation).push_back(key);
        }
    }
    for (JointKeys &keys : out->keys) {
        auto byTime = [](const AnimationKey &a, const AnimationKey &b) { return a.time < b.time; };
        std::stable_sort(keys.rotation.begin(), keys.rotation.end(), byTime);
        std::stable_sort(keys.translation.begin(), keys.translation.end(), byTime);
    }
    out->fps = 24.0f;
    out->currentTime = 1.0f;
    out->totalFrames = int(std::clamp(std::ceil(double(lastTime) * out->fps), 1.0, 1e7));
    if (ignored > 0)
        warn(Text::tr(
            "%n animation channel(s) not on a joint's rotation or translation were ignored",
            nullptr, ignored));
    if (approximated > 0)
        warn(
            Text::tr("%n animation channel(s) with step or cubic interpolation were read as linear "
                     "keys",
                     nullptr, approximated));
}

} // namespace

bool importGltfSkeleton(const tinygltf::Model &model, const GltfNodeGraph &graph, GltfSkeleton *out,
                        QString *problem, QStringList *warnings)
{
    const std::size_t nodeCount = model.nodes.size();
    GltfSkeleton result;
    result.jointOfNode.assign(nodeCount, JointId{});
    int skin = -1;
    for (int node : graph.sceneNodes) {
        const tinygltf::Node &n = model.nodes[std::size_t(node)];
        if (n.mesh >= 0 && n.skin >= 0 && std::size_t(n.skin) < model.skins.size()) {
            skin = n.skin;
            break;
        }
    }
    if (skin < 0 && !model.skins.empty())
        skin = 0;
    if (skin < 0) {
        *out = std::move(result);
        return true;
    }
    const tinygltf::Skin &s = model.skins[std::size_t(skin)];
    std::vector<char> isJoint(nodeCount, 0);
    for (int j : s.joints) {
        if (j < 0 || std::size_t(j) >= nodeCount) {
            *problem = Text::tr("skin %1 lists node %2, which does not exist").arg(skin).arg(j);
            return false;
        }
        if (isJoint[std::size_t(j)]) {
            *problem = Text::tr("skin %1 lists node %2 twice").arg(skin).arg(j);
            return false;
        }
        isJoint[std::size_t(j)] = 1;
    }
    // Bind pose (world) of each joint node: the inverse of its inverse bind matrix.
    std::vector<Eigen::Matrix4d> bind(nodeCount, Eigen::Matrix4d::Identity());
    for (int j : s.joints)
        bind[std::size_t(j)] = graph.world[std::size_t(j)];
    if (s.inverseBindMatrices >= 0) {
        std::vector<float> ibm;
        QString why;
        if (!readGltfFloats(model, s.inverseBindMatrices, 16, &ibm, &why)) {
            *problem = Text::tr("skin %1: %2").arg(skin).arg(why);
            return false;
        }
        if (ibm.size() < 16 * s.joints.size()) {
            *problem = Text::tr("skin %1 has fewer inverse bind matrices than joints").arg(skin);
            return false;
        }
        for (std::size_t k = 0; k < s.joints.size(); ++k) {
            const Eigen::Matrix4d m =
                Eigen::Map<const Eigen::Matrix4f>(&ibm[16 * k]).cast<double>();
            if (!(std::abs(m.topLeftCorner<3, 3>().determinant()) > 1e-12)) {
                *problem =
                    Text::tr("skin %1: inverse bind matrix %2 cannot be inverted").arg(skin).arg(k);
                return false;
            }
            bind[std::size_t(s.joints[k])] = m.inverse();
        }
    }

    // Joints in hierarchy order (parents first); the parent is the nearest joint ancestor.
    std::vector<int> jointIndexOfNode(nodeCount, -1);
    std::vector<int> nodeOfJoint;
    std::vector<KeyFrame> frames;
    QSet<QString> names;
    int extraJoints = 0;
    for (int node : graph.order) {
        if (!isJoint[std::size_t(node)])
            continue;
        // The joint Marionette adds for unskinned vertices is no joint of the rig: vertices on
        // it come back unskinned.
        if (model.nodes[std::size_t(node)].name == "marionette_unskinned" &&
            model.nodes[std::size_t(node)].children.empty()) {
            ++extraJoints;
            continue;
        }
        int parentNode = graph.parent[std::size_t(node)];
        while (parentNode >= 0 && !isJoint[std::size_t(parentNode)])
            parentNode = graph.parent[std::size_t(parentNode)];
        const int index = static_cast<int>(result.joints.size());
        jointIndexOfNode[std::size_t(node)] = index;
        nodeOfJoint.push_back(node);
        RigJoint j;
        j.id = JointId{static_cast<std::uint32_t>(index + 1)};
        result.jointOfNode[std::size_t(node)] = j.id;
        if (parentNode >= 0)
            j.parent = result.joints[std::size_t(jointIndexOfNode[std::size_t(parentNode)])].id;
        const tinygltf::Node &n = model.nodes[std::size_t(node)];
        QString name =
            n.name.empty() ? QStringLiteral("joint_%1").arg(node) : QString::fromStdString(n.name);
        for (int k = 1; names.contains(name); ++k)
            name =
                QStringLiteral("%1.%2")
                    .arg(n.name.empty() ? QStringLiteral("joint") : QString::fromStdString(n.name))
                    .arg(k);
        names.insert(name);
        j.name = name;
        const Eigen::Matrix4d world = rigid(bind[std::size_t(node)]);
        const Eigen::Matrix4d parentWorld =
            parentNode >= 0 ? rigid(bind[std::size_t(parentNode)]) : Eigen::Matrix4d::Identity();
        const Eigen::Matrix4d local = rigidInverse(parentWorld) * world;
        j.offset = local.topRightCorner<3, 1>();
        j.restRotation = ballAnglesFromRotation(local.topLeftCorner<3, 3>());
        const QJsonObject extras = fromGltfValue(n.extras).toObject();
        j.hanimName = extras.value(QStringLiteral("hanimName")).toString();
        if (j.hanimName.isEmpty())
            j.hanimName = hanim::jointNameForAlias(j.name);
        readJointExtras(extras, &j);
        result.joints.push_back(j);

        // Key conversion of this joint (see KeyFrame), in the default pose of the nodes.
        KeyFrame f;
        const int nodeParent = graph.parent[std::size_t(node)];
        const Eigen::Matrix4d container =
            nodeParent >= 0 ? graph.world[std::size_t(nodeParent)] : Eigen::Matrix4d::Identity();
        const Eigen::Matrix4d parentDefault = parentNode >= 0
                                                  ? rigid(graph.world[std::size_t(parentNode)])
                                                  : Eigen::Matrix4d::Identity();
        const Eigen::Matrix3d parentRotationT = parentDefault.topLeftCorner<3, 3>().transpose();
        f.a = parentRotationT * container.topLeftCorner<3, 3>();
        f.b = parentRotationT *
              (container.topRightCorner<3, 1>() - parentDefault.topRightCorner<3, 1>());
        f.rp = parentRotationT * gltfRotationOf(container.topLeftCorner<3, 3>());
        f.restInverse = local.topLeftCorner<3, 3>().transpose();
        f.offset = j.offset;
        frames.push_back(f);
    }
    if (result.joints.size() + std::size_t(extraJoints) < s.joints.size()) {
        *problem = Text::tr("skin %1 has joints outside the node hierarchy").arg(skin);
        return false;
    }
    importAnimation(model, frames, jointIndexOfNode, result.joints, &result.animation, warnings);
    *out = std::move(result);
    return true;
}

} // namespace marionette
