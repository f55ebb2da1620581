#include "openmeshformat.h"

#include "formatregistry.h"
#include "openmeshreader.h"
#include "openmeshwriter.h"

#include <QCoreApplication>

namespace marionette {

OpenMeshFormat::OpenMeshFormat(const QString &id) : m_id(id) {}

QString OpenMeshFormat::displayName() const
{
    if (m_id == QLatin1String("obj"))
        return QCoreApplication::translate("OpenMeshFormat", "Wavefront OBJ");
    if (m_id == QLatin1String("off"))
        return QCoreApplication::translate("OpenMeshFormat", "Object File Format (OFF)");
    if (m_id == QLatin1String("ply"))
        return QCoreApplication::translate("OpenMeshFormat", "Stanford PLY");
    if (m_id == QLatin1String("stl"))
        return QCoreApplication::translate("OpenMeshFormat", "STL (stereolithography)");
    return QCoreApplication::translate("OpenMeshFormat", "OpenMesh");
}

QStringList OpenMeshFormat::extensions() const
{
    return {m_id};
}

bool OpenMeshFormat::read(const QString &path, DocumentContent *out, IoError *error,
                          QStringList *warnings, const ReadOptions &options) const
{
    return OpenMeshReader::read(path, m_id, out, error, warnings, options);
}

bool OpenMeshFormat::write(const QString &path, const DocumentContent &content,
                           const WriteOptions &options, IoError *error, QStringList *warnings) const
{
    return OpenMeshWriter::write(path, m_id, content, options, error, warnings);
}

void registerOpenMeshFormats(std::vector<std::unique_ptr<FileFormat>> &formats)
{
    for (const char *id : {"obj", "off", "ply", "stl", "om"})
        formats.push_back(std::make_unique<OpenMeshFormat>(QString::fromLatin1(id)));
}

} // namespace marionette
