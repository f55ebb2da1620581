#pragma once

#include "fileformat.h"

namespace marionette {

/// The read half of OpenMeshFormat: file checks (OpenMeshPrecheck), the OpenMesh::IO read into
/// an OpenMeshPolygonSoup (OpenMeshSoupImporter, or OpenMeshOmImporter for .om), the count checks
/// OpenMesh does not do, then OpenMeshSoupBuilder. `format` is the OpenMeshFormat id.
class OpenMeshReader
{
public:
    static bool read(const QString &path, const QString &format, DocumentContent *out,
                     IoError *error, QStringList *warnings, const ReadOptions &options);
};

} // namespace marionette
