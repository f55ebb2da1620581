#pragma once

#include "mesheditresult.h"

#include "model/referenceimage.h"

#include <Eigen/Core>

namespace marionette {

struct DocumentContent;

/// Where a primitive goes: centred on `centre`, `size` its extent along X, Y and Z (model
/// units), into group `group` (-1: a new group named after the primitive, "Sphere01").
struct PrimitivePlacement
{
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Vector3d size = Eigen::Vector3d::Ones();
    int group = -1;
};

/// UV sphere: `slices` around the Y axis (3..128), `stacks` from pole to pole (2..128). The
/// paper's agent starts from the default 12 × 6.
struct SphereParameters
{
    int slices = 12;
    int stacks = 6;
};
/// Icosahedron with each triangle split in four `subdivisions` times (0..5), on the sphere.
struct GeoSphereParameters
{
    int subdivisions = 2;
};
/// Box: 8 vertices, 12 triangles, each side flat (its own smoothing group) with UVs over the
/// whole image.
struct BoxParameters
{
};
/// Cylinder along Y: `sides` around (3..128), `stacks` along (1..128), optional flat caps.
struct CylinderParameters
{
    int sides = 12;
    int stacks = 1;
    bool caps = true;
};
/// A square grid of divisions × divisions cells (1..128) in a sketch view's plane, facing it.
struct PlaneParameters
{
    int divisions = 1;
    ReferenceView facing = ReferenceView::Front;
};

/// Why the parameters are out of range (translated, with the range), empty when valid: what a
/// primitive dialog checks before it offers OK.
QString primitiveProblem(const SphereParameters &parameters);
QString primitiveProblem(const GeoSphereParameters &parameters);
QString primitiveProblem(const CylinderParameters &parameters);
QString primitiveProblem(const PlaneParameters &parameters);
/// Why a placement cannot be used (non-finite, a size that is not positive), empty when valid.
/// `plane` checks only the two sizes in the plane of `facing`.
QString placementProblem(const PrimitivePlacement &placement, bool plane = false,
                         ReferenceView facing = ReferenceView::Front);

/// Adds the primitive: new vertices (unskinned) and triangles wound outwards (a plane faces its
/// view), smoothing groups so that curved sides are smooth and flat sides flat, corner normals
/// from them, UVs (sphere and cylinder wrap once around, caps and box sides and planes cover
/// [0, 1]). The result selects the new vertices and triangles. Refused for parameters out of
/// range, a bad placement or group, or a model that would exceed MS3D's limits.
MeshEditResult addSphere(const DocumentContent &content, const SphereParameters &parameters,
                         const PrimitivePlacement &placement);
MeshEditResult addGeoSphere(const DocumentContent &content, const GeoSphereParameters &parameters,
                            const PrimitivePlacement &placement);
MeshEditResult addBox(const DocumentContent &content, const BoxParameters &parameters,
                      const PrimitivePlacement &placement);
MeshEditResult addCylinder(const DocumentContent &content, const CylinderParameters &parameters,
                           const PrimitivePlacement &placement);
MeshEditResult addPlane(const DocumentContent &content, const PlaneParameters &parameters,
                        const PrimitivePlacement &placement);

} // namespace marionette
