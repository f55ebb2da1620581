#include "mtlparser.h"

#include "textnumbers.h"

#include <QCoreApplication>

#include <algorithm>
#include <array>
#include <cstring>
#include <string_view>

namespace marionette {
namespace {

using namespace textnumbers;

// Texture statements may carry options before the file name ("map_Kd -s 1 1 1 skin.png"):
// the name is then the last word; otherwise the whole rest, which may hold spaces.
QString texturePath(Tokens words)
{
    const std::string_view rest = words.rest();
    std::string_view name = rest;
    if (!rest.empty() && rest.front() == '-') {
        const size_t space = rest.find_last_of(" \t");
        name = space == std::string_view::npos ? std::string_view() : rest.substr(space + 1);
    }
    return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

} // namespace

std::vector<Material> MtlParser::parse(const char *data, qint64 size, const QString &fileName,
                                       QStringList *notes)
{
    std::vector<Material> materials;
    qint64 lineNumber = 0;
    qint64 problems = 0;
    auto note = [&](const QString &what) {
        // One bad file should not flood the report: the first few, then a count.
        if (++problems <= 3 && notes)
            *notes << QCoreApplication::translate("OpenMeshFormat", "%1: %2 (ignored)")
                          .arg(fileName, what);
    };
    const char *end = data + size;
    for (const char *p = data; p < end;) {
        const char *nl = static_cast<const char *>(std::memchr(p, '\n', size_t(end - p)));
        Tokens words{p, nl ? nl : end};
        p = nl ? nl + 1 : end;
        ++lineNumber;
        std::string_view keyword;
        if (!words.next(&keyword) || keyword.front() == '#')
            continue;
        if (keyword == "newmtl") {
            Material m;
            const std::string_view name = words.rest();
            m.name = QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
            materials.push_back(m);
            continue;
        }
        if (materials.empty())
            continue; // statements before the first newmtl belong to no material
        Material &m = materials.back();
        auto numbers = [&](float *out, int needed, int most) {
            std::string_view token;
            int n = 0;
            while (n < most && words.next(&token)) {
                const Number status = parseFloat(token, &out[n]);
                if (status != Number::Ok) {
                    note(numberProblem(lineNumber, token, status));
                    return 0;
                }
                ++n;
            }
            if (n < needed) {
                note(QCoreApplication::translate("OpenMeshFormat", "line %1: %2 needs a value")
                         .arg(lineNumber)
                         .arg(quotedToken(keyword)));
                return 0;
            }
            return n;
        };
        auto colour = [&](std::array<float, 4> *rgba) {
            Tokens peek = words;
            std::string_view first;
            if (peek.next(&first) && (first == "spectral" || first == "xyz"))
                return; // other colour spaces: keep the default
            float rgb[3];
            const int n = numbers(rgb, 1, 3);
            if (n == 0)
                return;
            for (int k = 0; k < 3; ++k)
                (*rgba)[k] = std::clamp(rgb[n == 3 ? k : 0], 0.0f, 1.0f);
        };
        if (keyword == "Ka") {
            colour(&m.ambient);
        } else if (keyword == "Kd") {
            colour(&m.diffuse);
        } else if (keyword == "Ks") {
            colour(&m.specular);
        } else if (keyword == "Ke") {
            colour(&m.emissive);
        } else if (keyword == "Ns") {
            float ns = 0;
            if (numbers(&ns, 1, 1))
                m.shininess = std::clamp(ns * 128.0f / 1000.0f, 0.0f, 128.0f);
        } else if (keyword == "d" || keyword == "Tr") {
            float d = 1;
            if (numbers(&d, 1, 1))
                m.transparency = std::clamp(keyword == "d" ? d : 1.0f - d, 0.0f, 1.0f);
        } else if (keyword == "map_Kd") {
            m.texture = texturePath(words);
        } else if (keyword == "map_d") {
            m.alphaMap = texturePath(words);
        }
    }
    if (problems > 3 && notes)
        *notes << QCoreApplication::translate("OpenMeshFormat",
                                              "%1: %2 more statements could not be read (ignored)")
                      .arg(fileName)
                      .arg(problems - 3);
    return materials;
}

} // namespace marionette
