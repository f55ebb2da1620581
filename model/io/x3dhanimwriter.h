#pragma once

#include <QByteArray>
#include <QStringList>

namespace marionette {

struct DocumentContent;

/// X3D 4.0 (XML encoding) H-Anim export: an HAnimHumanoid (skeletalConfiguration "BASIC", the
/// template's LOA) whose HAnimJoints carry H-Anim names, centres (rest pivots, absolute) and the
/// DOF limits as llimit/ulimit (radians, about the joint's rest axes, limitOrientation when those
/// are not the humanoid's); an HAnimSegment per joint (H-Anim segment names where the template
/// knows them) with the template's HAnimSites; the mesh as the humanoid's skin (one Shape with
/// an IndexedFaceSet per group over the shared skinCoord) and each joint's
/// skinCoordIndex/skinCoordWeight (each skinned vertex's weights sum to 1). `posed` writes the
/// joints' current pose as their rotations. docs/interchange.md describes the choices.
QByteArray writeX3dHanim(const DocumentContent &content, bool posed, QStringList *warnings);

} // namespace marionette
