#include "stltextparser.h"

#include "textnumbers.h"

#include <QCoreApplication>

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <string_view>
#include <unordered_map>

namespace marionette {
namespace {

using namespace textnumbers;

bool sameWord(std::string_view a, const char *b)
{
    const size_t n = std::strlen(b);
    if (a.size() != n)
        return false;
    for (size_t i = 0; i < n; ++i) {
        const char c = a[i] >= 'A' && a[i] <= 'Z' ? char(a[i] - 'A' + 'a') : a[i];
        if (c != b[i])
            return false;
    }
    return true;
}

// Exact positions as a hash key (-0 and +0 are one position, as == says).
struct PositionKey
{
    std::uint32_t bits[3];
    bool operator==(const PositionKey &) const = default;
};

struct PositionHash
{
    size_t operator()(const PositionKey &k) const
    {
        std::uint64_t h = k.bits[0];
        h = h * 0x9E3779B97F4A7C15ull ^ k.bits[1];
        h = h * 0x9E3779B97F4A7C15ull ^ k.bits[2];
        return static_cast<size_t>(h ^ (h >> 29));
    }
};

PositionKey keyOf(const float p[3])
{
    PositionKey key;
    for (int k = 0; k < 3; ++k)
        key.bits[k] = std::bit_cast<std::uint32_t>(p[k] == 0.0f ? 0.0f : p[k]);
    return key;
}

} // namespace

bool StlTextParser::parse(const char *data, qint64 size, OpenMeshPolygonSoup *soup,
                          qint64 *degenerate, const std::atomic<bool> *cancel,
                          const std::function<void(int)> &progress, QString *reason, qint64 *offset)
{
    *degenerate = 0;
    enum class State { Solid, Facet, Vertices, EndFacet };
    State state = State::Solid;
    qint64 lineNumber = 0;
    const char *lineStart = data;
    auto fail = [&](const QString &why) {
        *reason = why;
        *offset = lineStart - data;
        return false;
    };
    auto unexpected = [&](std::string_view word) {
        return fail(QCoreApplication::translate("OpenMeshFormat",
                                                "line %1: %2 is not what an ASCII STL file has "
                                                "here")
                        .arg(lineNumber)
                        .arg(quotedToken(word)));
    };
    std::unordered_map<PositionKey, int, PositionHash> vertexAt;
    std::vector<int> loop;
    float facetNormal[3] = {0, 0, 0};
    bool inSolid = false;
    qint64 facets = 0;

    const char *end = data + size;
    for (const char *p = data; p < end;) {
        lineStart = p;
        const char *nl = static_cast<const char *>(std::memchr(p, '\n', size_t(end - p)));
        Tokens words{p, nl ? nl : end};
        p = nl ? nl + 1 : end;
        if ((++lineNumber & 0xffff) == 0) {
            if (cancel && cancel->load(std::memory_order_relaxed))
                return fail(QCoreApplication::translate("OpenMeshFormat", "cancelled"));
            if (progress)
                progress(static_cast<int>(100.0 * double(lineStart - data) / double(size)));
        }
        std::string_view word;
        if (!words.next(&word))
            continue;
        auto readNumbers = [&](float out[3]) {
            for (int k = 0; k < 3; ++k) {
                std::string_view token;
                if (!words.next(&token))
                    return fail(QCoreApplication::translate("OpenMeshFormat",
                                                            "line %1: three numbers are needed")
                                    .arg(lineNumber));
                const Number status = parseFloat(token, &out[k]);
                if (status != Number::Ok)
                    return fail(numberProblem(lineNumber, token, status));
            }
            std::string_view extra;
            if (words.next(&extra))
                return unexpected(extra);
            return true;
        };
        switch (state) {
        case State::Solid:
            if (!inSolid) {
                if (!sameWord(word, "solid"))
                    return unexpected(word);
                inSolid = true; // the rest of the line is the solid's name
                break;
            }
            if (sameWord(word, "endsolid")) {
                inSolid = false;
                break;
            }
            if (!sameWord(word, "facet"))
                return unexpected(word);
            facetNormal[0] = facetNormal[1] = facetNormal[2] = 0;
            if (words.next(&word)) {
                if (!sameWord(word, "normal"))
                    return unexpected(word);
                if (!readNumbers(facetNormal))
                    return false;
            }
            state = State::Facet;
            break;
        case State::Facet:
            if (!sameWord(word, "outer") || !words.next(&word) || !sameWord(word, "loop"))
                return unexpected(word);
            loop.clear();
            state = State::Vertices;
            break;
        case State::Vertices:
            if (sameWord(word, "endloop")) {
                if (loop.size() < 3)
                    return fail(
                        QCoreApplication::translate(
                            "OpenMeshFormat", "line %1: a facet needs at least three vertices")
                            .arg(lineNumber));
                state = State::EndFacet;
                break;
            }
            if (!sameWord(word, "vertex"))
                return unexpected(word);
            {
                float xyz[3];
                if (!readNumbers(xyz))
                    return false;
                const auto [it, added] =
                    vertexAt.try_emplace(keyOf(xyz), static_cast<int>(soup->positions.size()));
                if (added) {
                    if (soup->positions.size() >= size_t(std::numeric_limits<int>::max() - 1))
                        return fail(QCoreApplication::translate("OpenMeshFormat",
                                                                "line %1: too many vertices")
                                        .arg(lineNumber));
                    soup->positions.emplace_back(xyz[0], xyz[1], xyz[2]);
                }
                loop.push_back(it->second);
            }
            break;
        case State::EndFacet: {
            if (!sameWord(word, "endfacet"))
                return unexpected(word);
            ++facets;
            // Repeated corners (a sliver written with a doubled point): keep the first of each.
            std::vector<int> kept;
            for (int v : loop) {
                if (std::find(kept.begin(), kept.end(), v) == kept.end())
                    kept.push_back(v);
            }
            state = State::Solid;
            if (kept.size() < 3) {
                ++*degenerate; // no surface
                continue;
            }
            if (soup->cornerVertex.size() + kept.size() >
                size_t(std::numeric_limits<int>::max() - 1))
                return fail(
                    QCoreApplication::translate("OpenMeshFormat", "line %1: too many facets")
                        .arg(lineNumber));
            soup->cornerVertex.insert(soup->cornerVertex.end(), kept.begin(), kept.end());
            soup->polygonStart.push_back(static_cast<int>(soup->cornerVertex.size()));
            soup->polygonNormals.emplace_back(facetNormal[0], facetNormal[1], facetNormal[2]);
            soup->hasPolygonNormal.push_back(1);
            break;
        }
        }
    }
    lineStart = end;
    if (state != State::Solid)
        return fail(QCoreApplication::translate("OpenMeshFormat",
                                                "the file ends inside facet %1 (truncated?)")
                        .arg(facets + 1));
    if (facets == 0)
        return fail(QCoreApplication::translate(
            "OpenMeshFormat", "the ASCII STL file has no facets (“outer loop” lines)"));
    if (progress)
        progress(100);
    return true;
}

} // namespace marionette
