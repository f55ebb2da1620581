#include "openmeshtextscanner.h"

#include <QCoreApplication>

#include <algorithm>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace marionette::openmeshscan {
namespace {

// ---------------------------------------------------------------- PLY

struct PlyProperty
{
    std::string name;
    int size = 0;      // scalar size, or item size of a list
    int countSize = 0; // list count size, 0 for a scalar
    bool signedCount = false;
    bool integral = false; // scalar or list items: OpenMesh reads them with >> into an integer
};

struct PlyElement
{
    std::string name;
    quint64 count = 0;
    std::vector<PlyProperty> properties;
};

bool plyTypeIntegral(std::string_view type)
{
    return !(type == "float" || type == "float32" || type == "double" || type == "float64");
}

// An ASCII integer as std::istream >> reads it whole: optional sign, digits, nothing else
// (">> int" of "1.5" reads 1 and leaves ".5" to break the next read).
bool isReadableInteger(std::string_view t)
{
    if (!t.empty() && (t.front() == '-' || t.front() == '+'))
        t.remove_prefix(1);
    if (t.empty() || t.size() > 18)
        return false;
    return std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
}

int plyTypeSize(std::string_view type, bool *isSigned)
{
    struct T
    {
        const char *name;
        int size;
        bool isSigned;
    };
    static const T types[] = {
        {"char", 1, true},  {"int8", 1, true},    {"uchar", 1, false},  {"uint8", 1, false},
        {"short", 2, true}, {"int16", 2, true},   {"ushort", 2, false}, {"uint16", 2, false},
        {"int", 4, true},   {"int32", 4, true},   {"uint", 4, false},   {"uint32", 4, false},
        {"float", 4, true}, {"float32", 4, true}, {"double", 8, true},  {"float64", 8, true}};
    for (const T &t : types) {
        if (type == t.name) {
            if (isSigned)
                *isSigned = t.isSigned;
            return t.size;
        }
    }
    return 0;
}

quint64 readBinaryCount(const char *p, int size, bool isSigned, bool bigEndian, bool *negative)
{
    unsigned char b[8] = {};
    std::memcpy(b, p, static_cast<size_t>(size));
    if (bigEndian)
        std::reverse(b, b + size);
    quint64 v = 0;
    for (int i = size - 1; i >= 0; --i)
        v = (v << 8) | b[i];
    *negative = isSigned && (b[size - 1] & 0x80);
    return v;
}

} // namespace

// ---------------------------------------------------------------- OFF

bool checkOff(const char *data, qint64 size, OpenMeshFileInfo *info, const Failure &fail)
{
    Scanner s{data, data, data + size};
    const std::string_view header = s.line();
    // OpenMesh's OFF signature: [ST][C][N][4][n]OFF [BINARY] at the start of the first line.
    size_t i = 0;
    bool texcoords = false, colors = false, normals = false, higherDimension = false;
    if (header.substr(i, 2) == "ST") {
        texcoords = true;
        i += 2;
    }
    if (header.substr(i, 1) == "C") {
        colors = true;
        ++i;
    }
    if (header.substr(i, 1) == "N") {
        normals = true;
        ++i;
    }
    if (header.substr(i, 1) == "4" || header.substr(i, 1) == "n") {
        higherDimension = true;
        ++i;
        if (header.substr(i, 1) == "n")
            ++i;
    }
    if (header.substr(i, 3) != "OFF")
        return fail(QCoreApplication::translate(
                        "OpenMeshFormat",
                        "not an OFF file: it does not start with “OFF” (it starts with %1)")
                        .arg(OpenMeshPrecheck::describeStart(data, size)),
                    0);
    if (higherDimension)
        return fail(QCoreApplication::translate("OpenMeshFormat",
                                                "only three-dimensional OFF files are supported"),
                    0);
    const bool binary = header.size() >= i + 10 && header.substr(i + 4, 6) == "BINARY";
    info->binary = binary;

    quint64 nV = 0, nF = 0, nE = 0;
    const quint64 maxCount = std::numeric_limits<quint32>::max();
    if (binary) {
        if (s.remaining() < 12)
            return fail(QCoreApplication::translate("OpenMeshFormat",
                                                    "the header has no vertex and face counts"),
                        s.offset());
        quint32 counts[3];
        std::memcpy(counts, s.p, 12);
        nV = counts[0];
        nF = counts[1];
        nE = counts[2];
        s.p += 12;
        const qint64 record = 12 + (normals ? 12 : 0) + (colors ? 12 : 0) + (texcoords ? 8 : 0);
        if (static_cast<qint64>(nV) > s.remaining() / record)
            return fail(QCoreApplication::translate(
                            "OpenMeshFormat",
                            "the header declares %1 vertices (%2 bytes), but only %3 bytes "
                            "follow it (truncated?)")
                            .arg(nV)
                            .arg(static_cast<qint64>(nV) * record)
                            .arg(s.remaining()),
                        s.offset());
        s.p += nV * record;
        qint64 corners = 0;
        for (quint64 f = 0; f < nF; ++f) {
            if (s.remaining() < 4)
                return fail(endsEarly(Record::Face, f, nF), s.offset());
            quint32 n = 0;
            std::memcpy(&n, s.p, 4);
            s.p += 4;
            if (static_cast<qint64>(n) > s.remaining() / 4)
                return fail(QCoreApplication::translate(
                                "OpenMeshFormat",
                                "face %1 declares %2 corners, more than the rest of the file "
                                "holds")
                                .arg(f)
                                .arg(n),
                            s.offset() - 4);
            s.p += 4 * static_cast<qint64>(n);
            corners += n;
        }
        info->vertices = static_cast<qint64>(nV);
        info->faces = static_cast<qint64>(nF);
        info->corners = corners;
        return true;
    }

    std::string_view token;
    if (!s.next(&token) || !parseUnsigned(token, &nV, maxCount) || !s.next(&token) ||
        !parseUnsigned(token, &nF, maxCount) || !s.next(&token) ||
        !parseUnsigned(token, &nE, maxCount))
        return fail(
            QCoreApplication::translate(
                "OpenMeshFormat", "the second line must hold the vertex, face and edge counts"),
            s.offset());
    // Cheapest possible records: "0 0 0\n" per vertex, "3 0 1 2\n" per face.
    const qint64 minimum =
        static_cast<qint64>(nV) * (normals ? 12 : 6) + static_cast<qint64>(nF) * 8;
    if (minimum > s.remaining())
        return fail(QCoreApplication::translate(
                        "OpenMeshFormat",
                        "the header declares %1 vertices and %2 faces, which need at least %3 "
                        "bytes, but only %4 bytes follow it (truncated?)")
                        .arg(nV)
                        .arg(nF)
                        .arg(minimum)
                        .arg(s.remaining()),
                    s.offset());
    const int coordinates = normals ? 6 : 3;
    for (quint64 v = 0; v < nV; ++v) {
        for (int k = 0; k < coordinates; ++k) {
            if (!s.next(&token))
                return fail(endsEarly(Record::Vertex, v, nV), s.offset());
            if (!isReadableFloat(token))
                return fail(notANumber(Record::Vertex, static_cast<qint64>(v), token),
                            s.offset() - static_cast<qint64>(token.size()));
        }
        s.skipLine(); // colours and texture coordinates: OpenMesh reads the rest of the line
    }
    qint64 corners = 0;
    for (quint64 f = 0; f < nF; ++f) {
        quint64 n = 0;
        if (!s.next(&token))
            return fail(endsEarly(Record::Face, f, nF), s.offset());
        if (!parseUnsigned(token, &n, maxCount))
            return fail(
                QCoreApplication::translate("OpenMeshFormat", "face %1: %2 is not a corner count")
                    .arg(f)
                    .arg(quoted(token)),
                s.offset() - static_cast<qint64>(token.size()));
        if (static_cast<qint64>(n) > (s.remaining() + 1) / 2)
            return fail(QCoreApplication::translate(
                            "OpenMeshFormat",
                            "face %1 declares %2 corners, more than the rest of the file holds")
                            .arg(f)
                            .arg(n),
                        s.offset() - static_cast<qint64>(token.size()));
        for (quint64 k = 0; k < n; ++k) {
            quint64 index = 0;
            if (!s.next(&token))
                return fail(endsEarly(Record::Face, f, nF), s.offset());
            if (!parseUnsigned(token, &index, maxCount))
                return fail(QCoreApplication::translate("OpenMeshFormat",
                                                        "face %1: %2 is not a vertex index")
                                .arg(f)
                                .arg(quoted(token)),
                            s.offset() - static_cast<qint64>(token.size()));
        }
        if (colors)
            s.skipLine();
        corners += static_cast<qint64>(n);
    }
    info->vertices = static_cast<qint64>(nV);
    info->faces = static_cast<qint64>(nF);
    info->corners = corners;
    return true;
}

bool checkPly(const char *data, qint64 size, OpenMeshFileInfo *info, const Failure &fail)
{
    Scanner s{data, data, data + size};
    std::string_view line = s.line();
    if (line != "ply")
        return fail(QCoreApplication::translate(
                        "OpenMeshFormat",
                        "not a PLY file: it does not start with “ply” (it starts with %1)")
                        .arg(OpenMeshPrecheck::describeStart(data, size)),
                    0);
    // A header cut short would otherwise be reported as whatever half line it ends with.
    const QByteArray bytes = QByteArray::fromRawData(data, static_cast<qsizetype>(size));
    if (bytes.indexOf("end_header") < 0)
        return fail(QCoreApplication::translate("OpenMeshFormat",
                                                "the header has no “end_header” line (truncated?)"),
                    size);
    enum class Format { None, Ascii, Little, Big } format = Format::None;
    std::vector<PlyElement> elements;
    bool ended = false;
    while (s.p < s.end && !ended) {
        const qint64 lineOffset = s.offset();
        line = s.line();
        Scanner words{line.data(), line.data(), line.data() + line.size()};
        std::string_view keyword;
        if (!words.next(&keyword))
            continue;
        if (keyword == "comment" || keyword == "obj_info")
            continue;
        if (keyword == "end_header") {
            ended = true;
        } else if (keyword == "format") {
            std::string_view kind;
            words.next(&kind);
            if (kind == "ascii")
                format = Format::Ascii;
            else if (kind == "binary_little_endian")
                format = Format::Little;
            else if (kind == "binary_big_endian")
                format = Format::Big;
            else
                return fail(QCoreApplication::translate("OpenMeshFormat", "unknown PLY format %1")
                                .arg(quoted(kind)),
                            lineOffset);
            // OpenMesh reads ">> kind >> version" (a float); a version it cannot read leaves its
            // stream failed, and its header loop then never ends (found by fuzz_ply_ascii).
            std::string_view version, extra;
            if (!words.next(&version) || !isReadableFloat(version) || words.next(&extra))
                return fail(QCoreApplication::translate("OpenMeshFormat", "bad format line %1")
                                .arg(quoted(line)),
                            lineOffset);
        } else if (keyword == "element") {
            std::string_view name, count;
            PlyElement element;
            std::string_view extra;
            if (!words.next(&name) || !words.next(&count) ||
                !parseUnsigned(count, &element.count, std::numeric_limits<quint32>::max()) ||
                words.next(&extra))
                return fail(QCoreApplication::translate("OpenMeshFormat", "bad element line %1")
                                .arg(quoted(line)),
                            lineOffset);
            element.name = std::string(name);
            elements.push_back(std::move(element));
        } else if (keyword == "property") {
            if (elements.empty())
                return fail(
                    QCoreApplication::translate("OpenMeshFormat", "property before any element: %1")
                        .arg(quoted(line)),
                    lineOffset);
            std::string_view type, a, b;
            PlyProperty property;
            words.next(&type);
            if (type == "list") {
                words.next(&a);
                words.next(&b);
                property.countSize = plyTypeSize(a, &property.signedCount);
                property.size = plyTypeSize(b, nullptr);
                property.integral = plyTypeIntegral(b);
                if (property.countSize == 0 || property.size == 0 || property.countSize > 4)
                    return fail(
                        QCoreApplication::translate("OpenMeshFormat", "bad property line %1")
                            .arg(quoted(line)),
                        lineOffset);
            } else {
                property.size = plyTypeSize(type, nullptr);
                property.integral = plyTypeIntegral(type);
                if (property.size == 0)
                    return fail(
                        QCoreApplication::translate("OpenMeshFormat", "bad property line %1")
                            .arg(quoted(line)),
                        lineOffset);
            }
            std::string_view name, extra;
            if (!words.next(&name) || words.next(&extra))
                return fail(QCoreApplication::translate("OpenMeshFormat", "bad property line %1")
                                .arg(quoted(line)),
                            lineOffset);
            property.name = std::string(name);
            elements.back().properties.push_back(std::move(property));
        } else {
            return fail(QCoreApplication::translate("OpenMeshFormat", "unexpected header line %1")
                            .arg(quoted(line)),
                        lineOffset);
        }
    }
    if (!ended)
        return fail(QCoreApplication::translate("OpenMeshFormat",
                                                "the header has no “end_header” line (truncated?)"),
                    s.offset());
    if (format == Format::None)
        return fail(
            QCoreApplication::translate("OpenMeshFormat", "the header has no “format” line"), 0);
    info->binary = format != Format::Ascii;

    qint64 corners = 0;
    bool sawFace = false;
    for (const PlyElement &element : elements) {
        const bool isVertex = element.name == "vertex";
        const bool isFace = element.name == "face";
        if (isVertex)
            info->vertices = static_cast<qint64>(element.count);
        if (isFace)
            info->faces = static_cast<qint64>(element.count);
        const Record what = isVertex ? Record::Vertex : isFace ? Record::Face : Record::Other;
        bool hasList = false;
        qint64 fixedRecord = 0;
        for (const PlyProperty &property : element.properties) {
            hasList = hasList || property.countSize > 0;
            fixedRecord += property.size;
        }
        if (info->binary && !hasList) {
            if (fixedRecord > 0 && static_cast<qint64>(element.count) > s.remaining() / fixedRecord)
                return fail(QCoreApplication::translate(
                                "OpenMeshFormat",
                                "the header declares %1 “%2” records (%3 bytes), but only %4 "
                                "bytes follow (truncated?)")
                                .arg(element.count)
                                .arg(QString::fromStdString(element.name))
                                .arg(static_cast<qint64>(element.count) * fixedRecord)
                                .arg(s.remaining()),
                            s.offset());
            s.p += static_cast<qint64>(element.count) * fixedRecord;
        } else {
            for (quint64 r = 0; r < element.count; ++r) {
                for (const PlyProperty &property : element.properties) {
                    const bool indices = isFace && (property.name == "vertex_indices" ||
                                                    property.name == "vertex_index");
                    if (info->binary) {
                        if (property.countSize == 0) {
                            if (s.remaining() < property.size)
                                return fail(endsEarly(what, r, element.count), s.offset());
                            s.p += property.size;
                            continue;
                        }
                        if (s.remaining() < property.countSize)
                            return fail(endsEarly(what, r, element.count), s.offset());
                        bool negative = false;
                        const quint64 n =
                            readBinaryCount(s.p, property.countSize, property.signedCount,
                                            format == Format::Big, &negative);
                        s.p += property.countSize;
                        if (negative || static_cast<qint64>(n) > s.remaining() / property.size)
                            return fail(QCoreApplication::translate(
                                            "OpenMeshFormat",
                                            "record %1 of element “%2”: a list of %3 items, "
                                            "more than the rest of the file holds (truncated?)")
                                            .arg(r)
                                            .arg(QString::fromStdString(element.name))
                                            .arg(negative ? -1 : static_cast<qint64>(n)),
                                        s.offset() - property.countSize);
                        s.p += static_cast<qint64>(n) * property.size;
                        if (indices)
                            corners += static_cast<qint64>(n);
                        continue;
                    }
                    std::string_view token;
                    if (!s.next(&token))
                        return fail(endsEarly(what, r, element.count), s.offset());
                    const qint64 tokenOffset = s.offset() - static_cast<qint64>(token.size());
                    if (property.countSize == 0) {
                        if (property.integral ? !isReadableInteger(token) : !isReadableFloat(token))
                            return fail(notANumber(what, static_cast<qint64>(r), token),
                                        tokenOffset);
                        continue;
                    }
                    quint64 n = 0;
                    if (!parseUnsigned(token, &n, std::numeric_limits<quint32>::max()) ||
                        static_cast<qint64>(n) > (s.remaining() + 1) / 2)
                        return fail(QCoreApplication::translate(
                                        "OpenMeshFormat",
                                        "record %1 of element “%2”: %3 is not a list length "
                                        "the file can hold")
                                        .arg(r)
                                        .arg(QString::fromStdString(element.name))
                                        .arg(quoted(token)),
                                    tokenOffset);
                    for (quint64 k = 0; k < n; ++k) {
                        if (!s.next(&token))
                            return fail(endsEarly(what, r, element.count), s.offset());
                        if (property.integral ? !isReadableInteger(token) : !isReadableFloat(token))
                            return fail(notANumber(what, static_cast<qint64>(r), token),
                                        s.offset() - static_cast<qint64>(token.size()));
                    }
                    if (indices)
                        corners += static_cast<qint64>(n);
                }
            }
        }
        if (isFace) {
            sawFace = true;
            break; // OpenMesh stops reading after the faces
        }
    }
    if (!sawFace || info->faces == 0)
        return fail(QCoreApplication::translate("OpenMeshFormat", "the file has no faces"));
    if (info->vertices == 0)
        return fail(QCoreApplication::translate("OpenMeshFormat", "the file has no vertices"));
    info->corners = corners;
    return true;
}

} // namespace marionette::openmeshscan
