#pragma once

// The rules every weight edit shares (brush, weight tools, vertex groups), on one vertex's
// SkinInfluences:
// - locked joints keep their weights bit for bit and are never dropped;
// - at most four influences: when a joint would be a fifth, the smallest unlocked influence goes
//   (ties: the one that sorts last, see MirrorRole);
// - the weights of a vertex sum to 1 (within float rounding), or the vertex is empty;
// - results are in SkinInfluences' canonical order (weight descending, then joint id).
// Each function returns false, leaving the influences untouched, when the locks make the edit
// impossible (say the locked joints already hold the whole vertex).
//
// `role` (mirrorrole.h): how ties between equal weights are broken, so that a mirror-symmetric
// input gives a mirror-symmetric result (MirrorVertexMap::roleOf()); MirrorRole::None without a
// mirror.

#include "jointtable.h"
#include "mirrorrole.h"

#include "model/skininfluences.h"

#include <span>
#include <utility>

namespace marionette {

/// A weight an edit sets exactly on one joint of a vertex.
struct PinnedWeight
{
    JointId joint;
    float weight = 0.0f;
};

/// Sets each pinned joint (none of them locked) to its weight (clamped to 0..1; 0 removes it).
/// `autoNormalize`: the pinned joints keep their weights (scaled down together only when they and
/// the locked joints would exceed 1, scaled up when no other unlocked joint can take the rest)
/// and the other unlocked joints share the rest in proportion. Otherwise the pinned weights are
/// raw values and every unlocked weight is rescaled to fill what the locked joints leave (a
/// vertex whose unlocked weights all become 0 with nothing locked becomes empty).
bool setJointWeights(SkinInfluences &influences, std::span<const PinnedWeight> pinned,
                     const JointTable &joints, bool autoNormalize,
                     MirrorRole role = MirrorRole::None);

/// Rescales the unlocked weights to fill what the locked ones leave; drops influences on joints
/// `joints` does not know, and non-finite or non-positive weights.
bool normalizeInfluences(SkinInfluences &influences, const JointTable &joints);

/// Drops the smallest unlocked influences until at most `maxInfluences` (1..4) remain, then
/// renormalises the unlocked ones.
bool limitInfluences(SkinInfluences &influences, int maxInfluences, const JointTable &joints,
                     MirrorRole role = MirrorRole::None);

/// Drops the unlocked influences at or below `threshold` and renormalises. A weighted vertex is
/// never left without weight: when every unlocked influence is at or below the threshold and the
/// locked ones do not fill the vertex, the strongest unlocked influence stays (then alone with
/// the locked ones).
bool cleanInfluences(SkinInfluences &influences, float threshold, const JointTable &joints,
                     MirrorRole role = MirrorRole::None);

/// The locked joints of `original` unchanged plus the strongest of the `unlocked` candidates
/// (joint, raw weight ≥ 0; the same joint twice is summed; locked joints among them are ignored)
/// that fit in the four slots, rescaled to fill what the locked joints leave (nothing, when they
/// hold the whole vertex).
bool composeWithLocks(SkinInfluences &influences,
                      std::span<const std::pair<JointId, float>> unlocked, const JointTable &joints,
                      MirrorRole role = MirrorRole::None);

/// These influences on whole percents summing to 100, as SetWeightsCommand stores them, but with
/// the locked joints keeping their percent (the unlocked ones take the rounding, largest
/// remainder). Equal to SkinInfluences::quantisedToPercent() when nothing is locked, and
/// isQuantisedToPercent() holds for the result.
SkinInfluences quantisedKeepingLocks(const SkinInfluences &influences, const JointTable &joints,
                                     MirrorRole role = MirrorRole::None);

/// Every joint replaced by its l_/r_ partner (centre joints stay): the weights of the mirror
/// image of a vertex.
SkinInfluences mirroredInfluences(const SkinInfluences &influences, const JointTable &joints);

} // namespace marionette
