#pragma once

#include <QString>
#include <QStringView>

namespace marionette::hanim {

/// True when `name` is one of the 146 H-Anim 2.0 joint names (LOA 4 = full skeleton).
bool isJointName(QStringView name);
/// H-Anim 2.0 name for an H-Anim 1.1 name or X3D alias ("l_ankle" -> "l_talocrural",
/// "HumanoidRoot" -> "humanoid_root"); a 2.0 name maps to itself; empty when unknown.
/// Exact, case-sensitive match (H-Anim names are case-sensitive).
QString jointNameForAlias(QStringView alias);
/// H-Anim level of articulation (0..4) at which a 2.0 joint name first appears, -1 if unknown.
int jointLoa(QStringView name);

/// True for names of the humanoid's left side ("l_" prefix, H-Anim 1.1 and 2.0).
bool isLeftSide(QStringView name);
/// True for names of the humanoid's right side ("r_" prefix).
bool isRightSide(QStringView name);
/// The name of the same joint on the other side ("l_hip" <-> "r_hip"); names of the midline
/// (no side prefix) are returned unchanged.
QString mirrorName(QStringView name);

} // namespace marionette::hanim
