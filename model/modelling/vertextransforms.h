#pragma once

#include "mesheditresult.h"

#include "model/referenceimage.h"

#include <Eigen/Core>

#include <array>
#include <span>

namespace marionette {

struct DocumentContent;

/// A coordinate axis of the model.
enum class Axis { X, Y, Z };

/// What rotations, scales, mirrors and flattens turn about.
enum class TransformPivot {
    SelectionCentre, ///< the centre of the selected vertices' bounding box
    Origin,          ///< (0, 0, 0)
    Point,           ///< TransformOptions::point (the 3D cursor, say)
};

/// How a transform is anchored and snapped.
struct TransformOptions
{
    TransformPivot pivot = TransformPivot::SelectionCentre;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    /// > 0: the transformed vertices end on the grid (multiples of gridStep) along the axes
    /// marked in snapAxes (an orthographic view passes its two screen axes).
    double gridStep = 0.0;
    std::array<bool, 3> snapAxes{true, true, true};
};

/// The pivot `options` give for `vertices` (mesh vertex indices, duplicates allowed).
Eigen::Vector3d transformPivot(const DocumentContent &content, std::span<const int> vertices,
                               const TransformOptions &options);

/// Transforms the selected vertices: p' = c + L (p − c) + t, c the pivot, then snapped to the
/// grid. Skin weights, UVs and flags stay with their vertices. Corner normals follow: turned
/// with the triangles when L is a rotation or uniform scale and all three corners move, else
/// recomputed from the smoothing groups around every vertex whose triangles changed shape.
/// When det L < 0 (a mirror) the triangles whose corners all move are rewound so they still
/// face outwards (a topology edit); otherwise the result is a GeometryPatch. `vertices` are mesh
/// vertex indices (corner copies stand for their source vertex). Refused for an empty
/// selection, a non-finite transform or grid, or a triangle it would collapse.
MeshEditResult transformVertices(const DocumentContent &content, std::span<const int> vertices,
                                 const Eigen::Matrix3d &linear, const Eigen::Vector3d &translation,
                                 const TransformOptions &options, const QString &text);

/// Moves the selection by `delta` (model units); MilkShape's Move with X/Y/Z fields.
MeshEditResult moveVertices(const DocumentContent &content, std::span<const int> vertices,
                            const Eigen::Vector3d &delta, const TransformOptions &options = {});
/// Rotates by `radians` about the pivot: R = Rz·Ry·Rx (the project's angle order).
MeshEditResult rotateVertices(const DocumentContent &content, std::span<const int> vertices,
                              const Eigen::Vector3d &radians, const TransformOptions &options = {});
/// Scales by `factors` per axis about the pivot (negative factors mirror).
MeshEditResult scaleVertices(const DocumentContent &content, std::span<const int> vertices,
                             const Eigen::Vector3d &factors, const TransformOptions &options = {});
/// Mirrors across the plane through the pivot perpendicular to `axis`.
MeshEditResult mirrorVertices(const DocumentContent &content, std::span<const int> vertices,
                              Axis axis, const TransformOptions &options = {});
/// Flattens onto the plane through the pivot perpendicular to `axis`.
MeshEditResult flattenVertices(const DocumentContent &content, std::span<const int> vertices,
                               Axis axis, const TransformOptions &options = {});
/// Puts the selection in the plane of a sketch view at `depth` along the view's depth axis
/// (front: z = depth, side: x = depth, top: y = depth).
MeshEditResult alignToSketchPlane(const DocumentContent &content, std::span<const int> vertices,
                                  ReferenceView view, double depth);
/// MilkShape's Snap Together: every selected vertex to their mean position, without welding.
MeshEditResult snapTogether(const DocumentContent &content, std::span<const int> vertices);

/// The depth axis of a sketch view (front: Z, side: X, top: Y).
Axis depthAxis(ReferenceView view);

} // namespace marionette
