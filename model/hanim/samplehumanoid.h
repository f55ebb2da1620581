#pragma once

#include "model/documentcontent.h"

namespace marionette {

/// The built-in sample humanoid: a wooden artist's mannequin generated around the H-Anim LOA 1
/// default joint centres (one closed, outward-wound shell per body part: head, neck, chest,
/// abdomen, pelvis, thighs, calves, feet, upper arms, forearms, hands and ball joints), with the
/// LOA 1 rig, skin weights (each part on its segment's joint, blended across the joints, at most
/// 4 influences, normalised), one group "mannequin" and one material. Already in the H-Anim frame
/// (metres, feet on y = 0, faces +Z). Deterministic: every call returns the same content.
/// Returns an empty content if the LOA 1 template resource cannot be read (a broken build).
DocumentContent makeSampleHumanoid();

/// Variations of the mannequin for tests and benchmarks.
struct SampleHumanoidOptions
{
    /// Build an exactly mirror-symmetric figure across x = 0: the right side's joint centres
    /// and sites mirror the left's, midline joints sit on x = 0, and the right limbs are the left
    /// ones mirrored vertex for vertex and triangle for triangle (the midline parts are
    /// triangulated symmetrically), weights mirrored onto the r_ joints. H-Anim's default centres
    /// are not symmetric, so the default figure is not.
    bool symmetric = false;
    /// Arms raised sideways in the frontal plane by this angle (degrees) about the shoulders,
    /// from the template's hanging pose: about 45 is an A-pose, 90 a T-pose. The rig follows.
    double armDegrees = 0.0;
    /// Tessellation multiplier (1: the default ≈ 10k vertices; the count grows with its square).
    double detail = 1.0;
};

/// The mannequin with `options` (the defaults give exactly makeSampleHumanoid()).
DocumentContent makeSampleHumanoid(const SampleHumanoidOptions &options);

} // namespace marionette
