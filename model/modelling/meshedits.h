#pragma once

#include "mesheditresult.h"

#include <Eigen/Core>

#include <span>

namespace marionette {

struct DocumentContent;

/// Which way extruded faces go.
enum class ExtrudeDirection {
    FaceNormals, ///< each vertex along the mean normal of the selected faces around it
    Fixed,       ///< all along ExtrudeOptions::direction (e.g. towards the camera of a view)
};

struct ExtrudeOptions
{
    ExtrudeDirection mode = ExtrudeDirection::FaceNormals;
    /// Used with Fixed; need not be unit length.
    Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
    /// How far (model units); negative goes the other way.
    double distance = 0.1;
};

/// Extrudes the selected faces (mesh face indices): they move by the distance, and along
/// every edge where the selection ends a wall of two triangles joins them to where they were.
/// Vertices on that border, or shared with faces left behind, are copied (with their weights);
/// the others move. Walls take their face's group, smoothing group and corner UVs; normals
/// around everything touched come from the smoothing groups. The result selects the moved
/// faces and their vertices. Refused for no faces, a distance that is zero or not finite, a
/// direction that is zero, faces that point in opposite directions at a shared vertex (with
/// FaceNormals), and walls that would collapse (a direction along an edge).
MeshEditResult extrudeFaces(const DocumentContent &content, std::span<const int> faces,
                            const ExtrudeOptions &options = {});

/// Copies the selected faces with their own copies of their vertices (weights, UVs, normals,
/// groups and smoothing groups kept), moved by `offset`. The result selects the copies.
MeshEditResult duplicateFaces(const DocumentContent &content, std::span<const int> faces,
                              const Eigen::Vector3d &offset = Eigen::Vector3d::Zero());

/// Deletes the selected faces, and the vertices only they used (unless `keepVertices`). The
/// normals of what remains are kept (Smooth All recomputes them).
MeshEditResult deleteFaces(const DocumentContent &content, std::span<const int> faces,
                           bool keepVertices = false);

/// Deletes the selected vertices (mesh indices; a corner copy stands for its source) and every
/// face that uses one of them.
MeshEditResult deleteVertices(const DocumentContent &content, std::span<const int> vertices);

/// Reverses the winding of the selected faces (they face the other way; corner normals turn
/// round with them).
MeshEditResult reverseWinding(const DocumentContent &content, std::span<const int> faces);

/// Puts the selected faces into MS3D smoothing group `group` (1..32; 0 = flat) and recomputes
/// the corner normals around them.
MeshEditResult setSmoothingGroup(const DocumentContent &content, std::span<const int> faces,
                                 int group);

/// MilkShape's Smooth All: every corner normal recomputed from the smoothing groups (only
/// those around the given faces when `faces` is not empty). Normals only: a GeometryPatch.
MeshEditResult smoothAll(const DocumentContent &content, std::span<const int> faces = {});

} // namespace marionette
