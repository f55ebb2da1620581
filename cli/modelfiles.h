#pragma once

#include "model/io/fileformat.h"
#include "model/io/ioerror.h"

#include "kinematics/skeleton.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace marionette {
struct DocumentContent;
}

/// Model files (MS3D projects and meshes) for the subcommands that read or write them: reading
/// and writing through the FormatRegistry by extension, with the registry's warnings and errors
/// printed in marionette-cli's one-line style.
namespace modelfiles {

/// "marionette-cli: warning: FILE: TEXT" on stderr, one line per warning.
void printWarnings(const QString &file, const QStringList &warnings);
/// "marionette-cli: note: FILE: TEXT" on stderr, one line per note (normal import steps: polygons
/// split, names made MS3D-safe, a missing material library).
void printNotes(const QString &file, const QStringList &notes);
/// An I/O error as one line naming `path` ("marionette-cli: PATH: SECTION at byte N: REASON").
void printIoError(const QString &path, const marionette::IoError &error);
/// The error's message without the file name (for callers that prefix it themselves).
QString problemOf(const marionette::IoError &error);

/// True when `path` has the extension of a format Marionette can read (ms3d, obj, ply, ...).
bool isModelFile(const QString &path);
/// True when `path` names a format that can be written and holds a whole project (MS3D).
bool isProjectFile(const QString &path);
/// The extensions of the formats with `capability`, as "ms3d, obj, off, ply, stl, om".
QString extensionList(marionette::FileFormat::Capability capability);

/// Reads any supported file; prints its warnings and notes. On failure prints the error (naming
/// `path`) and returns false; `*content` is then untouched.
bool read(const QString &path, marionette::DocumentContent *content);
/// Writes any supported file by extension; prints its warnings. On failure prints the error
/// (naming `path`) and returns false.
bool write(const QString &path, const marionette::DocumentContent &content,
           const marionette::WriteOptions &options = {});
/// Checks, before any work, that `path` has an extension Marionette can write; otherwise
/// prints "PATH: cannot write files of type '.x' (supported: …)" and returns false.
bool checkWritable(const QString &path);

/// When `path` is a mesh format (not a project), warns on stderr about what of `content` it
/// cannot hold: the rig, skin weights, animation keys, reference images. Nothing otherwise.
void warnAboutMeshOnlyOutput(const QString &path, const marionette::DocumentContent &content);

/// The rig of a model file (an .ms3d, with the Marionette block's joint types and limits when
/// present) as a kinematic Skeleton whose joint names are the rig's and whose source order is
/// the file's joint order. Warnings are printed; on failure nullopt and `error` (not naming the
/// file: callers prefix it). `unitsPerMetre`, when given, receives the model's declared units.
std::optional<marionette::Skeleton> readSkeleton(const QString &path, QString *error,
                                                 double *unitsPerMetre = nullptr);

/// The skeleton a command names: the rig of a model file (readSkeleton()) or a SKEL.json
/// (metres). On failure prints "marionette-cli: PATH: PROBLEM" and returns nullopt.
std::optional<marionette::Skeleton> loadSkeleton(const QString &path,
                                                 double *unitsPerMetre = nullptr);

} // namespace modelfiles
