#pragma once

#include "model/jointid.h"
#include "model/mesh.h"
#include "model/skininfluences.h"

#include <cstdint>
#include <vector>

namespace marionette {

class Rig;

/// The document mesh as glTF needs it: one primitive per face group, and in each primitive one
/// glTF vertex per distinct (file vertex, corner normal, corner UV), since glTF keeps normals and
/// UVs per vertex where MS3D keeps them per corner. Also what a reader needs to undo the split
/// exactly (which file vertex each glTF vertex is, which face each triangle is) and what glTF
/// cannot hold as such (corner normals that are not unit length, vertices no face uses, weights
/// that are not a normalised set of existing joints). Pure data, built by buildGltfMeshLayout().
struct GltfMeshLayout
{
    struct Primitive
    {
        /// The faces' meshprops::faceGroup value (may be outside the document's groups).
        int group = 0;
        int firstVertex = 0; ///< into the concatenated vertex arrays below
        int vertexCount = 0;
        /// Triangle corners as indices local to the primitive, 3 per face, in face order.
        std::vector<std::uint32_t> indices;
    };
    /// A corner whose normal glTF gets normalised; `normal` is the document's exact value.
    struct NormalFix
    {
        std::uint32_t corner = 0; ///< face * 3 + corner (fh_range order)
        float normal[3] = {0, 0, 0};
    };
    /// A file vertex that no face uses (glTF has no vertex outside a primitive).
    struct LooseVertex
    {
        std::uint32_t vertex = 0;
        float position[3] = {0, 0, 0};
    };

    int sourceVertexCount = 0;
    int faceCount = 0;
    std::vector<Primitive> primitives;
    // Per glTF vertex, all primitives one after the other.
    std::vector<std::uint32_t> vertexSource;
    std::vector<float> positions; ///< 3 per vertex (bind pose)
    std::vector<float> normals;   ///< 3 per vertex, unit length
    std::vector<float> uvs;       ///< 2 per vertex
    /// 4 per vertex: index into the skin's joints (rig order; rig.jointCount() is the extra
    /// "unskinned" joint) and the weights, summing to 1. Empty when the mesh is not skinned.
    std::vector<std::uint16_t> joints;
    std::vector<float> weights;
    /// True when some vertex uses the extra joint (a vertex without weights in a skinned mesh).
    bool usesUnskinnedJoint = false;
    /// Per glTF triangle (primitives one after the other): the document face it is.
    std::vector<std::uint32_t> faceOfTriangle;
    std::vector<NormalFix> normalFixes;
    std::vector<LooseVertex> looseVertices;
    /// False when JOINTS_0/WEIGHTS_0 would not give back every vertex's SkinInfluences bit for
    /// bit; the writer then keeps the exact weights in the project data.
    bool weightsExact = true;
    /// Vertices whose weights had to be changed to make a valid glTF skin (renormalised, or a
    /// joint that does not exist dropped).
    int weightsRepaired = 0;

    int vertexCount() const { return static_cast<int>(vertexSource.size()); }
};

/// Splits `mesh` for glTF. `skinned` asks for JOINTS_0/WEIGHTS_0 against `rig`'s joints.
GltfMeshLayout buildGltfMeshLayout(const Mesh &mesh, const Rig &rig, bool skinned);

/// The SkinInfluences a reader gets back from one vertex's JOINTS_0/WEIGHTS_0 (slot order kept,
/// slots of weight 0 empty, the extra joint = no joint). `jointIds` maps skin joint indices.
SkinInfluences decodeGltfInfluences(const std::uint16_t joints[4], const float weights[4],
                                    const std::vector<JointId> &jointIds);

} // namespace marionette
