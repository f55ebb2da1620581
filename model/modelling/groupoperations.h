#pragma once

#include "mesheditresult.h"

#include <span>

namespace marionette {

struct DocumentContent;

/// MS3D group flag: the group is hidden in the editor (MilkShape's eye button).
inline constexpr std::uint8_t kGroupHidden = 2;

/// Faces of group `group`, ascending (what "select group" selects).
std::vector<int> facesOfGroup(const DocumentContent &content, int group);

/// MilkShape's Regroup: the selected faces leave their groups for a new one, named `name`
/// (or "Regroup01", …), with the material their groups share (none when they differ). Groups
/// left without faces are deleted. The result selects the faces and names the new group.
MeshEditResult regroupFaces(const DocumentContent &content, std::span<const int> faces,
                            const QString &name = {});
/// Splits a group into its connected parts (triangles joined through shared vertices): the
/// largest part keeps the group, each other part gets a copy of its settings as "name_2",
/// "name_3", …. Refused for a group in one piece.
MeshEditResult splitGroup(const DocumentContent &content, int group);
/// Copies a group (its faces with their own copies of the vertices, weights included) into a
/// new group named after it. The result selects the copies.
MeshEditResult duplicateGroup(const DocumentContent &content, int group);
/// Deletes a group with its faces and the vertices only they used.
MeshEditResult deleteGroup(const DocumentContent &content, int group);
/// Renames a group; refused with ms3dNameProblem()'s message when MS3D cannot store the name.
MeshEditResult renameGroup(const DocumentContent &content, int group, const QString &name);
/// Sets a group's comment (MS3D 1.8 group comment); refused for characters beyond Latin-1.
MeshEditResult setGroupComment(const DocumentContent &content, int group, const QString &comment);
/// Hides or shows a group (its MS3D flag, kept in the file).
MeshEditResult setGroupHidden(const DocumentContent &content, int group, bool hidden);
/// Gives a group material `material` (-1: none).
MeshEditResult assignMaterial(const DocumentContent &content, int group, int material);

/// Why `text` cannot be an MS3D comment (translated), empty when it can.
QString ms3dCommentProblem(const QString &text);

} // namespace marionette
