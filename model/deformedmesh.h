#pragma once

#include "kinematics/skeleton.h"

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace marionette {

struct DocumentContent;
class Rig;
struct SkinInfluences;

/// The mesh as drawn and exported: per-corner (triangle soup) float positions and normals of the
/// skinned mesh in the rig's current preview pose. `rebuild()` after topology, weight or rig
/// structure changes (allocates); `update()` after pose or joint-transform changes (FK + linear
/// blend skinning, no allocation: the real-time path).
class DeformedMesh
{
public:
    /// Re-reads mesh, weights and rig. Returns false (and stays empty) if the rig is invalid.
    bool rebuild(const DocumentContent &content);
    /// Re-poses from the rig's joints (same structure as at rebuild()). Cheap.
    void update(const Rig &rig);
    /// Re-reads the weights of `vertices` (source vertices; their corner copies follow): what a
    /// brush dab costs instead of a rebuild(). Same mesh and rig structure as at rebuild(); an
    /// empty list re-reads every vertex. Call update() after it when the rig is posed (in the
    /// rest pose weights move nothing).
    void updateWeights(const DocumentContent &content, std::span<const int> vertices);

    /// Re-reads the rest positions and vertex normals of `vertices` (all when empty) and every
    /// corner normal, then re-poses: what a drag of some vertices costs instead of a rebuild()
    /// (no allocation). Same topology, weights and rig structure as at rebuild(). Returns false,
    /// changing nothing, when the mesh no longer has that structure or its corner normals
    /// stopped following the vertex normals (then rebuild()).
    bool updateBindGeometry(const DocumentContent &content, std::span<const int> vertices);

    bool isEmpty() const { return m_vertexCount == 0; }
    /// Number of mesh vertices (source + duplicates) and triangles.
    int vertexCount() const { return m_vertexCount; }
    int triangleCount() const { return static_cast<int>(m_triangles.size() / 3); }

    /// Skinned vertex positions / normals, 3 floats per mesh vertex. Normals are blended, not
    /// renormalised (unit length in the rest pose; shaders and exporters normalise).
    std::span<const float> vertexPositions() const { return m_positions; }
    std::span<const float> vertexNormals() const { return m_normals; }
    /// Corner normals (3 floats per corner, 3 corners per triangle) skinned like the vertices.
    std::span<const float> cornerNormals() const { return m_cornerNormals; }
    /// Vertex indices, 3 per triangle, face order.
    std::span<const std::uint32_t> triangles() const { return m_triangles; }
    /// World matrices of the joints in the current pose (rig order).
    std::span<const Eigen::Matrix4d> jointWorld() const { return m_world; }

private:
    void clear();
    void skinCorners();
    /// Fills vertex v's four influence slots from `weights`; returns the slots used.
    int readInfluences(int v, std::span<const SkinInfluences> weights);
    void copyCornerInfluences();

    int m_vertexCount = 0;
    Skeleton m_skeleton;
    // Skeleton::build() keeps a parents-first rig in its order; these map the two anyway.
    std::vector<int> m_skeletonToRig;             // rig index of skeleton joint s
    std::vector<Eigen::Matrix4d> m_inverseBind;   // skeleton order
    std::vector<Eigen::Matrix4d> m_skeletonWorld; // LocalToWorldJob output, skeleton order
    std::vector<Eigen::Matrix4d> m_world;         // rig order (what jointWorld() returns)
    std::vector<Eigen::Vector3d> m_angles;        // skeleton order
    // One per joint plus a last identity slot: unskinned vertices (and weights on joints the
    // rig no longer has) point there, so they stay at their bind position.
    std::vector<Eigen::Matrix4f> m_skinning;
    int m_influences = 1;                                         // largest used slot count (1..4)
    std::vector<std::uint16_t> m_jointIndices;                    // 4 per vertex (skeleton indices)
    std::vector<float> m_weights;                                 // 4 per vertex
    std::unordered_map<std::uint32_t, std::uint16_t> m_jointSlot; // JointId -> skeleton index
    std::vector<float> m_bindPositions, m_bindNormals, m_bindCornerNormals;
    // Corner normals equal to their vertex's (smooth meshes) are gathered from the skinned
    // vertex normals instead of being skinned again.
    bool m_cornersFollowVertices = true;
    std::vector<std::uint16_t> m_cornerJointIndices; // 4 per corner (only when skinned apart)
    std::vector<float> m_cornerWeights;
    std::vector<float> m_cornerScratch; // SkinningJob's position output for the corner pass
    std::vector<float> m_positions, m_normals, m_cornerNormals;
    std::vector<std::uint32_t> m_triangles;
};

} // namespace marionette
