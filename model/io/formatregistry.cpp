#include "formatregistry.h"

#include "model/documentcontent.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace marionette {

QString FileFormat::nameFilter() const
{
    QStringList patterns;
    for (const QString &ext : extensions())
        patterns << QStringLiteral("*.%1").arg(ext);
    return QStringLiteral("%1 (%2)").arg(displayName(), patterns.join(QLatin1Char(' ')));
}

FormatRegistry::FormatRegistry()
{
    registerMs3dFormats(m_formats);
    registerOpenMeshFormats(m_formats);
    registerGltfFormats(m_formats);
    registerX3dFormats(m_formats);
    registerBvhFormats(m_formats);
}

const FormatRegistry &FormatRegistry::instance()
{
    static const FormatRegistry registry;
    return registry;
}

const FileFormat *FormatRegistry::formatForPath(const QString &path,
                                                FileFormat::Capability capability) const
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    for (const auto &format : m_formats) {
        if (format->can(capability) && format->extensions().contains(suffix))
            return format.get();
    }
    return nullptr;
}

const FileFormat *FormatRegistry::formatById(const QString &id) const
{
    for (const auto &format : m_formats) {
        if (format->id() == id)
            return format.get();
    }
    return nullptr;
}

QStringList FormatRegistry::nameFilters(FileFormat::Capability capability) const
{
    QStringList filters;
    QStringList all;
    for (const auto &format : m_formats) {
        if (!format->can(capability))
            continue;
        filters << format->nameFilter();
        for (const QString &ext : format->extensions())
            all << QStringLiteral("*.%1").arg(ext);
    }
    filters.prepend(QCoreApplication::translate("FormatRegistry", "All supported files (%1)")
                        .arg(all.join(QLatin1Char(' '))));
    return filters;
}

bool FormatRegistry::readFile(const QString &path, DocumentContent *out, IoError *error,
                              QStringList *warnings, const ReadOptions &options)
{
    const FileFormat *format = instance().formatForPath(path, FileFormat::Read);
    if (!format) {
        if (error)
            *error = {path,
                      {},
                      -1,
                      QCoreApplication::translate("FormatRegistry", "unsupported file type '.%1'")
                          .arg(QFileInfo(path).suffix())};
        return false;
    }
    return format->read(path, out, error, warnings, options);
}

bool FormatRegistry::writeFile(const QString &path, const DocumentContent &content,
                               const WriteOptions &options, IoError *error, QStringList *warnings)
{
    const FileFormat *format = instance().formatForPath(path, FileFormat::Write);
    if (!format) {
        if (error)
            *error = {
                path,
                {},
                -1,
                QCoreApplication::translate("FormatRegistry", "cannot write files of type '.%1'")
                    .arg(QFileInfo(path).suffix())};
        return false;
    }
    return format->write(path, content, options, error, warnings);
}

} // namespace marionette
