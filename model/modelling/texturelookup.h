#pragma once

#include <QImage>
#include <QString>

namespace marionette {

/// Finds the image file a material's stored texture path stands for, the way users expect
/// from files made on other machines (`C:/work packs/fantasy 1/dwarf/animated/dwarf.jpg`,
/// `Textures\dwarf.jpg`, `Woman4-Remap-texture.tga` shipped as `.png`), in this order:
///  1. the stored path itself, then that path relative to the project's folder;
///  2. its base name beside the project and in the project's `textures/` (or `Textures/`, any
///     case) folder, compared case-insensitively, with `\` read as a separator;
///  3. the same stem with another image extension Qt can read, in the stored path's folder and
///     those same places.
/// `projectPath` is the project file (or its folder); empty for an unsaved project (then only
/// an absolute stored path can be found). Returns the absolute path of a file (never a
/// folder), or an empty string. The material keeps its stored path unchanged.
QString resolveTexturePath(const QString &storedPath, const QString &projectPath);

/// The path to store in a material for `imageFile`: relative to the project's folder (with
/// `/` separators) when the project has a path, else absolute.
QString storedTexturePath(const QString &imageFile, const QString &projectPath);

/// A texture looked up and decoded, or why not.
struct TextureLoad
{
    /// The file found (absolute), empty when none.
    QString path;
    QImage image;
    /// Translated, naming the file: not found, a folder, or not readable as an image.
    QString error;

    bool ok() const { return !image.isNull(); }
};

/// resolveTexturePath() and a QImage decode (progressive JPEG, PNG with alpha, …).
TextureLoad loadTexture(const QString &storedPath, const QString &projectPath);

} // namespace marionette
