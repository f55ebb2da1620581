#include "gltfsceneimport.h"

#include "gltfaccessors.h"
#include "gltfjson.h"
#include "gltfskeletonimport.h"
#include "gltftextures.h"

#include "model/documentcontent.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"

#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QUrl>

#include <array>
#include <bit>
#include <cstring>
#include <unordered_map>

namespace marionette {
namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(GltfFormat)
};

// Triangles this reader builds at most (the mesh arrays stay well inside memory).
constexpr std::size_t kMaxTriangles = std::size_t(1) << 26;

/// Position and weights, bit for bit: what makes two glTF vertices one document vertex.
struct WeldKey
{
    std::array<std::uint32_t, 11> words{};
    bool operator==(const WeldKey &) const = default;
};

struct WeldKeyHash
{
    std::size_t operator()(const WeldKey &k) const noexcept
    {
        std::uint64_t h = 1469598103934665603ull; // FNV-1a over the words
        for (std::uint32_t w : k.words)
            h = (h ^ w) * 1099511628211ull;
        return std::size_t(h);
    }
};

struct Corner
{
    int vertex = 0;
    OpenMesh::Vec3f normal{0, 0, 0};
    OpenMesh::Vec2f uv{0, 0};
};

struct Triangle
{
    Corner corner[3];
    bool hasNormals = false;
    int group = 0;
};

struct SceneMesh
{
    std::vector<OpenMesh::Vec3f> points;
    std::vector<SkinInfluences> weights;
    std::vector<Triangle> triangles;
    std::vector<MeshGroup> groups;
    std::unordered_map<WeldKey, int, WeldKeyHash> welded;
    int moreThanFour = 0;
    int skippedPrimitives = 0;
};

/// Triangle corner indices of a primitive (list, strip or fan), each checked against `count`.
bool triangleIndices(const tinygltf::Model &model, const tinygltf::Primitive &p, std::size_t count,
                     std::vector<std::uint32_t> *out, QString *problem)
{
    std::vector<std::uint32_t> raw;
    if (p.indices >= 0) {
        if (!readGltfUints(model, p.indices, 1, &raw, problem))
            return false;
    } else {
        raw.resize(count);
        for (std::size_t i = 0; i < count; ++i)
            raw[i] = static_cast<std::uint32_t>(i);
    }
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] >= count) {
            *problem = Text::tr("index %1 (at %2) is out of range: the primitive has %3 vertices")
                           .arg(raw[i])
                           .arg(i)
                           .arg(count);
            return false;
        }
    }
    out->clear();
    if (p.mode == TINYGLTF_MODE_TRIANGLES || p.mode == -1) {
        raw.resize(raw.size() / 3 * 3);
        *out = std::move(raw);
    } else if (p.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (std::size_t i = 2; i < raw.size(); ++i) {
            const bool even = i % 2 == 0;
            out->insert(out->end(), {raw[even ? i - 2 : i - 1], raw[even ? i - 1 : i - 2], raw[i]});
        }
    } else if (p.mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        for (std::size_t i = 2; i < raw.size(); ++i)
            out->insert(out->end(), {raw[0], raw[i - 1], raw[i]});
    }
    return true;
}

/// Influences of every vertex of a primitive from all its JOINTS_n/WEIGHTS_n pairs.
bool primitiveWeights(const tinygltf::Model &model, const tinygltf::Primitive &p, int skin,
                      const std::vector<JointId> &jointOfNode, std::size_t count,
                      std::vector<SkinInfluences> *out, int *moreThanFour, QString *problem)
{
    out->assign(count, SkinInfluences{});
    if (skin < 0)
        return true;
    const std::vector<int> &skinJoints = model.skins[std::size_t(skin)].joints;
    std::vector<std::vector<std::pair<JointId, float>>> pairs(count);
    for (int set = 0;; ++set) {
        const auto j = p.attributes.find("JOINTS_" + std::to_string(set));
        const auto w = p.attributes.find("WEIGHTS_" + std::to_string(set));
        if (j == p.attributes.end() || w == p.attributes.end())
            break;
        std::vector<std::uint32_t> joints;
        std::vector<float> weights;
        if (!readGltfUints(model, j->second, 4, &joints, problem) ||
            !readGltfFloats(model, w->second, 4, &weights, problem))
            return false;
        if (joints.size() != 4 * count || weights.size() != 4 * count) {
            *problem = Text::tr("JOINTS_%1/WEIGHTS_%1 do not have one entry per vertex").arg(set);
            return false;
        }
        for (std::size_t v = 0; v < count; ++v) {
            for (int k = 0; k < 4; ++k) {
                const float weight = weights[4 * v + k];
                if (!(weight > 0.0f))
                    continue;
                const std::uint32_t index = joints[4 * v + k];
                if (index >= skinJoints.size()) {
                    *problem = Text::tr("vertex %1 names joint %2; the skin has %3")
                                   .arg(v)
                                   .arg(index)
                                   .arg(skinJoints.size());
                    return false;
                }
                const int node = skinJoints[index];
                if (node >= 0 && std::size_t(node) < jointOfNode.size())
                    pairs[v].emplace_back(jointOfNode[std::size_t(node)], weight);
            }
        }
    }
    for (std::size_t v = 0; v < count; ++v) {
        if (pairs[v].size() > std::size_t(SkinInfluences::kMaxInfluences))
            ++*moreThanFour;
        (*out)[v] = SkinInfluences::fromPairs(pairs[v]);
    }
    return true;
}

bool addPrimitive(const tinygltf::Model &model, const tinygltf::Node &node,
                  const Eigen::Matrix4d &world, const tinygltf::Primitive &p, QString groupName,
                  const std::vector<JointId> &jointOfNode, SceneMesh *scene, QString *problem)
{
    if (p.mode != -1 && p.mode != TINYGLTF_MODE_TRIANGLES &&
        p.mode != TINYGLTF_MODE_TRIANGLE_STRIP && p.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        ++scene->skippedPrimitives;
        return true;
    }
    const auto position = p.attributes.find("POSITION");
    if (position == p.attributes.end()) {
        ++scene->skippedPrimitives;
        return true;
    }
    std::vector<float> positions, normals, uvs;
    if (!readGltfFloats(model, position->second, 3, &positions, problem))
        return false;
    const std::size_t count = positions.size() / 3;
    if (const auto n = p.attributes.find("NORMAL"); n != p.attributes.end()) {
        if (!readGltfFloats(model, n->second, 3, &normals, problem))
            return false;
    }
    if (const auto t = p.attributes.find("TEXCOORD_0"); t != p.attributes.end()) {
        if (!readGltfFloats(model, t->second, 2, &uvs, problem))
            return false;
    }
    if ((!normals.empty() && normals.size() != 3 * count) ||
        (!uvs.empty() && uvs.size() != 2 * count)) {
        *problem = Text::tr("its attributes do not all have %1 vertices").arg(count);
        return false;
    }
    std::vector<std::uint32_t> indices;
    if (!triangleIndices(model, p, count, &indices, problem))
        return false;
    if (scene->triangles.size() + indices.size() / 3 > kMaxTriangles) {
        *problem = Text::tr("more than %1 triangles").arg(kMaxTriangles);
        return false;
    }
    std::vector<SkinInfluences> weights;
    if (!primitiveWeights(model, p, node.skin, jointOfNode, count, &weights, &scene->moreThanFour,
                          problem))
        return false;

    // A skinned mesh ignores its node transform (glTF 2.0 §3.7.3); others are placed by it.
    const bool place = node.skin < 0 && !world.isIdentity();
    const Eigen::Matrix3d linear = world.topLeftCorner<3, 3>();
    const Eigen::Matrix3d normalMatrix = linear.inverse().transpose();
    std::vector<int> vertexOf(count);
    for (std::size_t v = 0; v < count; ++v) {
        OpenMesh::Vec3f point(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
        if (place) {
            const Eigen::Vector3d q =
                (world * Eigen::Vector4d(point[0], point[1], point[2], 1)).head<3>();
            point = OpenMesh::Vec3f(float(q.x()), float(q.y()), float(q.z()));
        }
        WeldKey key;
        std::memcpy(key.words.data(), point.data(), 12);
        for (int k = 0; k < 4; ++k) {
            key.words[3 + k] = weights[v].joints[k].value;
            key.words[7 + k] = std::bit_cast<std::uint32_t>(weights[v].weights[k]);
        }
        const auto [it, added] =
            scene->welded.try_emplace(key, static_cast<int>(scene->points.size()));
        if (added) {
            scene->points.push_back(point);
            scene->weights.push_back(weights[v]);
        }
        vertexOf[v] = it->second;
    }
    const int group = static_cast<int>(scene->groups.size());
    MeshGroup meshGroup;
    meshGroup.name = std::move(groupName);
    meshGroup.materialIndex =
        p.material >= 0 && std::size_t(p.material) < model.materials.size() ? p.material : -1;
    scene->groups.push_back(meshGroup);
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
        Triangle t;
        t.group = group;
        t.hasNormals = !normals.empty();
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t v = indices[i + c];
            t.corner[c].vertex = vertexOf[v];
            if (t.hasNormals) {
                Eigen::Vector3d n(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
                if (place)
                    n = (normalMatrix * n).normalized();
                t.corner[c].normal = OpenMesh::Vec3f(float(n.x()), float(n.y()), float(n.z()));
            }
            if (!uvs.empty())
                t.corner[c].uv = OpenMesh::Vec2f(uvs[2 * v], uvs[2 * v + 1]);
        }
        scene->triangles.push_back(t);
    }
    return true;
}

Material importMaterial(const tinygltf::Model &model, const tinygltf::Material &gm, int index,
                        QStringList *warnings)
{
    Material m;
    m.name = gm.name.empty() ? QStringLiteral("material_%1").arg(index)
                             : QString::fromStdString(gm.name);
    const std::vector<double> &base = gm.pbrMetallicRoughness.baseColorFactor;
    if (base.size() == 4) {
        for (int c = 0; c < 4; ++c)
            m.diffuse[c] = static_cast<float>(base[c]);
        m.transparency = static_cast<float>(base[3]);
        m.diffuse[3] = 1.0f;
    }
    if (gm.emissiveFactor.size() == 3) {
        for (int c = 0; c < 3; ++c)
            m.emissive[c] = static_cast<float>(gm.emissiveFactor[c]);
    }
    m.shininess = shininessFromRoughness(gm.pbrMetallicRoughness.roughnessFactor);
    const int texture = gm.pbrMetallicRoughness.baseColorTexture.index;
    if (texture >= 0 && std::size_t(texture) < model.textures.size()) {
        const int source = model.textures[std::size_t(texture)].source;
        if (source >= 0 && std::size_t(source) < model.images.size()) {
            const tinygltf::Image &image = model.images[std::size_t(source)];
            if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0)
                m.texture = QUrl::fromPercentEncoding(QByteArray::fromStdString(image.uri));
            else if (warnings)
                warnings->append(Text::tr("material '%1': its embedded texture is not kept (a "
                                          "project refers to texture files)")
                                     .arg(m.name));
        }
    }
    return m;
}

} // namespace

bool importGltfScene(const tinygltf::Model &model, const GltfNodeGraph &graph, DocumentContent *out,
                     QString *problem, QStringList *warnings)
{
    auto warn = [warnings](const QString &message) {
        if (warnings)
            warnings->append(message);
    };
    // Skeleton first: the weights refer to its joints.
    GltfSkeleton skeleton;
    if (!importGltfSkeleton(model, graph, &skeleton, problem, warnings))
        return false;

    SceneMesh scene;
    for (int nodeIndex : graph.sceneNodes) {
        const tinygltf::Node &node = model.nodes[std::size_t(nodeIndex)];
        if (node.mesh < 0)
            continue;
        if (std::size_t(node.mesh) >= model.meshes.size()) {
            *problem = Text::tr("node %1 uses mesh %2, which does not exist")
                           .arg(nodeIndex)
                           .arg(node.mesh);
            return false;
        }
        if (node.skin >= 0 && std::size_t(node.skin) >= model.skins.size()) {
            *problem = Text::tr("node %1 uses skin %2, which does not exist")
                           .arg(nodeIndex)
                           .arg(node.skin);
            return false;
        }
        const tinygltf::Mesh &mesh = model.meshes[std::size_t(node.mesh)];
        const QString meshName = mesh.name.empty() ? QStringLiteral("mesh_%1").arg(node.mesh)
                                                   : QString::fromStdString(mesh.name);
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            const QString group = mesh.primitives.size() == 1
                                      ? meshName
                                      : QStringLiteral("%1_%2").arg(meshName).arg(p);
            QString why;
            if (!addPrimitive(model, node, graph.world[std::size_t(nodeIndex)], mesh.primitives[p],
                              group, skeleton.jointOfNode, &scene, &why)) {
                *problem = Text::tr("mesh %1, primitive %2: %3").arg(node.mesh).arg(p).arg(why);
                return false;
            }
        }
    }
    if (scene.skippedPrimitives > 0)
        warn(Text::tr("%n primitive(s) of points or lines, or without positions, were skipped",
                      nullptr, scene.skippedPrimitives));
    if (scene.moreThanFour > 0)
        warn(Text::tr("%n vertices had more than 4 joint influences; the 4 strongest were kept and "
                      "renormalised",
                      nullptr, scene.moreThanFour));

    DocumentContent content;
    for (std::size_t m = 0; m < model.materials.size(); ++m)
        content.materials.push_back(importMaterial(model, model.materials[m], int(m), warnings));
    content.groups = scene.groups;
    for (MeshGroup &g : content.groups)
        g.triangleOrder.clear();
    for (std::size_t t = 0; t < scene.triangles.size(); ++t)
        content.groups[std::size_t(scene.triangles[t].group)].triangleOrder.push_back(int(t));
    QString rigProblem;
    if (!content.rig.setJoints(skeleton.joints, &rigProblem)) {
        *problem = Text::tr("its skeleton: %1").arg(rigProblem);
        return false;
    }
    content.animation = skeleton.animation;

    // Nothing can fail from here on: build the mesh straight into *out.
    MeshBuilder builder(static_cast<int>(scene.points.size()),
                        static_cast<int>(scene.triangles.size()));
    for (const OpenMesh::Vec3f &p : scene.points)
        builder.addVertex(p);
    for (const Triangle &t : scene.triangles) {
        std::array<OpenMesh::Vec3f, 3> normals;
        std::array<OpenMesh::Vec2f, 3> uvs;
        for (int c = 0; c < 3; ++c) {
            normals[c] = t.corner[c].normal;
            uvs[c] = t.corner[c].uv;
        }
        builder.addTriangle(t.corner[0].vertex, t.corner[1].vertex, t.corner[2].vertex,
                            t.hasNormals ? &normals : nullptr, &uvs);
    }
    if (builder.duplicatedTriangles() > 0)
        warn(Text::tr("%n triangle(s) share edges or corners in a way a manifold mesh cannot; they "
                      "were kept with their own copies of the corners",
                      nullptr, builder.duplicatedTriangles()));
    out->materials = std::move(content.materials);
    out->groups = std::move(content.groups);
    out->rig = std::move(content.rig);
    out->animation = std::move(content.animation);
    out->referenceImages.clear();
    out->ms3d = Ms3dModelInfo();
    out->hanimTemplate.clear();
    out->inHanimFrame = false;
    out->unitsPerMetre = 1.0;
    builder.finish(&out->mesh);
    Mesh &mesh = out->mesh;
    auto group = meshprops::faceGroup(mesh);
    for (std::size_t t = 0; t < scene.triangles.size(); ++t)
        group[t] = scene.triangles[t].group;
    auto weights = meshprops::weights(mesh);
    for (std::size_t v = 0; v < scene.weights.size(); ++v)
        weights[v] = scene.weights[v];
    auto source = meshprops::sourceVertex(mesh);
    for (std::size_t v = scene.points.size(); v < mesh.n_vertices(); ++v)
        weights[v] = weights[std::size_t(source[v])];
    auto smoothing = meshprops::smoothingGroup(mesh);
    std::fill(smoothing.begin(), smoothing.end(), std::uint8_t(1));
    return true;
}

} // namespace marionette
