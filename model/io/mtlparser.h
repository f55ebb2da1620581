#pragma once

#include "model/material.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace marionette {

/// Wavefront material library (.mtl) text → materials, as MS3D describes them: `newmtl` names
/// one; Ka, Kd, Ks and Ke give the ambient, diffuse, specular and emissive colours, `d` (or
/// `Tr` = 1 − d) the opacity, `Ns` (0..1000) the shininess (scaled to MS3D's 0..128), `map_Kd`
/// the texture and `map_d` the alpha map (paths as written). A material library only colours
/// the mesh, so nothing in it fails a read: a statement that cannot be read is skipped and
/// described in `*notes` ("FILE line N: ...").
class MtlParser
{
public:
    static std::vector<Material> parse(const char *data, qint64 size, const QString &fileName,
                                       QStringList *notes);
};

} // namespace marionette
