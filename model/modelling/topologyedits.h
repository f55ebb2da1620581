#pragma once

#include "mesheditresult.h"

#include <span>

namespace marionette {

struct DocumentContent;

/// How Subdivide splits a face.
enum class SubdivideMode {
    Midpoints, ///< in four, at its edge midpoints (MilkShape's Subdivide 4)
    Centre,    ///< in three, at its centre (Subdivide 3)
};

/// MilkShape's Turn Edge: the edge the two faces (mesh face indices) share becomes the other
/// diagonal of the quad they make (OpenMesh's flip). Corner UVs go with their vertices; normals
/// around the four corners come from the smoothing groups. The result selects both faces.
/// Refused when the faces do not share an edge (or only through corner copies, a non-manifold
/// spot), when the other diagonal is already an edge, or when a new triangle would collapse.
MeshEditResult turnEdge(const DocumentContent &content, int faceA, int faceB);

/// Subdivides the selected faces with OpenMesh's split operations: Midpoints splits every edge
/// of the selection at its midpoint (a neighbouring face across such an edge is split in two or
/// three, so no crack opens) and flips the inner edges so each selected face becomes four;
/// Centre splits each selected face in three at its centroid. New vertices get the mean
/// weights of the edge's (or face's) corners; corner UVs and normals are interpolated, so the
/// surface and its shading do not change. The result selects the faces made from the
/// selection and the new vertices.
MeshEditResult subdivideFaces(const DocumentContent &content, std::span<const int> faces,
                              SubdivideMode mode = SubdivideMode::Midpoints);

} // namespace marionette
