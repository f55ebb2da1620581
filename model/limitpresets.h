#pragma once

#include "jointid.h"

#include "kinematics/doflimits.h"

#include <QString>
#include <QStringList>

#include <span>
#include <utility>
#include <vector>

namespace marionette {

class Rig;
struct DocumentContent;

/// Where a limits preset comes from.
enum class LimitPreset {
    /// The seed paper's DOF table (section 4.5) as split in resources/hanim/paper14.json (see
    /// docs/hanim.md): shoulders, elbows, hips, knees, plus the LOA 1 limits of the other joints.
    Paper,
    /// H-Anim range-of-motion defaults (../shared/data/hanim/rom_defaults.json, with sources)
    /// as the LOA templates resources/hanim/loa*.json carry them.
    HanimRom,
};

/// Limits for some joints, ready for SetDofLimitsCommand (one undo step).
struct LimitsEdit
{
    std::vector<std::pair<JointId, DofLimits>> limits;
    /// Translated notes: joints the preset has but could not apply (joint type mismatch).
    QStringList notes;
};

/// The preset's limits for every joint of `rig` the preset knows, matched by H-Anim name (else
/// by joint name), converted to the joint's type: a template hinge about a coordinate axis
/// becomes that axis of a box with the other two locked at [0, 0] for a ball joint, a template
/// box gives a hinge about a coordinate axis that axis's range, and an axis pointing the other
/// way negates and swaps the range. Limits are relative to each joint's rest frame (the
/// templates' rest rotations are zero, so their ranges are about the humanoid axes). For
/// HanimRom, `templateId` picks the LOA ("loa1", "loa2", "loa3": the trunk and neck totals are
/// shared differently at each LOA); empty = defaultRomTemplate() of a rig alone (loa3's names
/// cover the others). False and a translated message when the template cannot be loaded.
bool presetLimits(const Rig &rig, LimitPreset preset, const QString &templateId, LimitsEdit *out,
                  QString *error = nullptr);
/// The LOA template whose limits suit `content`: its own template when it is a LOA, else the
/// smallest LOA that has every H-Anim name of the rig, else "loa3".
QString defaultRomTemplate(const DocumentContent &content);

/// For each joint in `joints` that has an l_/r_ partner (mirrorPartner()) of the same type, the
/// partner gets the joint's limits mirrored across x = 0 (mirroredAcrossX(); docs in
/// kinematics/doflimits.h). A hinge's range is expressed about the partner's own axis (negated
/// when that axis is the mirror image turned around). Joints without a partner are skipped; a
/// partner of another type, or a hinge whose axis is no mirror image, gets a note instead.
LimitsEdit mirroredLimitsToPartners(const Rig &rig, std::span<const JointId> joints);

} // namespace marionette
