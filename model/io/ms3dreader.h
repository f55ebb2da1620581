#pragma once

// MilkShape 3D reader at the raw level: bytes → Ms3dFile, validated so that everything the
// structure holds is safe to use (indices in range, floats finite, no parent cycles).
//
// Policy (see ../shared/docs/ms3d-format.md §8 for the checklist it follows):
// * Header versions 3 and 4; every base section is required, including the joint count.
//   A file may end cleanly after the joints or after any whole 1.8 block; a partial block
//   is "truncated".
// * Every count is checked against the format's limits and against the bytes left BEFORE
//   anything is allocated, so memory stays a small multiple of the file size.
// * Out-of-range indices fail: triangle vertex indices, group triangle indices, groupIndex,
//   materialIndex, boneId / boneIds (-1 = none), and comment indices (the format doc lets
//   readers ignore bad comment entries; we fail instead, as checklist item 3 lists them among
//   the indices to validate, and dropping them would lose data).
// * Every float (positions, normals, UVs, material values, keyframer, rotations, positions,
//   keys and key times, joint colours, model extra) must be finite.
// * Unknown parent names are warnings (the joint is a root); cycles fail (ms3dhierarchy.h).
// * A 1.8 block with an unknown sub-version (or bytes after the model extra block) stops the
//   parsing of extensions: the bytes from there to the end go to Ms3dFile::unparsedTail with
//   a warning. A model comment flag other than 0 or 1 fails.
// * Every failure is an IoError with the file name given by the caller, the section
//   ("header", "vertices", "triangles", "groups", "materials", "keyframer", "joints",
//   "comments", "vertex extra", "joint extra", "model extra"), the byte offset of the field
//   or record at fault, and a translated reason. On failure *out is left untouched.

#include "model/io/ioerror.h"
#include "model/io/ms3dfile.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace marionette {

/// Parses a whole .ms3d file held in memory. Returns false and fills *error (if given) on any
/// problem; *out is only replaced on success. warnings (may be null) receives non-fatal notes
/// (unknown parents, unknown sub-versions), appended on success only.
bool readMs3d(const QByteArray &bytes, const QString &fileNameForMessages, Ms3dFile *out,
              IoError *error, QStringList *warnings);

/// Reads the file at path and parses it with readMs3d (file errors have an empty section).
bool readMs3dFile(const QString &path, Ms3dFile *out, IoError *error, QStringList *warnings);

} // namespace marionette
