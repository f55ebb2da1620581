#include "gltfwriter.h"

#include "gltfjson.h"
#include "gltfmeshlayout.h"
#include "gltfprojectdata.h"
#include "gltftextures.h"
#include "tinygltf.h"

#include "model/documentcontent.h"
#include "model/meshproperties.h"

#include "kinematics/pose.h"
#include "kinematics/rotation.h"

#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QJsonArray>
#include <QUrl>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cstring>
#include <sstream>

namespace marionette {
namespace {

static_assert(std::endian::native == std::endian::little, "glTF buffers are little-endian");

class Text
{
    Q_DECLARE_TR_FUNCTIONS(GltfFormat)
};

/// Appends bufferViews and accessors to buffer 0 of a model (4-byte aligned views).
class BufferWriter
{
public:
    BufferWriter(tinygltf::Model *model, size_t reserve) : m_model(model)
    {
        m_model->buffers.emplace_back();
        m_model->buffers[0].data.reserve(reserve);
    }

    int view(const void *data, size_t bytes, int target = 0)
    {
        std::vector<unsigned char> &buffer = m_model->buffers[0].data;
        buffer.resize((buffer.size() + 3) & ~size_t(3), 0);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = buffer.size();
        v.byteLength = bytes;
        v.target = target;
        const auto *begin = static_cast<const unsigned char *>(data);
        buffer.insert(buffer.end(), begin, begin + bytes); // no zero-fill before the copy
        m_model->bufferViews.push_back(v);
        return static_cast<int>(m_model->bufferViews.size()) - 1;
    }
    template <typename T> int view(const std::vector<T> &values, int target = 0)
    {
        return view(values.data(), values.size() * sizeof(T), target);
    }

    int accessor(int view, int componentType, int type, size_t count, std::vector<double> min = {},
                 std::vector<double> max = {})
    {
        tinygltf::Accessor a;
        a.bufferView = view;
        a.componentType = componentType;
        a.type = type;
        a.count = count;
        a.minValues = std::move(min);
        a.maxValues = std::move(max);
        m_model->accessors.push_back(std::move(a));
        return static_cast<int>(m_model->accessors.size()) - 1;
    }

private:
    tinygltf::Model *m_model;
};

std::vector<double> vec(const Eigen::Vector3d &v)
{
    return {v.x(), v.y(), v.z()};
}

std::vector<double> quaternion(const Eigen::Matrix3d &rotation)
{
    const Eigen::Quaterniond q = Eigen::Quaterniond(rotation).normalized();
    return {q.x(), q.y(), q.z(), q.w()};
}

/// H-Anim name, joint type, hinge axis and the axes that are limited (radians), for engines and
/// tools that read node extras (Marionette itself reads the exact values from the project data).
tinygltf::Value jointExtras(const RigJoint &j)
{
    QJsonObject o;
    if (!j.hanimName.isEmpty())
        o[QStringLiteral("hanimName")] = j.hanimName;
    o[QStringLiteral("jointType")] = QString::fromLatin1(jointTypeName(j.type).data());
    QJsonObject limits;
    if (j.type == JointType::Hinge) {
        o[QStringLiteral("hingeAxis")] = QJsonArray{j.axis.x(), j.axis.y(), j.axis.z()};
        if (!j.limits.axis[0].isFree())
            limits[QStringLiteral("angle")] =
                QJsonArray{j.limits.axis[0].min, j.limits.axis[0].max};
    } else if (j.type == JointType::Ball) {
        const char *names[] = {"x", "y", "z"};
        for (int a = 0; a < 3; ++a) {
            if (!j.limits.axis[a].isFree())
                limits[QLatin1String(names[a])] =
                    QJsonArray{j.limits.axis[a].min, j.limits.axis[a].max};
        }
    }
    if (!limits.isEmpty())
        o[QStringLiteral("dofLimitsRad")] = limits;
    return toGltfValue(o);
}

/// MS3D keys sorted by time, without non-finite or negative times and with one key per time
/// (the last), as glTF's strictly increasing, non-negative animation inputs need.
std::vector<AnimationKey> cleanKeys(const std::vector<AnimationKey> &keys, int *dropped)
{
    std::vector<AnimationKey> out;
    for (const AnimationKey &k : keys) {
        if (std::isfinite(k.time) && k.time >= 0.0f && std::isfinite(k.value[0]) &&
            std::isfinite(k.value[1]) && std::isfinite(k.value[2]))
            out.push_back(k);
        else
            ++*dropped;
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const AnimationKey &a, const AnimationKey &b) { return a.time < b.time; });
    std::vector<AnimationKey> unique;
    for (const AnimationKey &k : out) {
        if (!unique.empty() && unique.back().time == k.time) {
            unique.back() = k;
            ++*dropped;
        } else {
            unique.push_back(k);
        }
    }
    return unique;
}

struct AnimationWriter
{
    tinygltf::Model *model;
    BufferWriter *buffer;
    tinygltf::Animation animation;
    int dropped = 0;

    void addChannel(int node, const char *path, const std::vector<float> &times,
                    const std::vector<float> &values, int type)
    {
        const int input = buffer->accessor(buffer->view(times), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                           TINYGLTF_TYPE_SCALAR, times.size(),
                                           {double(times.front())}, {double(times.back())});
        const int output = buffer->accessor(buffer->view(values), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                            type, times.size());
        tinygltf::AnimationSampler sampler;
        sampler.input = input;
        sampler.output = output;
        sampler.interpolation = "LINEAR";
        animation.samplers.push_back(sampler);
        tinygltf::AnimationChannel channel;
        channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
        channel.target_node = node;
        channel.target_path = path;
        animation.channels.push_back(channel);
    }

    /// MS3D semantics (format doc §5.2): Local_anim = T(offset)·R(rest)·T(key)·R(key), so the
    /// node rotation is R(rest)·R(key) and its translation offset + R(rest)·key.
    void addJoint(int node, const RigJoint &j, const JointKeys &keys)
    {
        const Eigen::Matrix3d rest = ballRotation(j.restRotation);
        const std::vector<AnimationKey> rotation = cleanKeys(keys.rotation, &dropped);
        if (!rotation.empty()) {
            std::vector<float> times, values;
            Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
            for (size_t k = 0; k < rotation.size(); ++k) {
                const Eigen::Vector3d angles(rotation[k].value[0], rotation[k].value[1],
                                             rotation[k].value[2]);
                Eigen::Quaterniond q = Eigen::Quaterniond(rest * ballRotation(angles)).normalized();
                // Neighbouring keys on the same side of the quaternion sphere: linear glTF
                // interpolation then takes the short way, as MilkShape's slerp does.
                if (k > 0 && q.dot(previous) < 0)
                    q.coeffs() = -q.coeffs();
                previous = q;
                times.push_back(rotation[k].time);
                values.insert(values.end(),
                              {float(q.x()), float(q.y()), float(q.z()), float(q.w())});
            }
            addChannel(node, "rotation", times, values, TINYGLTF_TYPE_VEC4);
        }
        const std::vector<AnimationKey> translation = cleanKeys(keys.translation, &dropped);
        if (!translation.empty()) {
            std::vector<float> times, values;
            for (const AnimationKey &k : translation) {
                const Eigen::Vector3d t =
                    j.offset + rest * Eigen::Vector3d(k.value[0], k.value[1], k.value[2]);
                times.push_back(k.time);
                values.insert(values.end(), {float(t.x()), float(t.y()), float(t.z())});
            }
            addChannel(node, "translation", times, values, TINYGLTF_TYPE_VEC3);
        }
    }
};

void addMaterials(const DocumentContent &content, const GltfWriteOptions &options,
                  tinygltf::Model *model, BufferWriter *buffer, QStringList *warnings)
{
    GltfTextureWriter textures(options.binary, options.textureDirectory, options.outputDirectory);
    for (const Material &m : content.materials) {
        tinygltf::Material gm;
        gm.name = m.name.toStdString();
        auto unit = [](float x) {
            return std::isfinite(x) ? std::clamp(double(x), 0.0, 1.0) : 0.0;
        };
        gm.pbrMetallicRoughness.baseColorFactor = {unit(m.diffuse[0]), unit(m.diffuse[1]),
                                                   unit(m.diffuse[2]), unit(m.transparency)};
        gm.pbrMetallicRoughness.metallicFactor = 0.0;
        gm.pbrMetallicRoughness.roughnessFactor = roughnessFromShininess(m.shininess);
        gm.emissiveFactor = {unit(m.emissive[0]), unit(m.emissive[1]), unit(m.emissive[2])};
        gm.alphaMode = unit(m.transparency) < 1.0 ? "BLEND" : "OPAQUE";
        const int texture = textures.texture(
            m, model,
            [buffer](const QByteArray &bytes) {
                return buffer->view(bytes.constData(), size_t(bytes.size()));
            },
            warnings);
        if (texture >= 0)
            gm.pbrMetallicRoughness.baseColorTexture.index = texture;
        model->materials.push_back(std::move(gm));
    }
}

} // namespace

bool writeGltf(const DocumentContent &content, const GltfWriteOptions &options, GltfOutput *out,
               QString *problem, QStringList *warnings)
{
    const Mesh &mesh = content.mesh;
    const Rig &rig = content.rig;
    const auto weights = meshprops::weights(mesh);
    const bool anyWeights = std::any_of(weights.begin(), weights.end(),
                                        [](const SkinInfluences &w) { return !w.isEmpty(); });
    const bool skinned = !rig.isEmpty() && anyWeights && mesh.n_faces() > 0;
    const GltfMeshLayout layout = buildGltfMeshLayout(mesh, rig, skinned);
    const int jointCount = rig.jointCount();

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "Marionette";
    BufferWriter buffer(&model, size_t(layout.vertexCount()) * 64 + size_t(layout.faceCount) * 20 +
                                    size_t(layout.sourceVertexCount) * 40 + 4096);
    tinygltf::Scene scene;

    // Joints: nodes 0..J-1 in rig order, under one container node (the skin's common root,
    // which the validator requires even when the rig has several roots).
    const int skeletonRoot = jointCount;
    if (jointCount > 0) {
        for (const RigJoint &j : rig.joints()) {
            tinygltf::Node node;
            node.name = j.name.toStdString();
            node.translation = vec(j.offset);
            const Eigen::Matrix4d local =
                jointLocalMatrix(j.offset, j.restRotation, j.type, j.axis,
                                 options.posed ? j.pose : Eigen::Vector3d::Zero().eval());
            node.rotation = quaternion(local.topLeftCorner<3, 3>());
            node.extras = jointExtras(j);
            model.nodes.push_back(std::move(node));
        }
        tinygltf::Node root;
        root.name = "marionette_skeleton";
        for (int i = 0; i < jointCount; ++i) {
            const int parent = rig.indexOf(rig.joints()[i].parent);
            (parent >= 0 ? model.nodes[parent].children : root.children).push_back(i);
        }
        model.nodes.push_back(std::move(root));
        scene.nodes.push_back(skeletonRoot);
    }

    // The mesh: one primitive per face group.
    GltfProjectArrays arrays;
    if (!layout.primitives.empty()) {
        tinygltf::Mesh gm;
        gm.name = "mesh";
        const bool smallJoints = jointCount + 1 <= 256;
        for (const GltfMeshLayout::Primitive &p : layout.primitives) {
            tinygltf::Primitive primitive;
            primitive.mode = TINYGLTF_MODE_TRIANGLES;
            const size_t first = size_t(p.firstVertex), n = size_t(p.vertexCount);
            std::vector<double> min(3, INFINITY), max(3, -INFINITY);
            for (size_t v = first; v < first + n; ++v) {
                for (int c = 0; c < 3; ++c) {
                    min[c] = std::min(min[c], double(layout.positions[3 * v + c]));
                    max[c] = std::max(max[c], double(layout.positions[3 * v + c]));
                }
            }
            const int target = TINYGLTF_TARGET_ARRAY_BUFFER;
            primitive.attributes["POSITION"] =
                buffer.accessor(buffer.view(&layout.positions[3 * first], 12 * n, target),
                                TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n, min, max);
            primitive.attributes["NORMAL"] =
                buffer.accessor(buffer.view(&layout.normals[3 * first], 12 * n, target),
                                TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
            primitive.attributes["TEXCOORD_0"] =
                buffer.accessor(buffer.view(&layout.uvs[2 * first], 8 * n, target),
                                TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, n);
            if (skinned) {
                const std::uint16_t *joints = &layout.joints[4 * first];
                int view;
                if (smallJoints) {
                    std::vector<std::uint8_t> bytes(joints, joints + 4 * n);
                    view = buffer.view(bytes, target);
                } else {
                    view = buffer.view(joints, 8 * n, target);
                }
                primitive.attributes["JOINTS_0"] =
                    buffer.accessor(view,
                                    smallJoints ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE
                                                : TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                    TINYGLTF_TYPE_VEC4, n);
                primitive.attributes["WEIGHTS_0"] =
                    buffer.accessor(buffer.view(&layout.weights[4 * first], 16 * n, target),
                                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, n);
            }
            // 16-bit indices while they fit (65535 is the primitive-restart value: avoided).
            const int indexTarget = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
            if (n <= 65535) {
                std::vector<std::uint16_t> small(p.indices.begin(), p.indices.end());
                primitive.indices = buffer.accessor(buffer.view(small, indexTarget),
                                                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                                    TINYGLTF_TYPE_SCALAR, small.size());
            } else {
                primitive.indices = buffer.accessor(buffer.view(p.indices, indexTarget),
                                                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                                    TINYGLTF_TYPE_SCALAR, p.indices.size());
            }
            const int material = p.group >= 0 && p.group < int(content.groups.size())
                                     ? content.groups[p.group].materialIndex
                                     : -1;
            if (material >= 0 && material < int(content.materials.size()))
                primitive.material = material;
            gm.primitives.push_back(std::move(primitive));
        }
        model.meshes.push_back(std::move(gm));
        tinygltf::Node node;
        node.name = "mesh";
        node.mesh = 0;
        if (skinned) {
            tinygltf::Skin skin;
            skin.name = "skin";
            skin.skeleton = skeletonRoot;
            std::vector<float> ibm;
            const std::vector<Eigen::Matrix4d> rest = rig.restWorldMatrices();
            for (int i = 0; i < jointCount; ++i) {
                const Eigen::Matrix4d inverse = rest[i].inverse();
                for (int k = 0; k < 16; ++k) // column-major, as glTF stores matrices
                    ibm.push_back(float(inverse.data()[k]));
                skin.joints.push_back(i);
            }
            if (layout.usesUnskinnedJoint) {
                // Vertices without weights follow this never-moving joint, so that glTF's
                // "weights sum to 1" holds and they stay at their bind position, as in MS3D.
                tinygltf::Node unskinned;
                unskinned.name = "marionette_unskinned";
                model.nodes.push_back(std::move(unskinned));
                const int index = static_cast<int>(model.nodes.size()) - 1;
                model.nodes[skeletonRoot].children.push_back(index);
                skin.joints.push_back(index);
                const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
                ibm.insert(ibm.end(), identity.data(), identity.data() + 16);
            }
            skin.inverseBindMatrices =
                buffer.accessor(buffer.view(ibm), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4,
                                skin.joints.size());
            model.skins.push_back(std::move(skin));
            node.skin = 0;
        }
        model.nodes.push_back(std::move(node));
        scene.nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
    }
    if (scene.nodes.empty()) {
        tinygltf::Node empty;
        empty.name = "marionette";
        model.nodes.push_back(std::move(empty));
        scene.nodes.push_back(0);
    }
    model.scenes.push_back(std::move(scene));
    model.defaultScene = 0;

    addMaterials(content, options, &model, &buffer, warnings);

    // MS3D keys as one animation.
    AnimationWriter animation{&model, &buffer, {}};
    animation.animation.name = "keyframes";
    for (int i = 0; i < jointCount; ++i) {
        const RigJoint &j = rig.joints()[i];
        const auto it = content.animation.keys.constFind(j.id);
        if (it != content.animation.keys.cend())
            animation.addJoint(i, j, *it);
    }
    if (!animation.animation.channels.empty())
        model.animations.push_back(std::move(animation.animation));
    if (animation.dropped > 0 && warnings)
        warnings->append(
            Text::tr("%n animation key(s) with repeated, negative or invalid times are not in the "
                     "glTF animation (the project data keeps them)",
                     nullptr, animation.dropped));
    if (layout.weightsRepaired > 0 && warnings)
        warnings->append(
            Text::tr("%n vertices have weights that do not sum to 1 or name a missing "
                     "joint; glTF readers see them normalised (the project keeps them)",
                     nullptr, layout.weightsRepaired));

    // Project data: the arrays first, then the JSON that points at them.
    const auto vflags = meshprops::vertexFlags(mesh);
    const auto fflags = meshprops::faceFlags(mesh);
    const auto smoothing = meshprops::smoothingGroup(mesh);
    const int vertexCount = layout.sourceVertexCount;
    const int faceCount = layout.faceCount;
    arrays.vertexSource = buffer.view(layout.vertexSource);
    arrays.faceOfTriangle = buffer.view(layout.faceOfTriangle);
    if (!vflags.empty() && std::any_of(vflags.begin(), vflags.begin() + vertexCount,
                                       [](std::uint8_t f) { return f != 0; }))
        arrays.vertexFlags = buffer.view(vflags.data(), size_t(vertexCount));
    if (!fflags.empty() &&
        std::any_of(fflags.begin(), fflags.end(), [](std::uint16_t f) { return f != 0; }))
        arrays.faceFlags = buffer.view(fflags.data(), 2 * size_t(faceCount));
    if (!smoothing.empty() &&
        std::any_of(smoothing.begin(), smoothing.end(), [](std::uint8_t s) { return s != 1; }))
        arrays.smoothing = buffer.view(smoothing.data(), size_t(faceCount));
    const auto stored = meshprops::storedMs3dWeights(mesh);
    static_assert(sizeof(meshprops::StoredMs3dWeights) == 8);
    if (int(stored.size()) >= vertexCount &&
        std::any_of(stored.begin(), stored.begin() + vertexCount,
                    [](const meshprops::StoredMs3dWeights &w) { return w.present != 0; }))
        arrays.storedMs3dWeights = buffer.view(stored.data(), 8 * size_t(vertexCount));
    if (!layout.looseVertices.empty())
        arrays.looseVertices = buffer.view(layout.looseVertices);
    if (!layout.normalFixes.empty())
        arrays.normalFixes = buffer.view(layout.normalFixes);
    if (!layout.weightsExact) {
        std::vector<std::uint32_t> raw(8 * size_t(vertexCount), 0);
        for (int v = 0; v < vertexCount && v < int(weights.size()); ++v) {
            for (int k = 0; k < 4; ++k) {
                raw[8 * size_t(v) + k] = weights[v].joints[k].value;
                raw[8 * size_t(v) + 4 + k] = std::bit_cast<std::uint32_t>(weights[v].weights[k]);
            }
        }
        arrays.weights = buffer.view(raw);
    }
    for (const MeshGroup &g : content.groups) {
        std::vector<std::uint32_t> order(g.triangleOrder.begin(), g.triangleOrder.end());
        arrays.groupTriangleOrder.push_back(order.empty() ? -1 : buffer.view(order));
    }
    tinygltf::Value::Object extras;
    extras.emplace("marionette", toGltfValue(encodeGltfProjectData(
                                     content, layout, arrays, [&buffer](const QByteArray &bytes) {
                                         return buffer.view(bytes.constData(),
                                                            size_t(bytes.size()));
                                     })));
    model.asset.extras = tinygltf::Value(std::move(extras));

    // Serialise the JSON without the buffer (tinygltf's stream writer would copy it several
    // times, or embed it as base64), then put the buffer entry in and, for .glb, the container
    // around JSON and buffer in one allocation: at 65k vertices the copies and their page
    // faults were most of the time.
    tinygltf::TinyGLTF writer;
    std::ostringstream stream;
    std::vector<unsigned char> bin;
    bin.swap(model.buffers[0].data);
    if (!writer.WriteGltfSceneToStream(&model, stream, false, false)) {
        *problem = Text::tr("the glTF data could not be serialised");
        return false;
    }
    std::string json = stream.str();
    const std::string emptyBuffer =
        "{\"byteLength\":0,\"uri\":\"data:application/octet-stream;base64,\"}";
    const size_t at = json.find(emptyBuffer);
    if (at == std::string::npos) {
        *problem = Text::tr("the glTF data could not be serialised");
        return false;
    }
    const QByteArray uri = QUrl::toPercentEncoding(options.binFileName);
    json.replace(at, emptyBuffer.size(),
                 "{\"byteLength\":" + std::to_string(bin.size()) +
                     (options.binary
                          ? std::string("}")
                          : ",\"uri\":" + nlohmann::json(uri.toStdString()).dump() + "}"));
    if (!options.binary) {
        // Indented for people who read .gltf files; not on the hot path of autosave (.glb).
        const nlohmann::json parsed = nlohmann::json::parse(json, nullptr, false);
        const std::string text =
            parsed.is_discarded()
                ? json
                : parsed.dump(1, ' ', false, nlohmann::json::error_handler_t::replace);
        out->main = QByteArray(text.data(), qsizetype(text.size()));
        out->bin = QByteArray(reinterpret_cast<const char *>(bin.data()), qsizetype(bin.size()));
        return true;
    }
    // GLB (glTF 2.0 §4.4): header, JSON chunk padded with spaces, BIN chunk padded with zeros.
    while (json.size() % 4)
        json.push_back(' ');
    const size_t binPadded = (bin.size() + 3) & ~size_t(3);
    const size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + binPadded);
    if (total > 0xffffffffu) {
        *problem = Text::tr("the model is too large for a .glb file (4 GB)");
        return false;
    }
    QByteArray &glb = out->main;
    glb.clear();
    glb.reserve(qsizetype(total));
    auto u32 = [&glb](std::uint32_t v) { glb.append(reinterpret_cast<const char *>(&v), 4); };
    glb.append("glTF", 4);
    u32(2);
    u32(std::uint32_t(total));
    u32(std::uint32_t(json.size()));
    u32(0x4E4F534A); // "JSON"
    glb.append(json.data(), qsizetype(json.size()));
    if (!bin.empty()) {
        u32(std::uint32_t(binPadded));
        u32(0x004E4942); // "BIN\0"
        glb.append(reinterpret_cast<const char *>(bin.data()), qsizetype(bin.size()));
        glb.append(QByteArray(qsizetype(binPadded - bin.size()), '\0'));
    }
    out->bin.clear();
    return true;
}

} // namespace marionette
