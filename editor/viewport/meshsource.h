#pragma once

#include "meshentity.h"

#include "model/deformedmesh.h"

#include <vector>

namespace marionette {

struct DocumentContent;
class Rig;

/// Where the viewport's mesh comes from: the document's DeformedMesh (skinned in the preview
/// pose), or the rest mesh when the rig cannot skin it (no rig, an invalid rig).
class MeshSource
{
public:
    /// Re-reads mesh, weights and rig.
    void rebuild(const DocumentContent &content);
    /// Re-poses after a pose change (same structure as at rebuild()).
    void update(const Rig &rig);
    /// The current arrays (valid until the next rebuild()/update()).
    MeshArrays arrays() const;
    bool isSkinned() const { return m_skinned; }

private:
    void readRestMesh(const DocumentContent &content);

    DeformedMesh m_deformed;
    bool m_skinned = false;
    std::vector<float> m_positions, m_normals, m_cornerNormals;
    std::vector<std::uint32_t> m_triangles;
};

} // namespace marionette
