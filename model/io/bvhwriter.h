#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace marionette {

struct DocumentContent;

/// BVH motion export: the skeleton hierarchy with its rest offsets, each joint's rotation as
/// "CHANNELS 3 Zrotation Yrotation Xrotation" (BVH applies channels in the order listed, so
/// this is R = Rz·Ry·Rx, the document's convention) plus position channels on the root and on
/// joints with translation keys; the motion is the MS3D keys sampled at the document's fps from
/// t = 0 to the last key (rotation keys slerped, translations interpolated linearly, the first or
/// last key held outside them, as MilkShape plays them). A rig with several roots gets one
/// extra root above them. Without keys: one frame of the rest pose (or the current pose when
/// `posed`). Empty with a message when there is no skeleton.
QByteArray writeBvh(const DocumentContent &content, bool posed, QString *problem,
                    QStringList *warnings);

} // namespace marionette
