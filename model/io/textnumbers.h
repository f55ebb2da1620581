#pragma once

// Internal to Marionette's own text readers (objparser, mtlparser, stltextparser): tokens of a
// line and numbers checked exactly (not a number, out of range, NaN and infinity are refused;
// std::from_chars, which needs no locale and is the fastest parser the standard library has).

#include <QCoreApplication>
#include <QString>

#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>

namespace marionette::textnumbers {

inline bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// Whitespace-separated tokens of one line (no '\n' inside).
struct Tokens
{
    const char *p;
    const char *end;

    bool next(std::string_view *token)
    {
        while (p < end && isBlank(*p))
            ++p;
        if (p >= end)
            return false;
        const char *start = p;
        while (p < end && !isBlank(*p))
            ++p;
        *token = std::string_view(start, static_cast<size_t>(p - start));
        return true;
    }
    /// The rest of the line without surrounding blanks.
    std::string_view rest()
    {
        while (p < end && isBlank(*p))
            ++p;
        const char *stop = end;
        while (stop > p && isBlank(stop[-1]))
            --stop;
        const std::string_view text(p, static_cast<size_t>(stop - p));
        p = end;
        return text;
    }
};

enum class Number { Ok, NotANumber, OutOfRange };

/// A finite float written in decimal (an optional sign, digits, point, exponent).
inline Number parseFloat(std::string_view t, float *out)
{
    if (!t.empty() && t.front() == '+')
        t.remove_prefix(1);
    if (t.empty() ||
        !(t.front() == '-' || t.front() == '.' || (t.front() >= '0' && t.front() <= '9')))
        return Number::NotANumber; // also refuses "nan", "inf", "infinity"
    double value = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec == std::errc::result_out_of_range)
        return Number::OutOfRange;
    if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(value))
        return Number::NotANumber;
    if (std::abs(value) > double(std::numeric_limits<float>::max()))
        return Number::OutOfRange;
    *out = static_cast<float>(value);
    return Number::Ok;
}

/// A whole number with an optional sign, within ±2^31 - 1.
inline Number parseInt(std::string_view t, int *out)
{
    if (!t.empty() && t.front() == '+')
        t.remove_prefix(1);
    long long value = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec == std::errc::result_out_of_range)
        return Number::OutOfRange;
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size())
        return Number::NotANumber;
    if (value > std::numeric_limits<int>::max() || value < -std::numeric_limits<int>::max())
        return Number::OutOfRange;
    *out = static_cast<int>(value);
    return Number::Ok;
}

/// "“text”", at most 40 characters, bytes that are not printable ASCII as \xNN.
inline QString quotedToken(std::string_view text)
{
    QString s;
    for (size_t i = 0; i < std::min<size_t>(text.size(), 40); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7f)
            s += QChar(c);
        else
            s += QStringLiteral("\\x%1").arg(c, 2, 16, QLatin1Char('0'));
    }
    if (text.size() > 40)
        s += QStringLiteral("…");
    return QStringLiteral("“%1”").arg(s);
}

/// "line N: “x” is not a number" / "... is out of range".
inline QString numberProblem(qint64 line, std::string_view token, Number status)
{
    if (status == Number::OutOfRange)
        return QCoreApplication::translate("OpenMeshFormat", "line %1: %2 is out of range")
            .arg(line)
            .arg(quotedToken(token));
    return QCoreApplication::translate("OpenMeshFormat", "line %1: %2 is not a number")
        .arg(line)
        .arg(quotedToken(token));
}

} // namespace marionette::textnumbers
