#pragma once

// MilkShape 3D writer at the raw level: Ms3dFile → bytes, following the format doc's writer
// checklist (§9).
//
// What it writes:
// * Header version 4 (whatever was read), every base section, the joint count even when 0.
// * referenceCount recomputed from the triangles (saturating at 255).
// * Names as at most 31 bytes + NUL padding, texture paths at most 127 + NUL; longer ones are
//   refused by checkMs3dLimits, never truncated.
// * The 1.8 blocks that are present, in order (a block cannot be present after an absent
//   one): comments sub-version 1 with real counts; vertex extra ALWAYS as sub-version 2
//   (10-byte records, extra = 0), whatever sub-version was read, because the MilkShape viewer,
//   Irrlicht and Blender read sub-version 2 correctly and sub-version 3 breaks the latter two;
//   sub-version 1 weights in 0..255 scale are converted to percents; joint extra 1; model
//   extra 1 with the exact transparencyMode.
// * Ms3dFile::unparsedTail is NOT written (a warning says how many bytes were left out).
//
// Compatible export (Ms3dWriteOptions::compatible), for Assimp: Assimp reads the four comment
// counts as 16-bit values, so any comment makes it refuse the file. The blocks have no IDs,
// so the comment block cannot simply be left out while the vertex extra block follows it:
// compatible export writes the comment block with every count 0 and no model comment (a
// warning says how many comments were left out). With all counts 0 Assimp's misreading
// lands on a zero "sub-version" and it skips the rest, so the weights, joint colours and
// model extras stay in the file for every other reader (tst_ms3dassimp checks both sides).
// Compatible export also warns about what Assimp itself cannot take (no group, more than
// 32767 triangles, joints it would drop).

#include "model/io/ioerror.h"
#include "model/io/ms3dfile.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace marionette {

/// How to write.
struct Ms3dWriteOptions
{
    /// Write an empty comment block (no comments) so that Assimp can load the file.
    bool compatible = false;
};

/// Checks that the structure fits the format and is consistent enough to be written and read
/// back: counts within the limits, indices in range, names ≤ 31 bytes without NUL, texture
/// paths ≤ 127 bytes, comment texts with s32 lengths, finite floats, one vertex extra record
/// per vertex, one colour per joint, no block after an absent one, no parent cycle. On failure
/// *problem says what does not fit (e.g. "70000 vertices: MS3D holds at most 65534").
/// Implemented in ms3dlimits.cpp.
bool checkMs3dLimits(const Ms3dFile &file, QString *problem);

/// Serialises the file. Returns an empty array if checkMs3dLimits fails (its message is then
/// the first entry appended to warnings). warnings (may be null) receives what was left out.
QByteArray writeMs3d(const Ms3dFile &file, const Ms3dWriteOptions &options = {},
                     QStringList *warnings = nullptr);

/// Checks, serialises and saves atomically with QSaveFile: on any failure the previous file at
/// path is left as it was. Errors carry the path and the reason (no section, offset -1).
bool writeMs3dFile(const QString &path, const Ms3dFile &file, const Ms3dWriteOptions &options,
                   IoError *error, QStringList *warnings);

} // namespace marionette
