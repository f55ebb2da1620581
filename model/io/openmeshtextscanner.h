#pragma once

// Internal to the OpenMesh format checks (openmeshprecheck*.cpp): a whitespace tokenizer that
// reads like std::istream >>, number checks that accept exactly what OpenMesh's readers parse,
// and the shared failure messages.

#include "openmeshprecheck.h"

#include <QCoreApplication>
#include <QString>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <string_view>

namespace marionette::openmeshscan {

inline bool isSpace(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

inline QString quoted(std::string_view text)
{
    QString s =
        QString::fromLatin1(text.data(), static_cast<qsizetype>(std::min<size_t>(text.size(), 40)));
    if (text.size() > 40)
        s += QStringLiteral("…");
    return QStringLiteral("“%1”").arg(s);
}

// Whitespace-separated tokens, the way std::istream >> reads them.
struct Scanner
{
    const char *begin;
    const char *p;
    const char *end;

    qint64 offset() const { return p - begin; }
    qint64 remaining() const { return end - p; }
    void skipSpace()
    {
        while (p < end && isSpace(*p))
            ++p;
    }
    bool next(std::string_view *token)
    {
        skipSpace();
        if (p >= end)
            return false;
        const char *start = p;
        while (p < end && !isSpace(*p))
            ++p;
        *token = std::string_view(start, static_cast<size_t>(p - start));
        return true;
    }
    void skipLine()
    {
        const void *nl = std::memchr(p, '\n', static_cast<size_t>(end - p));
        p = nl ? static_cast<const char *>(nl) + 1 : end;
    }
    std::string_view line()
    {
        const char *start = p;
        skipLine();
        const char *stop = p;
        while (stop > start && (stop[-1] == '\n' || stop[-1] == '\r'))
            --stop;
        return std::string_view(start, static_cast<size_t>(stop - start));
    }
};

// A float as std::istream >> float accepts it (strtof rules without "nan"/"inf", in range).
inline bool isReadableFloat(std::string_view t)
{
    if (t.empty())
        return false;
    if (t.front() == '+')
        t.remove_prefix(1);
    if (t.empty() || !(std::isdigit(static_cast<unsigned char>(t.front())) || t.front() == '-' ||
                       t.front() == '.'))
        return false;
    float value = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    return ec == std::errc() && ptr == t.data() + t.size();
}

inline bool parseUnsigned(std::string_view t, quint64 *value, quint64 max)
{
    if (!t.empty() && t.front() == '+')
        t.remove_prefix(1);
    if (t.empty())
        return false;
    quint64 v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size() || v > max)
        return false;
    *value = v;
    return true;
}

struct Failure
{
    QString *reason;
    qint64 *offset;
    bool operator()(const QString &text, qint64 at = -1) const
    {
        *reason = text;
        *offset = at;
        return false;
    }
};

enum class Record { Vertex, Face, Other };

inline QString endsEarly(Record what, qint64 index, qint64 declared)
{
    switch (what) {
    case Record::Vertex:
        return QCoreApplication::translate(
                   "OpenMeshFormat",
                   "the file ends in vertex %1 of the %2 its header declares (truncated?)")
            .arg(index)
            .arg(declared);
    case Record::Face:
        return QCoreApplication::translate(
                   "OpenMeshFormat",
                   "the file ends in face %1 of the %2 its header declares (truncated?)")
            .arg(index)
            .arg(declared);
    case Record::Other:
        break;
    }
    return QCoreApplication::translate(
               "OpenMeshFormat",
               "the file ends in record %1 of the %2 its header declares (truncated?)")
        .arg(index)
        .arg(declared);
}

inline QString notANumber(Record what, qint64 index, std::string_view token)
{
    switch (what) {
    case Record::Vertex:
        return QCoreApplication::translate("OpenMeshFormat", "vertex %1: %2 is not a number")
            .arg(index)
            .arg(quoted(token));
    case Record::Face:
        return QCoreApplication::translate("OpenMeshFormat", "face %1: %2 is not a number")
            .arg(index)
            .arg(quoted(token));
    case Record::Other:
        break;
    }
    return QCoreApplication::translate("OpenMeshFormat", "record %1: %2 is not a number")
        .arg(index)
        .arg(quoted(token));
}

/// OFF and PLY checks (openmeshheaderprecheck.cpp): header counts, every record, numbers.
bool checkOff(const char *data, qint64 size, OpenMeshFileInfo *info, const Failure &fail);
bool checkPly(const char *data, qint64 size, OpenMeshFileInfo *info, const Failure &fail);

} // namespace marionette::openmeshscan
