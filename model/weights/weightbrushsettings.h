#pragma once

#include "model/jointid.h"

#include <QSet>
#include <QString>

namespace marionette {

/// How a dab's strength fades from its centre (distance 0) to its rim (distance = radius), as
/// Blender's brush curve presets, with p = 1 - distance / radius (0 outside the brush):
/// smooth 3p² - 2p³, sphere √(2p - p²), linear p, sharp p², constant 1.
enum class BrushFalloff { Smooth, Sphere, Linear, Sharp, Constant };

/// What a dab does to the painted joint's weight w, with target weight t and strength a (the
/// dab's strength times its falloff), as Blender's weight-paint blend modes:
/// mix w + (t - w)·a; add w + t·a; subtract w - t·a; lighten: mix where w < t; darken: mix where
/// w > t; blur: mix towards the average weight of the faces around the vertex. Clamped to 0..1.
enum class BrushMode { Mix, Add, Subtract, Lighten, Darken, Blur };

/// Settings of the weight brush (Blender's weight-paint semantics). The editor keeps one of these
/// per session; a stroke takes a copy at its start (WeightBrushStroke::begin()).
struct WeightBrushSettings
{
    /// Radius in model units. The UI keeps its radius in screen pixels and converts it at the
    /// first hit of each stroke (brushWorldRadius() in brushmath.h).
    double radius = 0.05;
    /// Strength of one dab at the brush centre, 0..1.
    double strength = 0.5;
    /// The weight the brush paints towards (mix, lighten, darken) or adds/subtracts, 0..1.
    double weight = 1.0;
    /// Distance between dabs along a stroke, as a fraction of the radius (Blender's spacing is a
    /// percentage of the diameter: its default 10 % is 0.2 here).
    double spacing = 0.2;
    BrushFalloff falloff = BrushFalloff::Smooth;
    BrushMode mode = BrushMode::Mix;
    /// Only vertices whose (posed) normal faces the viewer are painted.
    bool frontFacesOnly = false;
    /// Off (Blender's default): one coat per stroke. A vertex is painted from its weight at the
    /// stroke start with the strongest dab strength it has met in this stroke, and only moves
    /// further in the painting direction, so overlapping dabs never add up past one coat.
    /// On: every dab paints again on top of the current weight (airbrush).
    bool accumulate = false;
    /// On: the painted joint gets exactly the painted weight and the other unlocked joints of the
    /// vertex share the rest in their proportions. Off: the painted weight is a raw value and all
    /// unlocked weights of the vertex are renormalised together (the painted joint "resists", as
    /// Blender's unnormalised weights do once the armature normalises them). Either way the
    /// weights of a vertex sum to 1.
    bool autoNormalize = true;
    /// Joints whose weights the brush never changes (and never drops). Painting a locked joint is
    /// refused.
    QSet<JointId> lockedJoints;
    /// Paint the mirror image too: vertices are paired across x = 0 (MirrorVertexMap) and the
    /// l_/r_ partner joint is painted there (the same joint when it has no side).
    bool xMirror = false;
    /// Ctrl held: mix paints 1 - weight, add and subtract swap, lighten and darken swap (blur is
    /// unchanged), as in Blender.
    bool invert = false;

    /// Why these settings cannot paint (translated), or an empty string: radius, strength,
    /// weight and spacing must be finite and in range.
    QString validate() const;
    /// Spacing between dabs in model units (spacing × radius).
    double dabDistance() const { return spacing * radius; }
};

} // namespace marionette
