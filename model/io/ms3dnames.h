#pragma once

#include <QString>
#include <QStringList>

namespace marionette {

/// Names as MS3D can store them: at most 31 Latin-1 characters (char[32] fields with a NUL),
/// and for joints unique (MS3D refers to a joint's parent by name).
/// Used by every import so that whatever is read can be saved, and by the "make it fit" step
/// before saving (ms3dfit.h).
class Ms3dNames
{
public:
    static constexpr int kMaxLength = 31;

    /// True when `name` can be written as it is: at most 31 Latin-1 characters, no NUL.
    static bool fits(const QString &name);

    /// `name` made storable: Latin-1 characters stay (é, ü, ß, …), others lose their accents
    /// (ő → o) or are transliterated (Cyrillic and Greek: модель → model), anything else and
    /// control characters become '_'; then it is cut to 31 characters. Unchanged if it fits.
    static QString safe(const QString &name);

    /// Every name made storable (safe()) and, with `unique`, different from the others: a
    /// repeated name gets ".001", ".002", … (cut so the suffix fits), as Blender does. Names
    /// that are already unique and storable are never touched. `*renamed` (may be null) gets
    /// one "“old” → “new”" entry per change.
    static QStringList fixed(const QStringList &names, bool unique, QStringList *renamed);
};

} // namespace marionette
