#pragma once

#include "mesheditresult.h"

#include "model/referenceimage.h"

#include <Eigen/Core>

#include <span>

namespace marionette {

struct DocumentContent;

/// A triangle corner: face index and corner 0..2 in the order the MS3D file stores them (from
/// the face's halfedge on), which is where its texture coordinate lives.
struct FaceCorner
{
    int face = -1;
    int corner = 0;

    friend bool operator==(const FaceCorner &, const FaceCorner &) = default;
};

/// The corners of the given faces (what the texture-coordinate editor selects with a face).
std::vector<FaceCorner> cornersOfFaces(const DocumentContent &content, std::span<const int> faces);

/// Project from View: the selected faces' corners get texture coordinates from their position
/// seen from a sketch view, the selection fitted to [0, 1] on both axes (u to screen right,
/// t from the top of the image down, as MS3D stores it). Refused for no faces, or a selection
/// that is edge-on in that view (no extent along one of its screen axes).
MeshEditResult projectUvsFromView(const DocumentContent &content, std::span<const int> faces,
                                  ReferenceView view);

/// Moves, scales or rotates the selected corners' texture coordinates: uv' = A·uv + b. Refused
/// for no corners or a transform that is not finite.
MeshEditResult transformUvs(const DocumentContent &content, std::span<const FaceCorner> corners,
                            const Eigen::Matrix2d &linear, const Eigen::Vector2d &translation,
                            const QString &text);
/// By `delta` in texture space (1 = the whole image).
MeshEditResult moveUvs(const DocumentContent &content, std::span<const FaceCorner> corners,
                       const Eigen::Vector2d &delta);
/// By `factors` about the centre of the selected corners' bounding box.
MeshEditResult scaleUvs(const DocumentContent &content, std::span<const FaceCorner> corners,
                        const Eigen::Vector2d &factors);
/// By `radians` (counter-clockwise as seen on the image) about the same centre.
MeshEditResult rotateUvs(const DocumentContent &content, std::span<const FaceCorner> corners,
                         double radians);

} // namespace marionette
