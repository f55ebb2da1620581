#pragma once

#include <QString>

namespace marionette {

/// Thrown by Marionette's OpenMesh importers to stop an OpenMesh reader mid-file (an invalid
/// index, more elements than the file can hold, cancellation). OpenMesh readers have no way to
/// abort or to say why they failed, and some loop by header counts regardless of the data left;
/// the exception unwinds them (they only hold RAII streams and vectors) and never leaves
/// OpenMeshFormat::read().
struct OpenMeshImportAbort
{
    QString reason;
    /// Byte offset in the file when known (-1 otherwise).
    qint64 offset = -1;
};

} // namespace marionette
