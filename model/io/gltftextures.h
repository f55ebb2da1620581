#pragma once

#include "tinygltf.h"

#include <QByteArray>
#include <QHash>
#include <QSet>
#include <QString>
#include <QStringList>

#include <functional>

namespace marionette {

struct Material;

/// PBR roughness for an MS3D (OpenGL) specular exponent 0..128: Blinn-Phong n ≈ 2/α² − 2 with
/// GGX α = roughness², the usual conversion; 0 → 1 (fully rough).
double roughnessFromShininess(float shininess);
/// The inverse, clamped to MS3D's 0..128.
float shininessFromRoughness(double roughness);

/// Finds a material's texture file the way MS3D readers do (format doc §6.6: the path as given,
/// then relative to the project folder, then its bare file name there or in a textures folder
/// beside it, in any case; '\' and '/' both split), then the same name with another image
/// extension. Empty when there is none.
QString findTextureFile(const QString &texturePath, const QString &directory);

/// Adds the base-colour textures of materials to a glTF model: embedded in the buffer for .glb,
/// referenced by a URI relative to the .gltf for PNG and JPEG files (other formats, which glTF
/// does not allow, are converted to PNG and embedded). A texture used twice is added once.
class GltfTextureWriter
{
public:
    GltfTextureWriter(bool embed, QString textureDirectory, QString outputDirectory);

    /// The texture index for `material`'s texture, -1 when it has none or it cannot be used (a
    /// warning says why). `addView` stores bytes in the buffer and returns the bufferView.
    int texture(const Material &material, tinygltf::Model *model,
                const std::function<int(const QByteArray &)> &addView, QStringList *warnings);

private:
    bool m_embed;
    QString m_textureDirectory;
    QString m_outputDirectory;
    QHash<QString, int> m_textureOfFile;
    QSet<QString> m_missing;
};

} // namespace marionette
