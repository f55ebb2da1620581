#pragma once

#include <QString>

#include <cstdint>
#include <vector>

namespace marionette {

/// A named group of triangles (an MS3D "group", an OBJ part): which faces belong to it is the
/// face property meshprops::faceGroup; `triangleOrder` keeps the order a file listed them in, so
/// a reload writes the same list (writers fall back to face order when it no longer matches).
struct MeshGroup
{
    QString name;
    std::uint8_t flags = 0;
    /// Index into the document's materials, -1 for none.
    int materialIndex = -1;
    QString comment;
    std::vector<int> triangleOrder;

    friend bool operator==(const MeshGroup &, const MeshGroup &) = default;
};

} // namespace marionette
