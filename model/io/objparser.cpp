#include "objparser.h"

#include "openmeshprecheck.h"
#include "textnumbers.h"

#include <QCoreApplication>
#include <QHash>

#include <algorithm>
#include <cstring>
#include <limits>
#include <string_view>
#include <utility>

namespace marionette {
namespace {

using namespace textnumbers;

constexpr qint64 kPollLines = 1 << 16;
constexpr int kMaxElements = std::numeric_limits<int>::max() - 1;

// One kind of element an `f` corner refers to (vertex, texture coordinate, normal): resolves
// OBJ's 1-based and negative indices, and remembers the largest forward reference (an index
// past what has been read so far; valid only if the file defines it later).
struct IndexSpace
{
    const char *name; // for messages, see problem()
    qint64 forwardMax = -1;
    qint64 forwardLine = 0;
    qint64 forwardOffset = 0;

    // False for 0 and for negative indices before the first element.
    bool resolve(int index, qint64 count, qint64 line, qint64 offset, int *out)
    {
        const qint64 resolved = index > 0 ? qint64(index) - 1 : count + index;
        if (index == 0 || resolved < 0)
            return false;
        if (resolved >= count && resolved > forwardMax) {
            forwardMax = resolved;
            forwardLine = line;
            forwardOffset = offset;
        }
        *out = static_cast<int>(resolved);
        return true;
    }
};

QString missingElement(const char *kind, qint64 line, qint64 index, qint64 count)
{
    if (std::strcmp(kind, "vt") == 0)
        return QCoreApplication::translate(
                   "OpenMeshFormat",
                   "line %1: texture coordinate %2 does not exist (the file has %3; OBJ counts "
                   "from 1)")
            .arg(line)
            .arg(index)
            .arg(count);
    if (std::strcmp(kind, "vn") == 0)
        return QCoreApplication::translate(
                   "OpenMeshFormat",
                   "line %1: normal %2 does not exist (the file has %3; OBJ counts from 1)")
            .arg(line)
            .arg(index)
            .arg(count);
    return QCoreApplication::translate(
               "OpenMeshFormat",
               "line %1: vertex %2 does not exist (the file has %3 vertices; OBJ counts from 1)")
        .arg(line)
        .arg(index)
        .arg(count);
}

QString text(std::string_view bytes)
{
    return QString::fromUtf8(bytes.data(), static_cast<qsizetype>(bytes.size()));
}

} // namespace

bool ObjParser::parse(const char *data, qint64 size, OpenMeshPolygonSoup *soup, Report *report,
                      const std::atomic<bool> *cancel, const std::function<void(int)> &progress,
                      QString *reason, qint64 *offset)
{
    qint64 lineNumber = 0;
    const char *lineStart = data;
    auto fail = [&](const QString &why) {
        *reason = why;
        *offset = lineStart - data;
        return false;
    };
    *report = {};
    if (std::memchr(data, '\0', static_cast<size_t>(std::min<qint64>(size, 4096))))
        return fail(QCoreApplication::translate(
                        "OpenMeshFormat", "binary data, not an OBJ text file (it starts with %1)")
                        .arg(OpenMeshPrecheck::describeStart(data, size)));

    OpenMeshPolygonSoup &s = *soup;
    // Reserved for the most the file can hold ("v 0 0 0", "f 1 2 3" are 8 bytes a line, a
    // corner at least 2): only address space, the pages are touched as they fill, and no
    // vector is ever copied to grow (which for 2M faces cost as much as parsing them).
    s.positions.reserve(static_cast<size_t>(size / 8));
    s.polygonStart.reserve(static_cast<size_t>(size / 8) + 1);
    s.cornerVertex.reserve(static_cast<size_t>(size / 2));

    IndexSpace vertices{"v"}, uvs{"vt"}, normals{"vn"};
    qint64 faceLines = 0;
    bool anyUv = false, anyNormal = false;
    QString group, material;
    int part = -1; // resolved at the next face after a g / o / usemtl
    QHash<std::pair<QString, QString>, int> partOf;
    struct Corner
    {
        int v, t, n;
    };
    std::vector<Corner> corners;
    std::vector<std::pair<int, int>> order; // for duplicate corners of large faces

    const char *end = data + size;
    for (const char *p = data; p < end;) {
        lineStart = p;
        const char *nl = static_cast<const char *>(std::memchr(p, '\n', size_t(end - p)));
        const char *lineEnd = nl ? nl : end;
        p = nl ? nl + 1 : end;
        ++lineNumber;
        if ((lineNumber & (kPollLines - 1)) == 0) {
            if (cancel && cancel->load(std::memory_order_relaxed))
                return fail(QCoreApplication::translate("OpenMeshFormat", "cancelled"));
            if (progress)
                progress(static_cast<int>(100.0 * double(lineStart - data) / double(size)));
        }
        Tokens words{lineStart, lineEnd};
        std::string_view keyword;
        if (!words.next(&keyword) || keyword.front() == '#')
            continue;

        if (keyword == "v" || keyword == "vn") {
            float xyz[3];
            for (float &x : xyz) {
                std::string_view token;
                if (!words.next(&token))
                    return fail(QCoreApplication::translate("OpenMeshFormat",
                                                            "line %1: %2 needs three coordinates")
                                    .arg(lineNumber)
                                    .arg(quotedToken(keyword)));
                const Number status = parseFloat(token, &x);
                if (status != Number::Ok)
                    return fail(numberProblem(lineNumber, token, status));
            }
            if (keyword == "v") {
                if (s.positions.size() >= size_t(kMaxElements))
                    return fail(
                        QCoreApplication::translate("OpenMeshFormat", "line %1: too many vertices")
                            .arg(lineNumber));
                s.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
            } else {
                if (s.normalPool.size() >= size_t(kMaxElements))
                    return fail(
                        QCoreApplication::translate("OpenMeshFormat", "line %1: too many normals")
                            .arg(lineNumber));
                s.normalPool.emplace_back(xyz[0], xyz[1], xyz[2]);
            }
        } else if (keyword == "vt") {
            float uv[2] = {0, 0};
            std::string_view token;
            for (int k = 0; k < 2 && words.next(&token); ++k) {
                const Number status = parseFloat(token, &uv[k]);
                if (status != Number::Ok)
                    return fail(numberProblem(lineNumber, token, status));
            }
            if (token.empty())
                return fail(QCoreApplication::translate(
                                "OpenMeshFormat", "line %1: a texture coordinate needs a value")
                                .arg(lineNumber));
            if (s.uvPool.size() >= size_t(kMaxElements))
                return fail(QCoreApplication::translate("OpenMeshFormat",
                                                        "line %1: too many texture coordinates")
                                .arg(lineNumber));
            s.uvPool.emplace_back(uv[0], uv[1]);
        } else if (keyword == "f") {
            ++faceLines;
            corners.clear();
            bool faceUv = false, faceNormal = false;
            std::string_view token;
            while (words.next(&token)) {
                // v, v/t, v//n or v/t/n.
                std::string_view field[3];
                int fields = 0;
                size_t from = 0;
                for (;;) {
                    const size_t slash = token.find('/', from);
                    if (fields == 3)
                        return fail(QCoreApplication::translate("OpenMeshFormat",
                                                                "line %1: %2 is not a face corner")
                                        .arg(lineNumber)
                                        .arg(quotedToken(token)));
                    field[fields++] =
                        token.substr(from, slash == std::string_view::npos ? std::string_view::npos
                                                                           : slash - from);
                    if (slash == std::string_view::npos)
                        break;
                    from = slash + 1;
                }
                Corner c{-1, -1, -1};
                int index = 0;
                const Number status =
                    field[0].empty() ? Number::NotANumber : parseInt(field[0], &index);
                if (status != Number::Ok)
                    return fail(QCoreApplication::translate(
                                    "OpenMeshFormat",
                                    "line %1: %2 is not a face corner (a vertex number, "
                                    "optionally /texture/normal numbers)")
                                    .arg(lineNumber)
                                    .arg(quotedToken(token)));
                const qint64 at = lineStart - data;
                if (!vertices.resolve(index, qint64(s.positions.size()), lineNumber, at, &c.v))
                    return fail(missingElement("v", lineNumber, index, qint64(s.positions.size())));
                for (int k = 1; k < fields; ++k) {
                    if (field[k].empty())
                        continue; // v//n
                    const Number fieldStatus = parseInt(field[k], &index);
                    if (fieldStatus != Number::Ok)
                        return fail(QCoreApplication::translate("OpenMeshFormat",
                                                                "line %1: %2 is not a face corner")
                                        .arg(lineNumber)
                                        .arg(quotedToken(token)));
                    IndexSpace &space = k == 1 ? uvs : normals;
                    const qint64 count = qint64(k == 1 ? s.uvPool.size() : s.normalPool.size());
                    if (!space.resolve(index, count, lineNumber, at, k == 1 ? &c.t : &c.n))
                        return fail(missingElement(space.name, lineNumber, index, count));
                }
                faceUv = faceUv || c.t >= 0;
                faceNormal = faceNormal || c.n >= 0;
                corners.push_back(c);
            }
            // The first occurrence of each vertex stays (a face needs three distinct ones).
            const size_t given = corners.size();
            if (given <= 32) {
                size_t kept = 0;
                for (size_t j = 0; j < given; ++j) {
                    bool repeat = false;
                    for (size_t i = 0; i < kept && !repeat; ++i)
                        repeat = corners[i].v == corners[j].v;
                    if (!repeat)
                        corners[kept++] = corners[j];
                }
                corners.resize(kept);
            } else {
                order.resize(given);
                for (size_t j = 0; j < given; ++j)
                    order[j] = {corners[j].v, int(j)};
                std::sort(order.begin(), order.end());
                std::vector<char> drop(given, 0);
                for (size_t j = 1; j < given; ++j)
                    drop[order[j].second] = order[j].first == order[j - 1].first;
                size_t kept = 0;
                for (size_t j = 0; j < given; ++j) {
                    if (!drop[j])
                        corners[kept++] = corners[j];
                }
                corners.resize(kept);
            }
            if (corners.size() < 3) {
                ++report->degenerateFaces;
                continue;
            }
            if (corners.size() != given)
                ++report->repairedFaces;
            if (s.cornerVertex.size() + corners.size() > size_t(kMaxElements))
                return fail(QCoreApplication::translate("OpenMeshFormat", "line %1: too many faces")
                                .arg(lineNumber));
            if (part < 0) {
                const auto key = std::make_pair(group, material);
                const auto found = partOf.constFind(key);
                if (found != partOf.constEnd()) {
                    part = found.value();
                } else {
                    part = static_cast<int>(s.parts.size());
                    partOf.insert(key, part);
                    s.parts.push_back({group, material});
                }
            }
            if (faceUv && !anyUv) {
                anyUv = true;
                s.cornerUvIndex.reserve(s.cornerVertex.capacity());
                s.cornerUvIndex.assign(s.cornerVertex.size(), -1);
            }
            if (faceNormal && !anyNormal) {
                anyNormal = true;
                s.cornerNormalIndex.reserve(s.cornerVertex.capacity());
                s.cornerNormalIndex.assign(s.cornerVertex.size(), -1);
            }
            if (s.polygonPart.empty())
                s.polygonPart.reserve(s.polygonStart.capacity());
            for (const Corner &c : corners) {
                s.cornerVertex.push_back(c.v);
                if (anyUv)
                    s.cornerUvIndex.push_back(c.t);
                if (anyNormal)
                    s.cornerNormalIndex.push_back(c.n);
            }
            s.polygonStart.push_back(static_cast<int>(s.cornerVertex.size()));
            s.polygonPart.push_back(part);
        } else if (keyword == "g" || keyword == "o") {
            group = text(words.rest());
            part = -1;
        } else if (keyword == "usemtl") {
            material = text(words.rest());
            part = -1;
        } else if (keyword == "mtllib") {
            const QString library = text(words.rest());
            if (!library.isEmpty() && !report->materialLibraries.contains(library))
                report->materialLibraries << library;
        }
        // Anything else (s, l, p, vp, free-form curves and surfaces, ...) holds no triangles.
    }
    lineStart = end;

    if (s.positions.empty())
        return fail(QCoreApplication::translate(
                        "OpenMeshFormat",
                        "no vertices (“v” lines): this does not look like an OBJ file (it starts "
                        "with %1)")
                        .arg(OpenMeshPrecheck::describeStart(data, size)));
    if (faceLines == 0)
        return fail(QCoreApplication::translate(
            "OpenMeshFormat", "the file has %n vertices but no faces (“f” lines)", nullptr,
            static_cast<int>(std::min<size_t>(s.positions.size(), INT_MAX))));
    const std::pair<IndexSpace *, qint64> spaces[] = {{&vertices, qint64(s.positions.size())},
                                                      {&uvs, qint64(s.uvPool.size())},
                                                      {&normals, qint64(s.normalPool.size())}};
    for (const auto &[space, count] : spaces) {
        if (space->forwardMax >= count) {
            *reason = missingElement(space->name, space->forwardLine, space->forwardMax + 1, count);
            *offset = space->forwardOffset;
            return false;
        }
    }
    // One part without a name or material is the plain case: the caller's defaults apply.
    if (s.parts.size() == 1 && s.parts[0].group.isEmpty() && s.parts[0].material.isEmpty()) {
        s.parts.clear();
        s.polygonPart.clear();
    }
    if (progress)
        progress(100);
    return true;
}

} // namespace marionette
