#include "openmeshprecheck.h"

#include "openmeshomimporter.h"
#include "openmeshtextscanner.h"

#include "model/meshproperties.h"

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

// The chunks of an OM file as OpenMesh 9's OMReader walks them, so that none reaches one of its
// assertions (each typed chunk asserts its dimension: 3D positions and normals, 2D texture
// coordinates, 3-byte colours, 1-byte status; a string property asserts that it fills its block
// exactly) and every chunk's data is in the file.
bool checkOmChunks(const char *data, qint64 size, const quint32 counts[3], const Failure &fail)
{
    const auto version = static_cast<unsigned char>(data[3]);
    const char meshType = data[2];
    qint64 at = 16;
    auto truncated = [&](qint64 chunk) {
        return fail(QCoreApplication::translate(
                        "OpenMeshFormat", "the file ends inside the chunk at byte %1 (truncated?)")
                        .arg(chunk),
                    chunk);
    };
    auto wrongShape = [&](qint64 chunk, int dimensions) {
        return fail(QCoreApplication::translate(
                        "OpenMeshFormat",
                        "the chunk at byte %1 has %2-dimensional values where OpenMesh reads "
                        "another size")
                        .arg(chunk)
                        .arg(dimensions),
                    chunk);
    };
    // OpenMesh restores a custom property into the elements that exist when its chunk comes, and
    // asserts that the data filled it: custom data before its elements are read is refused
    // (found by fuzz_om).
    bool haveVertices = false, haveFaces = false, haveEdges = false;
    auto u8 = [&](qint64 offset) { return static_cast<unsigned char>(data[offset]); };
    auto u16 = [&](qint64 offset) { return quint16(u8(offset) | (u8(offset + 1) << 8)); };
    while (size - at >= 2) {
        const qint64 chunk = at;
        const quint16 header = u16(at);
        at += 2;
        const bool named = (header >> 1) & 1;
        const int entity = (header >> 2) & 7;
        const int type = (header >> 5) & 15;
        const bool isFloat = (header >> 10) & 1;
        const int dim = ((header >> 11) & 7) + 1;
        const int bits = (header >> 14) & 3;
        QByteArray name;
        if (named) {
            if (at >= size || size - at - 1 < u8(at))
                return truncated(chunk);
            name = QByteArray(data + at + 1, u8(at));
            at += 1 + u8(at);
        }
        qint64 n = 0;
        switch (entity) {
        case 0:
            n = counts[0];
            break; // vertex
        case 2:
            n = counts[1];
            break; // face
        case 4:
            n = counts[2];
            break; // edge
        case 6:
            n = 2 * qint64(counts[2]);
            break; // halfedge
        case 1:
            n = 1;
            break; // mesh
        default:
            return true; // the sentinel, or what OpenMesh refuses (it stops cleanly)
        }
        const qint64 integer = qint64(1) << bits;
        const qint64 vectorSize = dim * (isFloat ? (qint64(1) << bits) : (qint64(4) << bits));
        qint64 bytes = 0;
        auto need = [&](qint64 count, qint64 each, int dimensions) {
            if (dimensions > 0 && dim != dimensions)
                return false;
            bytes = count * each;
            return true;
        };
        bool shapeOk = true;
        // Faces of files before format 2.0 are vertex lists that OpenMeshOmImporter keeps apart
        // from the mesh, which then has no faces to restore face data into.
        if (type == 6 && ((entity == 0 && !haveVertices && n > 0) ||
                          (entity == 2 && (!haveFaces || version < (2 << 5)) && n > 0) ||
                          ((entity == 4 || entity == 6) && !haveEdges && n > 0)))
            return fail(QCoreApplication::translate(
                            "OpenMeshFormat",
                            "the chunk at byte %1 gives data of elements the file has not read yet")
                            .arg(chunk),
                        chunk);
        // OpenMesh looks an anonymous custom chunk up under the name of the last named one (or
        // none): its data could land in a property of another shape. Writers name them all.
        if (type == 6 && name.isEmpty())
            return fail(QCoreApplication::translate(
                            "OpenMeshFormat", "the chunk at byte %1 holds data without a name")
                            .arg(chunk),
                        chunk);
        if (type == 6) { // custom: [type name], block size, block
            if (version > ((2 << 5) | 1)) {
                if (at >= size || size - at - 1 < u8(at))
                    return truncated(chunk);
                at += 1 + u8(at);
            }
            if (size - at < 4)
                return truncated(chunk);
            quint32 block = 0;
            std::memcpy(&block, data + at, 4);
            at += 4;
            bytes = block;
            // OpenMesh restores a custom chunk into a property of the same name when the mesh has
            // one (Marionette's own, or, from format 2.2 on, one it makes from the type named in
            // the file) and asserts that the data filled it: only Marionette's properties, with
            // exactly their size, are let through (found by fuzz_om).
            struct Known
            {
                int entity;
                const char *name;
                qint64 each;
            };
            static const Known known[] = {{0, meshprops::kSourceVertex, 4},
                                          {1, meshprops::kSourceVertexCount, 4},
                                          {2, meshprops::kFaceGroup, 4}};
            bool mine = false;
            for (const Known &k : known) {
                if (name == k.name) {
                    mine = true;
                    if (entity != k.entity || qint64(block) != n * k.each)
                        return fail(
                            QCoreApplication::translate(
                                "OpenMeshFormat", "damaged property %1 in the chunk at byte %2")
                                .arg(QString::fromLatin1(name))
                                .arg(chunk),
                            chunk);
                }
            }
            if (!mine && name != kOmGroupsProperty && version > ((2 << 5) | 1))
                return fail(QCoreApplication::translate(
                                "OpenMeshFormat",
                                "the chunk at byte %1 holds a property (%2) Marionette does not "
                                "read; OpenMesh would check it with an assertion")
                                .arg(chunk)
                                .arg(QString::fromLatin1(name.left(40))),
                            chunk);
            // Marionette's string property, a mesh property: OpenMesh asserts that the string
            // fills its block (and, from format 2.2 on, would make a property of any other entity
            // from the type name and assert on that; found by fuzz_om).
            if (name == kOmGroupsProperty &&
                (entity != 1 || block < 2 || size - at < 2 || qint64(u16(at)) + 2 != qint64(block)))
                return fail(QCoreApplication::translate("OpenMeshFormat",
                                                        "damaged group list in the chunk at "
                                                        "byte %1")
                                .arg(chunk),
                            chunk);
        } else if (entity == 0) {
            switch (type) {
            case 0: // position
            case 1: // normal
                if (bits > 1)
                    return true; // OpenMesh reads nothing and stops
                shapeOk = need(n, bits == 0 ? 12 : 24, 3);
                haveVertices = haveVertices || type == 0;
                break;
            case 2:
                shapeOk = need(n, 8, 2);
                break; // texture coordinates
            case 4:
                shapeOk = need(n, 3, 3);
                break; // colours
            case 3:
                shapeOk = need(n, 4, 1);
                break; // status
            case 7:
                shapeOk = need(n, integer, 0);
                break; // topology: one halfedge each
            default:
                bytes = n * vectorSize;
                break;
            }
        } else if (entity == 2) {
            switch (type) {
            case 7:
                if (version < (2 << 5)) { // faces as vertex lists
                    const qint64 corners = meshType == 'T' ? 3 : meshType == 'Q' ? 4 : 0;
                    if (corners > 0) {
                        bytes = n * corners * integer;
                        break;
                    }
                    qint64 p = at;
                    for (qint64 f = 0; f < n; ++f) {
                        if (size - p < 2)
                            return truncated(chunk);
                        p += 2 + qint64(u16(p)) * integer;
                        if (p > size)
                            return truncated(chunk);
                    }
                    bytes = p - at;
                } else {
                    bytes = n * integer;
                }
                haveFaces = true;
                break;
            case 1:
                if (dim != 3)
                    return wrongShape(chunk, dim);
                if (bits > 1)
                    return true;
                bytes = n * (bits == 0 ? 12 : 24);
                break;
            case 4:
                shapeOk = need(n, 3, 3);
                break;
            case 3:
                shapeOk = need(n, 4, 1);
                break;
            default:
                bytes = n * vectorSize;
                break;
            }
        } else if (entity == 6) {
            switch (type) {
            case 7:
                bytes = qint64(counts[2]) * 6 * integer;
                haveEdges = true;
                break;
            case 2:
                shapeOk = need(n, 8, 2);
                break;
            case 3:
                shapeOk = need(n, 4, 1);
                break;
            default:
                bytes = n * vectorSize;
                break;
            }
        } else if (entity == 4) {
            if (type == 3)
                shapeOk = need(n, 4, 1);
            else
                bytes = n * vectorSize;
        } else {
            bytes = vectorSize;
        }
        if (!shapeOk)
            return wrongShape(chunk, dim);
        if (bytes > size - at)
            return truncated(chunk);
        at += bytes;
    }
    return true;
}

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
    if (!checkOmChunks(data, size, counts, fail))
        return false;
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
