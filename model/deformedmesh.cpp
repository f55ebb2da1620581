#include "deformedmesh.h"

#include "documentcontent.h"
#include "meshproperties.h"
#include "rig.h"

#include "kinematics/localtoworldjob.h"
#include "kinematics/skinningjob.h"

#include <QtGlobal>

#include <unordered_map>

namespace marionette {
namespace {

// Below this many records one thread skins faster than starting workers (runSkinningThreaded
// decides the split; this only avoids calling it for tiny meshes).
constexpr size_t kThreadedMinimum = 32768;
// Positions and normals are packed xyz records.
constexpr size_t kXyz = 3 * sizeof(float);

void runSkinning(const SkinningJob &job)
{
    // rebuild() sized every buffer for the job, so validation cannot fail here.
    const bool ran =
        job.inPositions.count >= kThreadedMinimum ? runSkinningThreaded(job) : job.run();
    Q_ASSERT(ran);
    Q_UNUSED(ran);
}

} // namespace

void DeformedMesh::clear()
{
    *this = DeformedMesh();
}

bool DeformedMesh::rebuild(const DocumentContent &content)
{
    clear();
    const Mesh &mesh = content.mesh;
    const Rig &rig = content.rig;

    int jointCount = 0;
    if (!rig.isEmpty()) {
        std::optional<Skeleton> skeleton = rig.buildSkeleton();
        // SkinningJob addresses joints with 16 bits, and the last slot is the identity.
        if (!skeleton || skeleton->jointCount() > 65535)
            return false;
        m_skeleton = std::move(*skeleton);
        jointCount = m_skeleton.jointCount();
        m_skeletonToRig.assign(m_skeleton.sourceIndices().begin(),
                               m_skeleton.sourceIndices().end());
        for (int s = 0; s < jointCount; ++s) {
            m_jointSlot.emplace(rig.joints()[m_skeletonToRig[s]].id.value,
                                static_cast<std::uint16_t>(s));
        }
        m_inverseBind.resize(jointCount);
        m_skeletonWorld.resize(jointCount);
        m_world.resize(jointCount);
        m_angles.assign(jointCount, Eigen::Vector3d::Zero());
        if (!computeInverseBindMatrices(m_skeleton, m_inverseBind)) {
            clear();
            return false;
        }
        m_skinning.assign(jointCount + 1, Eigen::Matrix4f::Identity());
    }

    const int vertexCount = static_cast<int>(mesh.n_vertices());
    m_bindPositions.resize(3 * static_cast<size_t>(vertexCount));
    m_bindNormals.resize(3 * static_cast<size_t>(vertexCount));
    const bool hasVertexNormals = mesh.has_vertex_normals();
    for (int v = 0; v < vertexCount; ++v) {
        const OpenMesh::VertexHandle vh(v);
        const OpenMesh::Vec3f p = mesh.point(vh);
        const OpenMesh::Vec3f n = hasVertexNormals ? mesh.normal(vh) : OpenMesh::Vec3f(0, 0, 0);
        for (int k = 0; k < 3; ++k) {
            m_bindPositions[3 * v + k] = p[k];
            m_bindNormals[3 * v + k] = n[k];
        }
    }

    // Triangles and corner normals in face order, corners in the face's halfedge order.
    const bool hasCornerNormals = mesh.has_halfedge_normals();
    m_triangles.reserve(3 * mesh.n_faces());
    m_bindCornerNormals.reserve(9 * mesh.n_faces());
    for (auto face : mesh.faces()) {
        for (auto heh : mesh.fh_range(face)) {
            const int v = mesh.to_vertex_handle(heh).idx();
            m_triangles.push_back(static_cast<std::uint32_t>(v));
            const OpenMesh::Vec3f n =
                hasCornerNormals ? mesh.normal(heh)
                                 : OpenMesh::Vec3f(m_bindNormals[3 * v], m_bindNormals[3 * v + 1],
                                                   m_bindNormals[3 * v + 2]);
            for (int k = 0; k < 3; ++k) {
                m_bindCornerNormals.push_back(n[k]);
                m_cornersFollowVertices =
                    m_cornersFollowVertices && n[k] == m_bindNormals[3 * v + k];
            }
        }
    }

    // Influences: 4 slots per vertex, padded with weight 0; weights renormalised over the
    // joints the rig has; vertices left without any go to the identity slot.
    if (jointCount > 0) {
        const auto weights = meshprops::weights(mesh);
        const auto identity = static_cast<std::uint16_t>(jointCount);
        m_jointIndices.assign(4 * static_cast<size_t>(vertexCount), identity);
        m_weights.assign(4 * static_cast<size_t>(vertexCount), 0.0f);
        int maxUsed = 1;
        for (int v = 0; v < vertexCount; ++v)
            maxUsed = std::max(maxUsed, readInfluences(v, weights));
        m_influences = maxUsed;
        if (!m_cornersFollowVertices) {
            m_cornerJointIndices.resize(4 * m_triangles.size());
            m_cornerWeights.resize(4 * m_triangles.size());
            m_cornerScratch.resize(3 * m_triangles.size());
            copyCornerInfluences();
        }
    }

    m_positions = m_bindPositions;
    m_normals = m_bindNormals;
    m_cornerNormals = m_bindCornerNormals;
    m_vertexCount = vertexCount;
    if (jointCount > 0)
        update(rig); // start in the rig's current pose
    return true;
}

int DeformedMesh::readInfluences(int v, std::span<const SkinInfluences> weights)
{
    // Four slots per vertex, padded with weight 0; weights renormalised over the joints the rig
    // has; a vertex left without any goes to the identity slot (stays at its bind position).
    const auto identity = static_cast<std::uint16_t>(m_skeleton.jointCount());
    std::uint16_t *indices = &m_jointIndices[4 * static_cast<size_t>(v)];
    float *weightSlots = &m_weights[4 * static_cast<size_t>(v)];
    std::fill_n(indices, 4, identity);
    std::fill_n(weightSlots, 4, 0.0f);
    int used = 0;
    float sum = 0.0f;
    if (static_cast<size_t>(v) < weights.size()) {
        const SkinInfluences &influences = weights[v];
        for (int k = 0; k < SkinInfluences::kMaxInfluences; ++k) {
            const float w = influences.weights[k];
            const auto it = m_jointSlot.find(influences.joints[k].value);
            if (!(w > 0.0f) || !influences.joints[k].isValid() || it == m_jointSlot.end())
                continue;
            indices[used] = it->second;
            weightSlots[used] = w;
            sum += w;
            ++used;
        }
    }
    if (used == 0 || !(sum > 0.0f)) {
        indices[0] = identity;
        weightSlots[0] = 1.0f;
        return 1;
    }
    for (int k = 0; k < used; ++k)
        weightSlots[k] /= sum;
    return used;
}

void DeformedMesh::copyCornerInfluences()
{
    const size_t corners = m_triangles.size();
    for (size_t c = 0; c < corners; ++c) {
        const size_t v = m_triangles[c];
        for (int k = 0; k < 4; ++k) {
            m_cornerJointIndices[4 * c + k] = m_jointIndices[4 * v + k];
            m_cornerWeights[4 * c + k] = m_weights[4 * v + k];
        }
    }
}

void DeformedMesh::updateWeights(const DocumentContent &content, std::span<const int> vertices)
{
    if (m_skeleton.jointCount() == 0 || m_vertexCount == 0 ||
        content.mesh.n_vertices() != static_cast<size_t>(m_vertexCount))
        return;
    const auto weights = meshprops::weights(content.mesh);
    int maxUsed = m_influences;
    if (vertices.empty()) {
        for (int v = 0; v < m_vertexCount; ++v)
            maxUsed = std::max(maxUsed, readInfluences(v, weights));
    } else {
        for (int v : vertices) {
            if (v >= 0 && v < m_vertexCount)
                maxUsed = std::max(maxUsed, readInfluences(v, weights));
        }
        // Corner copies of split vertices carry their source's weights (few; re-read them all).
        for (int v = meshprops::sourceVertexCount(content.mesh); v < m_vertexCount; ++v)
            maxUsed = std::max(maxUsed, readInfluences(v, weights));
    }
    m_influences = maxUsed;
    if (!m_cornersFollowVertices)
        copyCornerInfluences();
}

bool DeformedMesh::updateBindGeometry(const DocumentContent &content, std::span<const int> vertices)
{
    const Mesh &mesh = content.mesh;
    if (mesh.n_vertices() != static_cast<size_t>(m_vertexCount) ||
        3 * mesh.n_faces() != m_triangles.size())
        return false;
    const bool hasVertexNormals = mesh.has_vertex_normals();
    auto readVertex = [&](int v) {
        const OpenMesh::VertexHandle vh(v);
        const OpenMesh::Vec3f p = mesh.point(vh);
        const OpenMesh::Vec3f n = hasVertexNormals ? mesh.normal(vh) : OpenMesh::Vec3f(0, 0, 0);
        for (int k = 0; k < 3; ++k) {
            m_bindPositions[3 * static_cast<size_t>(v) + k] = p[k];
            m_bindNormals[3 * static_cast<size_t>(v) + k] = n[k];
        }
    };
    // Corner normals first: when they no longer follow the vertices the corner pass needs
    // influences of its own, which only rebuild() sets up.
    const bool hasCornerNormals = mesh.has_halfedge_normals();
    if (hasCornerNormals) {
        size_t c = 0;
        for (auto face : mesh.faces()) {
            for (auto heh : mesh.fh_range(face)) {
                const OpenMesh::Vec3f n = mesh.normal(heh);
                if (m_cornersFollowVertices) {
                    const OpenMesh::Vec3f vn = hasVertexNormals
                                                   ? mesh.normal(mesh.to_vertex_handle(heh))
                                                   : OpenMesh::Vec3f(0, 0, 0);
                    if (n != vn && m_skeleton.jointCount() > 0)
                        return false;
                }
                for (int k = 0; k < 3; ++k)
                    m_bindCornerNormals[3 * c + k] = n[k];
                ++c;
            }
        }
    }
    if (vertices.empty()) {
        for (int v = 0; v < m_vertexCount; ++v)
            readVertex(v);
    } else {
        for (int v : vertices) {
            if (v >= 0 && v < m_vertexCount)
                readVertex(v);
        }
    }
    if (m_skeleton.jointCount() > 0) {
        update(content.rig);
        return true;
    }
    // No rig: the rest mesh is what is drawn.
    m_positions = m_bindPositions;
    m_normals = m_bindNormals;
    m_cornerNormals = m_bindCornerNormals;
    return true;
}

void DeformedMesh::update(const Rig &rig)
{
    const int jointCount = m_skeleton.jointCount();
    if (jointCount == 0 || rig.jointCount() != jointCount)
        return; // no rig (rest positions stand) or not the structure rebuild() saw
    const std::vector<RigJoint> &joints = rig.joints();
    for (int s = 0; s < jointCount; ++s)
        m_angles[s] = joints[m_skeletonToRig[s]].pose;

    LocalToWorldJob fk;
    fk.skeleton = &m_skeleton;
    fk.angles = m_angles;
    fk.world = m_skeletonWorld;
    fk.run();
    for (int s = 0; s < jointCount; ++s) {
        m_skinning[s] = (m_skeletonWorld[s] * m_inverseBind[s]).cast<float>();
        m_world[m_skeletonToRig[s]] = m_skeletonWorld[s];
    }
    if (m_vertexCount == 0)
        return;

    const size_t n = static_cast<size_t>(m_vertexCount);
    SkinningJob job;
    job.skinningMatrices = m_skinning;
    job.influences = m_influences;
    job.jointIndices = {m_jointIndices.data(), n, 4 * sizeof(std::uint16_t)};
    job.weights = {m_weights.data(), n, 4 * sizeof(float)};
    job.inPositions = {m_bindPositions.data(), n, kXyz};
    job.inNormals = {m_bindNormals.data(), n, kXyz};
    job.outPositions = {m_positions.data(), n, kXyz};
    job.outNormals = {m_normals.data(), n, kXyz};
    runSkinning(job);
    skinCorners();
}

void DeformedMesh::skinCorners()
{
    const size_t corners = m_triangles.size();
    if (corners == 0)
        return;
    if (m_cornersFollowVertices) {
        // Every corner normal was its vertex normal in the bind pose, so it still is.
        for (size_t c = 0; c < corners; ++c) {
            const float *n = &m_normals[3 * static_cast<size_t>(m_triangles[c])];
            float *out = &m_cornerNormals[3 * c];
            out[0] = n[0];
            out[1] = n[1];
            out[2] = n[2];
        }
        return;
    }
    // SkinningJob always transforms positions; the corner pass feeds it the normals there too
    // and discards that output (one blend of the matrices serves both).
    SkinningJob job;
    job.skinningMatrices = m_skinning;
    job.influences = m_influences;
    job.jointIndices = {m_cornerJointIndices.data(), corners, 4 * sizeof(std::uint16_t)};
    job.weights = {m_cornerWeights.data(), corners, 4 * sizeof(float)};
    job.inPositions = {m_bindCornerNormals.data(), corners, kXyz};
    job.outPositions = {m_cornerScratch.data(), corners, kXyz};
    job.inNormals = {m_bindCornerNormals.data(), corners, kXyz};
    job.outNormals = {m_cornerNormals.data(), corners, kXyz};
    runSkinning(job);
}

} // namespace marionette
