#pragma once

#include <QString>

namespace marionette {

/// What a look at a whole file told before OpenMesh reads it.
struct OpenMeshFileInfo
{
    /// Vertices and faces the file declares (OFF, PLY, OM, binary STL) or lists (ASCII STL
    /// facets).
    qint64 vertices = 0;
    qint64 faces = 0;
    /// Upper bound of face corners (after a scan of the faces; otherwise derived from the size).
    qint64 corners = 0;
    /// Edges an OM file declares.
    qint64 edges = 0;
    bool binary = false;
};

/// Checks a file's bytes against what OpenMesh's reader for `format` ("off", "ply", "stl",
/// "om"; OBJ and ASCII STL have their own parsers) will do with them, before it runs: the
/// signature, header counts against the
/// bytes left (OpenMesh loops and reserves by header counts, and its OFF/PLY readers grow a
/// face's corner list by whatever count the file states), every record present (a truncated
/// file), and numbers where OpenMesh expects numbers (its stream parsing otherwise fails
/// silently and leaves stale values). False with a translated `*reason` and, when known, the
/// byte `*offset` of the problem.
class OpenMeshPrecheck
{
public:
    static bool check(const char *data, qint64 size, const QString &format, OpenMeshFileInfo *info,
                      QString *reason, qint64 *offset);

    /// "“first bytes…”" of a file, printable, for messages about files that are not what their
    /// extension says.
    static QString describeStart(const char *data, qint64 size);
};

} // namespace marionette
