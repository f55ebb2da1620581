#pragma once

#include "mesheditresult.h"

#include <span>

namespace marionette {

struct DocumentContent;

struct WeldOptions
{
    /// Triangles with two or more corners among the welded vertices collapse; false refuses
    /// the weld (saying how many), true removes them.
    bool removeCollapsedTriangles = false;
};

/// MilkShape's Weld Together: the selected vertices (mesh indices, at least two distinct)
/// become one, at their mean position, with their mean skin weights (whole percents), keeping
/// the lowest index. The triangles that used any of them now share it; their normals come from
/// the smoothing groups. The result selects the welded vertex.
MeshEditResult weldVertices(const DocumentContent &content, std::span<const int> vertices,
                            const WeldOptions &options = {});

/// MilkShape's Unweld: every triangle using a selected vertex gets its own copy of it (same
/// position, weights, corner normals and UVs), so the triangles come apart there. The result
/// selects all the copies. Changes nothing for a vertex used by at most one triangle.
MeshEditResult unweldVertices(const DocumentContent &content, std::span<const int> vertices);

} // namespace marionette
