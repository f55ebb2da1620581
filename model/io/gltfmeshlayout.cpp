#include "gltfmeshlayout.h"

#include "model/meshproperties.h"
#include "model/rig.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>

namespace marionette {
namespace {

// A normal this close to unit length is written as it is (bit-exact); Khronos' validator accepts
// far more (its threshold is about 6e-3), so float rounding of a unit vector never needs a fix.
constexpr float kUnitTolerance = 1e-4f;
// Weights summing this close to 1 are written as they are.
constexpr float kWeightSumTolerance = 1e-5f;

bool sameBits(const float *a, const float *b, int n)
{
    for (int i = 0; i < n; ++i) {
        if (std::bit_cast<std::uint32_t>(a[i]) != std::bit_cast<std::uint32_t>(b[i]))
            return false;
    }
    return true;
}

/// The unit normal written for a corner: the corner's own when it is one, else normalised, else
/// the face normal (a zero or broken normal), else +Y.
OpenMesh::Vec3f unitNormal(const OpenMesh::Vec3f &n, const OpenMesh::Vec3f &faceNormal)
{
    const float length = n.norm();
    if (std::isfinite(length) && std::abs(length - 1.0f) <= kUnitTolerance)
        return n;
    if (std::isfinite(length) && length > 1e-12f)
        return n / length;
    const float faceLength = faceNormal.norm();
    if (std::isfinite(faceLength) && faceLength > 1e-12f)
        return faceNormal / faceLength;
    return {0.0f, 1.0f, 0.0f};
}

struct EncodedWeights
{
    std::uint16_t joints[4] = {0, 0, 0, 0};
    float weights[4] = {0, 0, 0, 0};
    bool repaired = false;
};

/// One vertex's influences as JOINTS_0/WEIGHTS_0: existing joints of positive weight, summing
/// to 1 (renormalised only when they do not already), or all on the extra joint.
EncodedWeights encodeWeights(const SkinInfluences &w, const std::vector<int> &jointIndexOfId,
                             std::uint16_t unskinnedJoint)
{
    EncodedWeights e;
    int n = 0;
    float sum = 0.0f;
    for (int k = 0; k < SkinInfluences::kMaxInfluences; ++k) {
        const std::uint32_t id = w.joints[k].value;
        const int index = id < jointIndexOfId.size() ? jointIndexOfId[id] : -1;
        if (!w.joints[k].isValid() || !(w.weights[k] > 0.0f) || !std::isfinite(w.weights[k])) {
            if (w.joints[k].isValid() || w.weights[k] != 0.0f)
                e.repaired = true;
            continue;
        }
        if (index < 0) {
            e.repaired = true;
            continue;
        }
        e.joints[n] = static_cast<std::uint16_t>(index);
        e.weights[n] = w.weights[k];
        sum += w.weights[k];
        ++n;
    }
    if (n == 0) {
        e.joints[0] = unskinnedJoint;
        e.weights[0] = 1.0f;
        return e;
    }
    if (std::abs(sum - 1.0f) > kWeightSumTolerance) {
        for (int k = 0; k < n; ++k)
            e.weights[k] /= sum;
        e.repaired = true;
    }
    return e;
}

} // namespace

SkinInfluences decodeGltfInfluences(const std::uint16_t joints[4], const float weights[4],
                                    const std::vector<JointId> &jointIds)
{
    SkinInfluences s;
    for (int k = 0; k < SkinInfluences::kMaxInfluences; ++k) {
        if (!(weights[k] > 0.0f) || joints[k] >= jointIds.size())
            continue;
        s.joints[k] = jointIds[joints[k]];
        s.weights[k] = s.joints[k].isValid() ? weights[k] : 0.0f;
    }
    return s;
}

GltfMeshLayout buildGltfMeshLayout(const Mesh &mesh, const Rig &rig, bool skinned)
{
    GltfMeshLayout layout;
    const int sourceCount = meshprops::sourceVertexCount(mesh);
    layout.sourceVertexCount = sourceCount;
    layout.faceCount = static_cast<int>(mesh.n_faces());
    const auto source = meshprops::sourceVertex(mesh);
    const auto faceGroup = meshprops::faceGroup(mesh);
    const auto weights = meshprops::weights(mesh);
    auto sourceOf = [&](int v) { return v >= sourceCount && !source.empty() ? source[v] : v; };

    // Faces by group value, each list in face order; groups in ascending order.
    std::map<int, std::vector<int>> facesOfGroup;
    for (int f = 0; f < layout.faceCount; ++f)
        facesOfGroup[faceGroup.empty() ? 0 : faceGroup[f]].push_back(f);

    std::vector<int> jointIndexOfId;
    std::vector<JointId> jointIds;
    for (int i = 0; i < rig.jointCount(); ++i) {
        const std::uint32_t id = rig.joints()[i].id.value;
        if (jointIndexOfId.size() <= id)
            jointIndexOfId.resize(id + 1, -1);
        jointIndexOfId[id] = i;
        jointIds.push_back(rig.joints()[i].id);
    }
    const auto unskinnedJoint = static_cast<std::uint16_t>(rig.jointCount());
    jointIds.push_back(JointId{}); // the extra joint decodes as "no joint"

    // Per source vertex, the glTF vertices made for it in the current primitive: a linked list
    // (head, next) stamped with the primitive, so no hashing and no clearing between groups.
    std::vector<int> head(sourceCount, -1), stamp(sourceCount, -1);
    std::vector<int> next;
    std::vector<float> exactNormals; // the document's corner normal of each glTF vertex
    std::vector<unsigned char> referenced(sourceCount, 0);
    const size_t corners = 3 * static_cast<size_t>(layout.faceCount);
    layout.positions.reserve(corners);
    layout.normals.reserve(corners);
    layout.uvs.reserve(corners);
    layout.faceOfTriangle.reserve(layout.faceCount);

    int primitiveIndex = 0;
    for (const auto &[group, faces] : facesOfGroup) {
        GltfMeshLayout::Primitive primitive;
        primitive.group = group;
        primitive.firstVertex = layout.vertexCount();
        primitive.indices.reserve(3 * faces.size());
        for (int f : faces) {
            const Mesh::FaceHandle fh(f);
            int k = 0;
            for (auto h : mesh.fh_range(fh)) {
                if (k == 3)
                    break;
                const int v = sourceOf(mesh.to_vertex_handle(h).idx());
                const OpenMesh::Vec3f n = mesh.normal(h);
                const OpenMesh::Vec2f uv = mesh.texcoord2D(h);
                if (stamp[v] != primitiveIndex) {
                    stamp[v] = primitiveIndex;
                    head[v] = -1;
                }
                int found = -1;
                for (int g = head[v]; g >= 0; g = next[g]) {
                    if (sameBits(&exactNormals[3 * size_t(g)], n.data(), 3) &&
                        sameBits(&layout.uvs[2 * size_t(g)], uv.data(), 2)) {
                        found = g;
                        break;
                    }
                }
                const OpenMesh::Vec3f written = unitNormal(n, mesh.normal(fh));
                if (found < 0) {
                    found = layout.vertexCount();
                    next.push_back(head[v]);
                    head[v] = found;
                    layout.vertexSource.push_back(static_cast<std::uint32_t>(v));
                    const OpenMesh::Vec3f p = mesh.point(Mesh::VertexHandle(v));
                    layout.positions.insert(layout.positions.end(), {p[0], p[1], p[2]});
                    layout.normals.insert(layout.normals.end(),
                                          {written[0], written[1], written[2]});
                    exactNormals.insert(exactNormals.end(), {n[0], n[1], n[2]});
                    layout.uvs.insert(layout.uvs.end(), {uv[0], uv[1]});
                }
                if (!sameBits(written.data(), n.data(), 3)) {
                    GltfMeshLayout::NormalFix fix;
                    fix.corner = static_cast<std::uint32_t>(3 * f + k);
                    std::copy_n(n.data(), 3, fix.normal);
                    layout.normalFixes.push_back(fix);
                }
                referenced[v] = 1;
                primitive.indices.push_back(
                    static_cast<std::uint32_t>(found - primitive.firstVertex));
                ++k;
            }
            layout.faceOfTriangle.push_back(static_cast<std::uint32_t>(f));
        }
        primitive.vertexCount = layout.vertexCount() - primitive.firstVertex;
        layout.primitives.push_back(std::move(primitive));
        ++primitiveIndex;
    }

    for (int v = 0; v < sourceCount; ++v) {
        if (referenced[v])
            continue;
        GltfMeshLayout::LooseVertex loose;
        loose.vertex = static_cast<std::uint32_t>(v);
        const OpenMesh::Vec3f p = mesh.point(Mesh::VertexHandle(v));
        std::copy_n(p.data(), 3, loose.position);
        layout.looseVertices.push_back(loose);
        if (v < static_cast<int>(weights.size()) && weights[v] != SkinInfluences{})
            layout.weightsExact = false;
    }

    if (!skinned) {
        layout.weightsExact =
            std::all_of(weights.begin(), weights.end(),
                        [](const SkinInfluences &w) { return w == SkinInfluences{}; });
        return layout;
    }
    // Weights: encoded once per source vertex, copied to its glTF vertices.
    std::vector<EncodedWeights> encoded(sourceCount);
    for (int v = 0; v < sourceCount; ++v) {
        const SkinInfluences w =
            v < static_cast<int>(weights.size()) ? weights[v] : SkinInfluences{};
        encoded[v] = encodeWeights(w, jointIndexOfId, unskinnedJoint);
        if (encoded[v].repaired)
            ++layout.weightsRepaired;
        if (layout.weightsExact &&
            decodeGltfInfluences(encoded[v].joints, encoded[v].weights, jointIds) != w)
            layout.weightsExact = false;
    }
    layout.joints.resize(4 * size_t(layout.vertexCount()));
    layout.weights.resize(4 * size_t(layout.vertexCount()));
    for (int g = 0; g < layout.vertexCount(); ++g) {
        const EncodedWeights &e = encoded[layout.vertexSource[g]];
        std::copy_n(e.joints, 4, &layout.joints[4 * size_t(g)]);
        std::copy_n(e.weights, 4, &layout.weights[4 * size_t(g)]);
        if (e.joints[0] == unskinnedJoint)
            layout.usesUnskinnedJoint = true;
    }
    return layout;
}

} // namespace marionette
