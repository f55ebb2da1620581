#pragma once

#include "jointid.h"

#include <QFlags>
#include <QMetaType>

#include <vector>

namespace marionette {

/// What a Document change touched; views use it to update only what they must.
struct ChangeEvent
{
    enum Part : unsigned {
        MeshGeometry = 1u << 0,    ///< vertex positions/normals, or the whole mesh replaced
        MeshTopology = 1u << 1,    ///< faces/vertices added or removed (implies geometry)
        Weights = 1u << 2,         ///< skin weights (of `vertices`, or all when empty)
        RigStructure = 1u << 3,    ///< joints added, removed, reparented or renamed
        JointData = 1u << 4,       ///< rest transform, type, limits, colour, names of `joints`
        Pose = 1u << 5,            ///< preview pose angles of `joints`
        ReferenceImages = 1u << 6, ///< reference sketches added, removed or changed
        Materials = 1u << 7,       ///< materials or groups
        Metadata = 1u << 8,        ///< template name, frame, units, MS3D model info, animation
        Everything = 0xffffu,      ///< a new or loaded document
    };
    Q_DECLARE_FLAGS(Parts, Part)

    Parts parts;
    /// Joints concerned (JointData, Pose); empty means "possibly all".
    std::vector<JointId> joints;
    /// Vertices concerned (Weights); empty means "possibly all".
    std::vector<int> vertices;

    bool touches(Part part) const { return parts.testFlag(part); }
};

Q_DECLARE_OPERATORS_FOR_FLAGS(ChangeEvent::Parts)

} // namespace marionette

Q_DECLARE_METATYPE(marionette::ChangeEvent)
