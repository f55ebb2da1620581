#pragma once

#include <QString>
#include <QStringList>

namespace marionette {

/// What a checked name belongs to (the messages name it).
enum class Ms3dNameKind { Group, Material };

/// Longest group or material name an MS3D file holds (char[32] with its NUL).
inline constexpr int kMaxMs3dNameLength = 31;

/// True for a character MS3D names can hold: Latin-1 (Marionette writes names as Latin-1),
/// not a control character.
bool isMs3dNameCharacter(QChar c);

/// Why `name` cannot be an MS3D group or material name, saying how to fix it (with a storable
/// suggestion); empty when it can. Empty or blank names are refused too.
QString ms3dNameProblem(const QString &name, Ms3dNameKind kind);

/// `name` made storable: accents outside Latin-1 are dropped (compatibility decomposition),
/// other characters MS3D cannot hold become '_', control characters go, the result is cut to
/// 31 characters. What an imported name can always be renamed to.
QString storableMs3dName(const QString &name);

/// `base` (made storable, without the digits it ends with) followed by the first two-digit
/// number that is not in `taken`, MilkShape's way ("Sphere01", "Sphere02", …), within 31
/// characters.
QString uniqueMs3dName(const QStringList &taken, const QString &base);

} // namespace marionette
