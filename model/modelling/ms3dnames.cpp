#include "ms3dnames.h"

#include <QCoreApplication>

namespace marionette {

bool isMs3dNameCharacter(QChar c)
{
    const char16_t u = c.unicode();
    return u <= 0xff && u >= 0x20 && !(u >= 0x7f && u <= 0x9f);
}

QString storableMs3dName(const QString &name)
{
    QString out;
    for (QChar c : name) {
        if (isMs3dNameCharacter(c)) {
            out += c;
            continue;
        }
        if (c.category() == QChar::Other_Control || c.category() == QChar::Other_Format)
            continue;
        // "ł" has no decomposition, "ő" decomposes to "o" + accent, "ﬁ" to "fi".
        const QString decomposed = QString(c).normalized(QString::NormalizationForm_KD);
        QString kept;
        for (QChar d : decomposed) {
            if (isMs3dNameCharacter(d))
                kept += d;
        }
        out += kept.isEmpty() ? QStringLiteral("_") : kept;
    }
    return out.left(kMaxMs3dNameLength);
}

QString ms3dNameProblem(const QString &name, Ms3dNameKind kind)
{
    const bool group = kind == Ms3dNameKind::Group;
    if (name.trimmed().isEmpty())
        return group ? QCoreApplication::translate("Modelling", "A group name cannot be empty.")
                     : QCoreApplication::translate("Modelling", "A material name cannot be empty.");
    const QString suggestion = storableMs3dName(name);
    for (QChar c : name) {
        if (isMs3dNameCharacter(c))
            continue;
        const QString shown =
            c.isPrint() ? QString(c)
                        : QStringLiteral("U+%1").arg(c.unicode(), 4, 16, QLatin1Char('0'));
        return group ? QCoreApplication::translate(
                           "Modelling", "The group name '%1' contains '%2', which MS3D files "
                                        "cannot store (they hold Latin-1 letters, digits and "
                                        "signs only). Use '%3' instead.")
                           .arg(name, shown, suggestion)
                     : QCoreApplication::translate(
                           "Modelling", "The material name '%1' contains '%2', which MS3D files "
                                        "cannot store (they hold Latin-1 letters, digits and "
                                        "signs only). Use '%3' instead.")
                           .arg(name, shown, suggestion);
    }
    if (name.size() > kMaxMs3dNameLength)
        return group ? QCoreApplication::translate(
                           "Modelling", "The group name '%1' has %2 characters; MS3D files hold "
                                        "at most %3. Shorten it, for example to '%4'.")
                           .arg(name)
                           .arg(name.size())
                           .arg(kMaxMs3dNameLength)
                           .arg(suggestion)
                     : QCoreApplication::translate(
                           "Modelling", "The material name '%1' has %2 characters; MS3D files "
                                        "hold at most %3. Shorten it, for example to '%4'.")
                           .arg(name)
                           .arg(name.size())
                           .arg(kMaxMs3dNameLength)
                           .arg(suggestion);
    return {};
}

QString uniqueMs3dName(const QStringList &taken, const QString &base)
{
    QString stem = storableMs3dName(base);
    // "Sphere01" continues as "Sphere02", not "Sphere0101".
    while (!stem.isEmpty() && stem.back().isDigit())
        stem.chop(1);
    if (stem.trimmed().isEmpty())
        stem = QStringLiteral("Group");
    for (int n = 1;; ++n) {
        const QString number = QStringLiteral("%1").arg(n, 2, 10, QLatin1Char('0'));
        const QString name = stem.left(kMaxMs3dNameLength - number.size()) + number;
        if (!taken.contains(name))
            return name;
    }
}

} // namespace marionette
