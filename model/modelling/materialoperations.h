#pragma once

#include "mesheditresult.h"

namespace marionette {

struct DocumentContent;

/// Which image of a material.
enum class TextureSlot { Texture, AlphaMap };

/// Longest texture or alpha-map path an MS3D file holds (char[128] with its NUL).
inline constexpr int kMaxMs3dTexturePathLength = 127;

/// Adds a material with MilkShape's defaults, named `name` (or "Material01", …). The result
/// names it (MeshEditResult::material).
MeshEditResult addMaterial(const DocumentContent &content, const QString &name = {});
/// Renames a material; refused with ms3dNameProblem()'s message when MS3D cannot store it.
MeshEditResult renameMaterial(const DocumentContent &content, int material, const QString &name);
/// Deletes a material: groups that used it have none afterwards, later materials move down
/// one index (the groups follow).
MeshEditResult deleteMaterial(const DocumentContent &content, int material);
/// Sets everything of a material at once (colours, shininess, transparency, mode, paths,
/// comment, name), as a materials panel edits it. Refused, saying which value, when a changed
/// value is a colour outside 0..1, shininess outside 0..128, transparency (opacity) outside
/// 0..1, not finite, or a name, path or comment MS3D cannot store.
MeshEditResult setMaterial(const DocumentContent &content, int material, const Material &values);
/// Sets a material's texture or alpha map to `imageFile` (empty: none), stored relative to the
/// project's folder (storedTexturePath()). Refused when the stored path is beyond MS3D's 127
/// Latin-1 characters, saying how to fix it.
MeshEditResult setMaterialTexture(const DocumentContent &content, int material, TextureSlot slot,
                                  const QString &imageFile, const QString &projectPath);

/// Why `values` cannot be stored as an MS3D material (translated), empty when it can. With
/// `old`, only the fields that differ from it are judged (what setMaterial() does).
QString materialProblem(const Material &values, const Material *old = nullptr);

} // namespace marionette
