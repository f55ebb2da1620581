#pragma once

#include "model/mesh.h"
#include "model/rig.h"

#include <Eigen/Core>
#include <QString>
#include <QStringList>

namespace marionette {

struct HanimTemplate;

/// Options of "Place at origin (H-Anim)".
struct PlaceAtOriginOptions
{
    /// Scale the mesh uniformly so that its height becomes targetHeightMetres.
    bool scaleToMetres = false;
    /// Height to scale to (metres); <= 0 means the template's height.
    double targetHeightMetres = 0.0;
    /// Move each joint centre into the mesh where its limb is; false: only scale the template to
    /// the mesh's height.
    bool fitJoints = true;
};

/// What placeAtOrigin() found. Pure data: commands apply it (transform the mesh, set the rig).
struct PlaceAtOriginResult
{
    bool ok = false;
    /// Why it failed (translated), when !ok.
    QString error;
    /// Takes mesh coordinates into the H-Anim frame: p' = transform · p (rotation so +Y is up and
    /// the figure faces +Z, uniform scale, translation putting the soles on y = 0 and the point
    /// between the feet at x = z = 0).
    Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();
    /// The uniform scale inside `transform` (1 unless scaleToMetres).
    double scale = 1.0;
    /// Height of the placed mesh (frame units).
    double height = 0.0;
    /// Where the mesh's up (+Y) and front (+Z) directions were found, in mesh coordinates.
    Eigen::Vector3d meshUp = Eigen::Vector3d::UnitY();
    Eigen::Vector3d meshFront = Eigen::Vector3d::UnitZ();
    /// True when the front came from the feet (toes ahead of the ankles), false when no
    /// anatomical cue was clear and the model's own orientation was kept.
    bool frontFromFeet = false;
    /// Arm angle found on each side (degrees from hanging down towards horizontal; 0 = I-pose,
    /// 90 = T-pose), left then right.
    double armAngleDegrees[2] = {0.0, 0.0};
    /// The fitted rig in the H-Anim frame (joint ids, names and limits of the input rig).
    Rig rig;
    /// Human-readable notes on what was detected and decided (translated).
    QStringList notes;
};

/// Puts `mesh` in the H-Anim frame and fits `hanimTemplate` to it (see docs/hanim.md for the
/// method and its limits). Pure: reads its inputs, returns the result.
PlaceAtOriginResult placeAtOrigin(const Mesh &mesh, const HanimTemplate &hanimTemplate,
                                  const PlaceAtOriginOptions &options = {});

/// Same with any rig given in the H-Anim frame for a figure `rigHeight` tall (joints are
/// recognised by their H-Anim names; joints without one are only kept inside the mesh).
PlaceAtOriginResult placeAtOrigin(const Mesh &mesh, const Rig &rig, double rigHeight,
                                  const PlaceAtOriginOptions &options = {});

} // namespace marionette
