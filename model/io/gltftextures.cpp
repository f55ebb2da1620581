#include "gltftextures.h"

#include "model/material.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QUrl>

#include <algorithm>
#include <cmath>

namespace marionette {
namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(GltfFormat)
};

// A texture bigger than this is not read into the file (no real texture is near it).
constexpr qint64 kMaxTextureBytes = 256ll * 1024 * 1024;

/// "image/png" or "image/jpeg" when `bytes` are a PNG or a JPEG file, else empty.
std::string mimeTypeOf(const QByteArray &bytes)
{
    if (bytes.startsWith("\x89PNG\r\n\x1a\n"))
        return "image/png";
    if (bytes.startsWith("\xff\xd8\xff"))
        return "image/jpeg";
    return {};
}

} // namespace

double roughnessFromShininess(float shininess)
{
    const double n = std::isfinite(shininess) ? std::clamp(double(shininess), 0.0, 128.0) : 0.0;
    return std::sqrt(std::sqrt(2.0 / (n + 2.0)));
}

float shininessFromRoughness(double roughness)
{
    const double r = std::isfinite(roughness) ? std::clamp(roughness, 0.0, 1.0) : 1.0;
    const double alpha2 = r * r * r * r;
    if (alpha2 <= 2.0 / 130.0)
        return 128.0f;
    return static_cast<float>(std::clamp(2.0 / alpha2 - 2.0, 0.0, 128.0));
}

QString findTextureFile(const QString &texturePath, const QString &directory)
{
    if (texturePath.isEmpty())
        return {};
    QString path = texturePath;
    path.replace(QLatin1Char('\\'), QLatin1Char('/'));
    const QFileInfo given(path);
    if (given.isAbsolute() && given.isFile())
        return given.absoluteFilePath();
    if (directory.isEmpty())
        return {};
    const QDir dir(directory);
    if (!given.isAbsolute() && QFileInfo(dir.filePath(path)).isFile())
        return QFileInfo(dir.filePath(path)).absoluteFilePath();
    // The bare file name, in the project's folder or a textures folder beside it, in any case;
    // then the same name with another image extension (textures converted after the model was
    // made: "hair.tga" shipped as "hair.png").
    const QString name = path.section(QLatin1Char('/'), -1);
    const QString base = QFileInfo(name).completeBaseName();
    const QStringList folders{dir.absolutePath(), dir.filePath(QStringLiteral("textures")),
                              dir.filePath(QStringLiteral("Textures"))};
    for (int pass = 0; pass < 2; ++pass) {
        for (const QString &folder : folders) {
            const QFileInfoList entries = QDir(folder).entryInfoList(QDir::Files);
            for (const QFileInfo &entry : entries) {
                const bool match =
                    pass == 0 ? entry.fileName().compare(name, Qt::CaseInsensitive) == 0
                              : entry.completeBaseName().compare(base, Qt::CaseInsensitive) == 0 &&
                                    QStringList{QStringLiteral("png"), QStringLiteral("jpg"),
                                                QStringLiteral("jpeg"), QStringLiteral("bmp"),
                                                QStringLiteral("tga")}
                                        .contains(entry.suffix().toLower());
                if (match)
                    return entry.absoluteFilePath();
            }
        }
    }
    return {};
}

GltfTextureWriter::GltfTextureWriter(bool embed, QString textureDirectory, QString outputDirectory)
    : m_embed(embed), m_textureDirectory(std::move(textureDirectory)),
      m_outputDirectory(std::move(outputDirectory))
{}

int GltfTextureWriter::texture(const Material &material, tinygltf::Model *model,
                               const std::function<int(const QByteArray &)> &addView,
                               QStringList *warnings)
{
    if (material.texture.isEmpty())
        return -1;
    auto warn = [&](const QString &message) {
        if (warnings)
            warnings->append(message);
        return -1;
    };
    const QString file = findTextureFile(material.texture, m_textureDirectory);
    if (file.isEmpty()) {
        if (m_missing.contains(material.texture))
            return -1;
        m_missing.insert(material.texture);
        return warn(Text::tr("material '%1': texture '%2' not found; written without it")
                        .arg(material.name, material.texture));
    }
    if (const auto it = m_textureOfFile.constFind(file); it != m_textureOfFile.cend())
        return *it;

    QFile f(file);
    if (f.size() > kMaxTextureBytes || !f.open(QIODevice::ReadOnly))
        return warn(Text::tr("material '%1': texture '%2' cannot be read; written without it")
                        .arg(material.name, file));
    QByteArray bytes = f.readAll();
    std::string mime = mimeTypeOf(bytes);
    tinygltf::Image image;
    image.name = QFileInfo(file).completeBaseName().toStdString();
    if (mime.empty()) {
        // glTF allows PNG and JPEG only: anything Qt reads (BMP, TGA, ...) becomes a PNG.
        const QImage decoded = QImage::fromData(bytes);
        if (decoded.isNull())
            return warn(Text::tr("material '%1': texture '%2' is not an image Qt can read; written "
                                 "without it")
                            .arg(material.name, file));
        bytes.clear();
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        decoded.save(&buffer, "PNG");
        mime = "image/png";
        if (warnings)
            warnings->append(
                Text::tr("material '%1': texture '%2' converted to PNG (glTF allows only "
                         "PNG and JPEG)")
                    .arg(material.name, QFileInfo(file).fileName()));
        image.bufferView = addView(bytes);
        image.mimeType = mime;
    } else if (m_embed) {
        image.bufferView = addView(bytes);
        image.mimeType = mime;
    } else {
        const QString relative = QDir(m_outputDirectory).relativeFilePath(file);
        image.uri = QUrl::toPercentEncoding(relative, "/").toStdString();
    }
    model->images.push_back(std::move(image));
    if (model->samplers.empty())
        model->samplers.emplace_back(); // glTF's defaults: linear filtering, repeat
    tinygltf::Texture texture;
    texture.source = static_cast<int>(model->images.size()) - 1;
    texture.sampler = 0;
    model->textures.push_back(texture);
    const int index = static_cast<int>(model->textures.size()) - 1;
    m_textureOfFile.insert(file, index);
    return index;
}

} // namespace marionette
