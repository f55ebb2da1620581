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

} // namespace marionette
