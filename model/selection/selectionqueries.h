#pragma once

// What the selection commands of the editor compute: growing and shrinking, linked parts,
// vertices of a joint, conversions between vertex and face selections, and which vertices or
// faces lie in a screen region (box or lasso). Pure functions over the mesh and the positions
// as drawn (posed), returning sorted index lists; DocumentSelection applies them.

#include "model/jointid.h"
#include "model/mesh.h"

#include <Eigen/Core>
#include <QPolygonF>

#include <span>
#include <vector>

namespace marionette {

/// `selected` plus every vertex that shares an edge with one of them (Grow).
std::vector<int> grownVertices(const Mesh &mesh, std::span<const int> selected);
/// `selected` without the vertices on its border (one with an unselected neighbour) (Shrink).
std::vector<int> shrunkVertices(const Mesh &mesh, std::span<const int> selected);
/// Every vertex connected to `seeds` through faces: whole parts (Select Linked). Corner copies
/// of one file vertex count as connected.
std::vector<int> linkedVertices(const Mesh &mesh, std::span<const int> seeds);

/// `selected` plus the faces sharing a vertex with one of them.
std::vector<int> grownFaces(const Mesh &mesh, std::span<const int> selected);
/// `selected` without the faces that share a vertex with an unselected face.
std::vector<int> shrunkFaces(const Mesh &mesh, std::span<const int> selected);
std::vector<int> linkedFaces(const Mesh &mesh, std::span<const int> seeds);

/// The corners of `faces`.
std::vector<int> verticesOfFaces(const Mesh &mesh, std::span<const int> faces);
/// Faces whose three corners are all in `vertices` (what a vertex selection covers).
std::vector<int> facesOfVertices(const Mesh &mesh, std::span<const int> vertices);

/// Source vertices whose weight on `joint` is at least `threshold` (0..1).
std::vector<int> verticesInfluencedBy(const Mesh &mesh, JointId joint, float threshold);

/// A view as a selection gesture sees it: the camera, the view's size, and the visibility
/// options.
struct SelectionView
{
    /// projection · view (model → clip space).
    Eigen::Matrix4d viewProjection = Eigen::Matrix4d::Identity();
    /// The view's size in pixels.
    Eigen::Vector2d size{1.0, 1.0};
    /// Ignore back faces: a vertex counts only when a face around it faces the camera, and a
    /// face only when it faces the camera.
    bool ignoreBackFaces = true;
};

/// Vertices (source vertices) whose drawn position projects into `region` (view pixels, origin
/// top-left; a rectangle is a 4-point polygon). `positions` are the drawn positions (3 floats
/// per vertex), `triangles` the drawn triangles.
std::vector<int> verticesInRegion(const Mesh &mesh, std::span<const float> positions,
                                  std::span<const std::uint32_t> triangles,
                                  const SelectionView &view, const QPolygonF &region);
/// Faces whose centre projects into `region`.
std::vector<int> facesInRegion(std::span<const float> positions,
                               std::span<const std::uint32_t> triangles, const SelectionView &view,
                               const QPolygonF &region);
/// The vertex nearest to `pixel` on screen within `maxPixels`, among those a click can see
/// (front-facing when the view ignores back faces); -1 when none.
int vertexAtPixel(const Mesh &mesh, std::span<const float> positions,
                  std::span<const std::uint32_t> triangles, const SelectionView &view,
                  const Eigen::Vector2d &pixel, double maxPixels);

} // namespace marionette
