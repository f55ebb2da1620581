#pragma once

#include "openmeshpolygonsoup.h"

#include <QString>
#include <QStringList>

#include <atomic>
#include <functional>

namespace marionette {

/// Wavefront OBJ text → OpenMeshPolygonSoup, Marionette's own parser (OpenMesh's OBJ reader
/// asserted on damaged face lines and skipped unreadable vertices; see docs/mesh-import.md for
/// the measurements behind the choice). Reads `v` (x y z; extra numbers such as w or vertex
/// colours are ignored), `vt`, `vn`, `f` with any of v, v/t, v//n, v/t/n and negative
/// (relative) indices, `g` and `o` (the face group), `usemtl` (its material) and `mtllib`
/// (material libraries, reported for the caller to read); other statements (`s`, `l`, `p`,
/// free-form geometry, ...) are skipped. Every number and index is checked: an error names the
/// line. Faces with repeated corners keep the first occurrence of each; faces left with fewer
/// than three distinct corners are skipped and counted.
class ObjParser
{
public:
    struct Report
    {
        qint64 degenerateFaces = 0;
        qint64 repairedFaces = 0;
        /// `mtllib` names in file order (as written: relative to the OBJ's folder).
        QStringList materialLibraries;
    };

    /// Parses `size` bytes at `data` into `*soup` (which must be empty). `progress` (may be
    /// empty) gets 0..100; `cancel` is polled. False with a translated `*reason` and, when
    /// known, the byte `*offset` of the problem.
    static bool parse(const char *data, qint64 size, OpenMeshPolygonSoup *soup, Report *report,
                      const std::atomic<bool> *cancel, const std::function<void(int)> &progress,
                      QString *reason, qint64 *offset);
};

} // namespace marionette
