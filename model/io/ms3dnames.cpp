#include "ms3dnames.h"

#include <QCoreApplication>
#include <QHash>
#include <QSet>

#include <optional>

namespace marionette {
namespace {

// Russian (with Ukrainian and Belarusian letters) after the common passport-style romanisation,
// lower case; upper case letters map to the same text capitalised.
const char *cyrillic(char16_t c)
{
    static const char *const basic[32] = {
        "a", "b", "v", "g", "d", "e",  "zh", "z",  "i",  "y",    "k", "l", "m", "n", "o",  "p",
        "r", "s", "t", "u", "f", "kh", "ts", "ch", "sh", "shch", "",  "y", "",  "e", "yu", "ya"};
    if (c >= 0x0430 && c <= 0x044f)
        return basic[c - 0x0430];
    switch (c) {
    case 0x0451:
        return "yo"; // ё
    case 0x0454:
        return "ye"; // є
    case 0x0456:
        return "i"; // і
    case 0x0457:
        return "yi"; // ї
    case 0x045e:
        return "u"; // ў
    case 0x0491:
        return "g"; // ґ
    default:
        return nullptr;
    }
}

const char *greek(char16_t c)
{
    static const char *const basic[25] = {"a", "v", "g", "d", "e",  "z",  "i", "th", "i",
                                          "k", "l", "m", "n", "x",  "o",  "p", "r",  "s",
                                          "s", "t", "y", "f", "ch", "ps", "o"};
    if (c >= 0x03b1 && c <= 0x03c9)
        return basic[c - 0x03b1];
    return nullptr;
}

// The Latin letters for `c` (possibly none: the hard and soft signs), or nullopt when `c` is
// not Cyrillic or Greek.
std::optional<QString> transliterated(QChar c)
{
    const char16_t u = c.unicode();
    const QChar lower = c.toLower();
    const bool upper = lower != c;
    const char *text = nullptr;
    if (u >= 0x0400 && u <= 0x04ff)
        text = cyrillic(lower.unicode());
    else if (u >= 0x0370 && u <= 0x03ff)
        text = greek(lower.unicode());
    if (!text)
        return std::nullopt;
    QString s = QString::fromLatin1(text);
    if (upper && !s.isEmpty())
        s[0] = s[0].toUpper();
    return s;
}

// What the MS3D writer takes: any Latin-1 byte but NUL (MilkShape's own files use Windows-1252
// bytes such as 0x80, read as U+0080, and they must survive).
bool writable(QChar c)
{
    return c.unicode() >= 0x01 && c.unicode() <= 0xff;
}

// What a name made from foreign text keeps: printable Latin-1.
bool storable(QChar c)
{
    const char16_t u = c.unicode();
    return u >= 0x20 && u <= 0xff && !(u >= 0x7f && u <= 0x9f);
}

} // namespace

bool Ms3dNames::fits(const QString &name)
{
    if (name.size() > kMaxLength)
        return false;
    for (QChar c : name) {
        if (!writable(c))
            return false;
    }
    return true;
}

QString Ms3dNames::safe(const QString &name)
{
    if (fits(name))
        return name;
    QString out;
    for (qsizetype i = 0; i < name.size(); ++i) {
        const QChar c = name[i];
        if (storable(c)) {
            out += c;
            continue;
        }
        if (c.isHighSurrogate() && i + 1 < name.size() && name[i + 1].isLowSurrogate())
            ++i; // one character outside the BMP: one replacement
        if (c.category() == QChar::Mark_NonSpacing)
            continue; // a combining accent on the previous letter
        QString replacement;
        // Accented letters outside Latin-1 keep their base letter (ő → o, ł has none → table).
        const QString decomposed = c.decomposition();
        for (QChar d : decomposed) {
            if (storable(d))
                replacement += d;
        }
        if (replacement.isEmpty()) {
            // An accented Cyrillic or Greek letter: its base letter's transliteration (ώ → o).
            const std::optional<QString> latin =
                transliterated(decomposed.isEmpty() ? c : decomposed.front());
            out += latin ? *latin : QStringLiteral("_");
            continue;
        }
        out += replacement;
    }
    return out.left(kMaxLength);
}

QStringList Ms3dNames::fixed(const QStringList &names, bool unique, QStringList *renamed)
{
    QStringList result;
    result.reserve(names.size());
    for (const QString &name : names)
        result << safe(name);
    if (unique) {
        // Names that were already right keep them; the later repeats are numbered.
        QSet<QString> taken;
        QList<bool> keep(result.size(), false);
        for (qsizetype i = 0; i < result.size(); ++i) {
            if (!taken.contains(result[i])) {
                taken.insert(result[i]);
                keep[i] = true;
            }
        }
        for (qsizetype i = 0; i < result.size(); ++i) {
            if (keep[i])
                continue;
            for (int n = 1;; ++n) {
                const QString suffix = QStringLiteral(".%1").arg(n, 3, 10, QLatin1Char('0'));
                const QString candidate = result[i].left(kMaxLength - suffix.size()) + suffix;
                if (!taken.contains(candidate)) {
                    result[i] = candidate;
                    taken.insert(candidate);
                    break;
                }
            }
        }
    }
    if (renamed) {
        for (qsizetype i = 0; i < names.size(); ++i) {
            if (result[i] != names[i])
                *renamed << QCoreApplication::translate("Ms3dNames", "“%1” → “%2”")
                                .arg(names[i], result[i]);
        }
    }
    return result;
}

} // namespace marionette
