#include "openmeshprecheck.h"

#include "openmeshtextscanner.h"

#include <OpenMesh/Core/IO/writer/OMWriter.hh>

#include <QCoreApplication>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace marionette {
namespace {

using namespace openmeshscan;

// ---------------------------------------------------------------- STL

bool checkStl(const char *data, qint64 size, OpenMeshFileInfo *info, const Failure &fail)
{
    if (size >= 84) {
        quint32 n = 0;
        std::memcpy(&n, data + 80, 4);
        if (84 + 50 * static_cast<qint64>(n) == size) {
            if (n == 0)
                return fail(
                    QCoreApplication::translate("OpenMeshFormat", "the file has no triangles"));
            // OpenMesh merges corners by position in a std::map; a NaN breaks its ordering.
            for (quint32 t = 0; t < n; ++t) {
                float v[9];
                std::memcpy(v, data + 84 + 50 * static_cast<qint64>(t) + 12, sizeof v);
                for (float x : v) {
                    if (!std::isfinite(x))
                        return fail(QCoreApplication::translate(
                                        "OpenMeshFormat",
                                        "triangle %1 has a coordinate that is not a finite "
                                        "number")
                                        .arg(t),
                                    84 + 50 * static_cast<qint64>(t) + 12);
                }
            }
            info->binary = true;
            info->faces = n;
            info->vertices = 3 * static_cast<qint64>(n);
            info->corners = 3 * static_cast<qint64>(n);
            return true;
        }
    }
    // Not a consistent binary file: OpenMesh would parse it as text. Only do that for text.
    const qint64 probe = std::min<qint64>(size, 1024);
    const char *p = data;
    while (p < data + size && isSpace(*p))
        ++p;
    const bool text = !std::memchr(data, '\0', static_cast<size_t>(probe)) &&
                      data + size - p >= 5 && std::strncmp(p, "solid", 5) == 0;
    if (!text) {
        if (size < 84)
            return fail(QCoreApplication::translate(
                            "OpenMeshFormat",
                            "too short for a binary STL file (%1 bytes, at least 84 needed)")
                            .arg(size),
                        0);
        quint32 n = 0;
        std::memcpy(&n, data + 80, 4);
        return fail(QCoreApplication::translate(
                        "OpenMeshFormat",
                        "damaged binary STL file: its header declares %1 triangles (%2 bytes), "
                        "but the file has %3 bytes")
                        .arg(n)
                        .arg(84 + 50 * static_cast<qint64>(n))
                        .arg(size),
                    80);
    }
    qint64 facets = 0;
    for (const char *q = data; q + 5 <= data + size;) {
        const void *hit = std::memchr(q, 'o', static_cast<size_t>(data + size - q));
        const void *hitUpper = std::memchr(q, 'O', static_cast<size_t>(data + size - q));
        const char *h = static_cast<const char *>(hit);
        const char *hu = static_cast<const char *>(hitUpper);
        const char *next = !h ? hu : !hu ? h : std::min(h, hu);
        if (!next || next + 5 > data + size)
            break;
        if (std::strncmp(next, "outer", 5) == 0 || std::strncmp(next, "OUTER", 5) == 0)
            ++facets;
        q = next + 1;
    }
    if (facets == 0)
        return fail(QCoreApplication::translate(
            "OpenMeshFormat", "the ASCII STL file has no facets (“outer loop” lines)"));
    info->faces = facets;
    info->vertices = 3 * facets;
    info->corners = 3 * facets;
    return true;
}

// ---------------------------------------------------------------- OM

bool checkOm(const char *data, qint64 size, OpenMeshFileInfo *info, const Failure &fail)
{
    if (size < 16 || data[0] != 'O' || data[1] != 'M')
        return fail(QCoreApplication::translate(
                        "OpenMeshFormat",
                        "not an OpenMesh file: it does not start with “OM” (it starts with %1)")
                        .arg(OpenMeshPrecheck::describeStart(data, size)),
                    0);
    if (data[2] != 'T' && data[2] != 'Q' && data[2] != 'P')
        return fail(QCoreApplication::translate("OpenMeshFormat", "unknown OpenMesh mesh type %1")
                        .arg(quoted(std::string_view(data + 2, 1))),
                    2);
    const auto version = static_cast<unsigned char>(data[3]);
    if (version > OpenMesh::IO::_OMWriter_::get_version())
        return fail(QCoreApplication::translate(
                        "OpenMeshFormat",
                        "made by a newer OpenMesh (format %1.%2; this one reads up to %3.%4)")
                        .arg(version >> 5)
                        .arg(version & 31)
                        .arg(OpenMesh::IO::_OMWriter_::get_version() >> 5)
                        .arg(OpenMesh::IO::_OMWriter_::get_version() & 31),
                    3);
    quint32 counts[3];
    std::memcpy(counts, data + 4, 12);
    // Smallest possible chunks: 12 bytes of position per vertex, a one-byte index per face and
    // six one-byte indices per edge (two halfedges: next, to-vertex, face).
    const qint64 rest = size - 16;
    if (static_cast<qint64>(counts[0]) * 12 > rest || counts[1] > rest ||
        static_cast<qint64>(counts[2]) * 6 > rest)
        return fail(QCoreApplication::translate(
                        "OpenMeshFormat",
                        "the header declares %1 vertices, %2 faces and %3 edges, more than the "
                        "%4 bytes of the file can hold")
                        .arg(counts[0])
                        .arg(counts[1])
                        .arg(counts[2])
                        .arg(size),
                    4);
    if (counts[0] == 0 || counts[1] == 0)
        return fail(QCoreApplication::translate("OpenMeshFormat", "the file has no faces"));
    info->binary = true;
    info->vertices = counts[0];
    info->faces = counts[1];
    info->edges = counts[2];
    info->corners = 2 * static_cast<qint64>(counts[2]) + 3 * static_cast<qint64>(counts[1]);
    return true;
}

} // namespace

QString OpenMeshPrecheck::describeStart(const char *data, qint64 size)
{
    QString text;
    for (qint64 i = 0; i < std::min<qint64>(size, 24); ++i) {
        const auto c = static_cast<unsigned char>(data[i]);
        if (c == '\n' || c == '\r')
            text += QStringLiteral("⏎");
        else if (c >= 0x20 && c < 0x7f)
            text += QChar(c);
        else
            text += QStringLiteral("\\x%1").arg(c, 2, 16, QLatin1Char('0'));
    }
    if (size > 24)
        text += QStringLiteral("…");
    return QStringLiteral("“%1”").arg(text);
}

bool OpenMeshPrecheck::check(const char *data, qint64 size, const QString &format,
                             OpenMeshFileInfo *info, QString *reason, qint64 *offset)
{
    const Failure fail{reason, offset};
    *info = {};
    if (size == 0)
        return fail(QCoreApplication::translate("OpenMeshFormat", "the file is empty"), 0);
    if (format == QLatin1String("off"))
        return checkOff(data, size, info, fail);
    if (format == QLatin1String("ply"))
        return checkPly(data, size, info, fail);
    if (format == QLatin1String("stl"))
        return checkStl(data, size, info, fail);
    if (format == QLatin1String("om"))
        return checkOm(data, size, info, fail);
    return fail(QCoreApplication::translate("OpenMeshFormat", "unsupported format"));
}

} // namespace marionette
