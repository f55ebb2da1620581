#pragma once

#include "openmeshpolygonsoup.h"

#include <QString>

#include <atomic>
#include <functional>

namespace marionette {

/// ASCII STL → OpenMeshPolygonSoup, Marionette's own parser: OpenMesh's reader turned
/// "1e999" into 3.4e38 and "2 abc 0" into (2, 0, 0) without a word. Reads `solid`, then facets
/// (`facet normal x y z`, `outer loop`, three or more `vertex x y z`, `endloop`, `endfacet`),
/// `endsolid`, keywords in any case, several solids in a row. Corners at exactly the same
/// position become one vertex (as OpenMesh's reader does, so the surface is connected); facet
/// normals are kept per polygon. Every number is checked: an error names the line.
class StlTextParser
{
public:
    /// Parses `size` bytes at `data` into `*soup` (which must be empty); `*degenerate` counts
    /// facets with fewer than three distinct corners (skipped). False with a translated
    /// `*reason` and the byte `*offset` of the problem.
    static bool parse(const char *data, qint64 size, OpenMeshPolygonSoup *soup, qint64 *degenerate,
                      const std::atomic<bool> *cancel, const std::function<void(int)> &progress,
                      QString *reason, qint64 *offset);
};

} // namespace marionette
