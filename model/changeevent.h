#pragma once

#include "jointid.h"

#include <QFlags>
#include <QMetaType>

#include <vector>

namespace marionette {

/// What one document transaction (one user action, one undo or redo, one preview step) touched.
/// Document::changed() carries one per transaction; listeners refresh only the parts they show
/// (a rename repaints one outliner row and never rebuilds the mesh; a weight change recolours).
struct ChangeEvent
{
    enum Part : unsigned {
        JointNames = 1u << 0,       ///< name, H-Anim name or comment of `joints`
        Hierarchy = 1u << 1,        ///< joints added, removed, reparented or reordered
        RestTransforms = 1u << 2,   ///< rest offset/rotation of `joints` (the bind pose)
        JointProperties = 1u << 3,  ///< joint type, hinge axis, colour, MS3D flags of `joints`
        Limits = 1u << 4,           ///< DOF limits of `joints`
        Pose = 1u << 5,             ///< preview pose angles of `joints`
        Weights = 1u << 6,          ///< skin weights of `vertices` (all when empty)
        MeshGeometry = 1u << 7,     ///< vertex positions/normals (of `vertices`, all when empty)
        MeshTopology = 1u << 8,     ///< vertices or faces added or removed, the mesh replaced
        Selection = 1u << 9,        ///< vertex or face selection (MS3D selected flags)
        Materials = 1u << 10,       ///< materials, mesh groups and their assignment to faces
        ReferenceImages = 1u << 11, ///< reference sketches added, removed or changed
        Animation = 1u << 12,       ///< keyframes, frame count, fps, current frame
        Metadata = 1u << 13,        ///< template name, H-Anim frame, units, MS3D model info
        Everything = 0xffffu,       ///< a new or loaded document
    };
    Q_DECLARE_FLAGS(Parts, Part)

    /// Parts that change the skinned mesh's bind data (what DeformedMesh::rebuild() reads).
    static constexpr unsigned kRebindParts =
        Hierarchy | RestTransforms | JointProperties | MeshGeometry | MeshTopology;
    /// Parts that change anything about a joint (what joint panels listen to).
    static constexpr unsigned kJointParts =
        JointNames | Hierarchy | RestTransforms | JointProperties | Limits | Pose;

    Parts parts;
    /// Joints concerned (the per-joint parts); empty means "possibly all".
    std::vector<JointId> joints;
    /// Vertices concerned (Weights, MeshGeometry); empty means "possibly all".
    std::vector<int> vertices;

    bool touches(Part part) const { return parts.testFlag(part); }
    /// True when any of `mask`'s parts is touched.
    bool touchesAny(unsigned mask) const { return (unsigned(parts) & mask) != 0; }
    bool isEverything() const { return parts == Parts(Everything); }
};

Q_DECLARE_OPERATORS_FOR_FLAGS(ChangeEvent::Parts)

} // namespace marionette

Q_DECLARE_METATYPE(marionette::ChangeEvent)
