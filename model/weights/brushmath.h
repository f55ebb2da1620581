#pragma once

// The scalar rules of the weight brush, as pure functions (Blender's weight paint, see
// weightbrushsettings.h): falloff curves, blend modes, the one-coat clamp, the pixel-to-world
// radius conversion and dab spacing along a stroke.

#include "weightbrushsettings.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace marionette {

/// Falloff factor 0..1 at `distance` from the centre of a brush of `radius` (0 at and beyond
/// the radius, 1 at the centre except for constant, which is 1 everywhere inside).
double brushFalloff(BrushFalloff falloff, double distance, double radius);

/// The painted joint's new weight from `weight` (0..1), the brush's `target` weight and the dab
/// strength `alpha` (0..1) under `mode` (inverted when `invert`), clamped to 0..1. Blur is a mix
/// towards `target`, which the caller sets to the neighbourhood average.
float blendWeight(BrushMode mode, float weight, float target, float alpha, bool invert = false);

/// Blender's rule that keeps accumulate-off strokes to one coat: `painted` was computed from the
/// stroke-start weight `start`; the result moves from the current weight `current` only in the
/// direction of the paint (never back towards the start, never past the painted value).
float clampMonotonic(float start, float current, float painted);

/// World radius of a brush of `pixelRadius` screen pixels drawn around `hitPoint` in a view with
/// column-vector view-projection matrix `viewProjection` (OpenGL clip space) and a viewport of
/// `viewportWidth` × `viewportHeight` pixels: the hit point is projected, moved `pixelRadius`
/// pixels sideways on the screen and unprojected at its own depth, as Blender sizes its brush at
/// the first hit of a stroke. nullopt for non-finite or non-positive input, a point behind the
/// camera or a matrix that cannot be inverted.
std::optional<double> brushWorldRadius(double pixelRadius, const Eigen::Matrix4d &viewProjection,
                                       double viewportWidth, double viewportHeight,
                                       const Eigen::Vector3d &hitPoint);

/// Dab centres from `lastDab` (already painted) towards `cursor`, `distance` apart on the
/// straight line between them: none when the cursor is closer than `distance`. The next call
/// starts from the last returned centre, so the leftover distance carries over. Works on hit
/// points (model space) or on pixels (z = 0). At most `maxDabs` centres (a runaway guard).
std::vector<Eigen::Vector3d> spacedDabCentres(const Eigen::Vector3d &lastDab,
                                              const Eigen::Vector3d &cursor, double distance,
                                              int maxDabs = 10000);

} // namespace marionette
