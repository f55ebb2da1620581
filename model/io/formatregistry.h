#pragma once

#include "fileformat.h"

#include <memory>
#include <vector>

namespace marionette {

/// All file formats Marionette knows, registered once at first use (explicit registration: static
/// self-registration would be dropped by the linker from a static library).
class FormatRegistry
{
public:
    static const FormatRegistry &instance();

    const std::vector<std::unique_ptr<FileFormat>> &formats() const { return m_formats; }
    /// The format whose extension matches `path` and that has `capability`, or nullptr.
    const FileFormat *formatForPath(const QString &path, FileFormat::Capability capability) const;
    const FileFormat *formatById(const QString &id) const;
    /// QFileDialog filters of the formats with `capability`, an "all supported" filter first.
    QStringList nameFilters(FileFormat::Capability capability) const;

    /// Reads any supported file (by extension); error "unsupported format" otherwise.
    static bool readFile(const QString &path, DocumentContent *out, IoError *error,
                         QStringList *warnings, const ReadOptions &options = {});
    /// Writes any supported file (by extension).
    static bool writeFile(const QString &path, const DocumentContent &content,
                          const WriteOptions &options, IoError *error, QStringList *warnings);

private:
    FormatRegistry();
    std::vector<std::unique_ptr<FileFormat>> m_formats;
};

/// Defined by the format implementations (ms3dformat.cpp, openmeshformat.cpp, gltfformat.cpp,
/// x3dformat.cpp, bvhformat.cpp); the registry calls them once. Each appends its formats.
void registerMs3dFormats(std::vector<std::unique_ptr<FileFormat>> &formats);
void registerOpenMeshFormats(std::vector<std::unique_ptr<FileFormat>> &formats);
void registerGltfFormats(std::vector<std::unique_ptr<FileFormat>> &formats);
void registerX3dFormats(std::vector<std::unique_ptr<FileFormat>> &formats);
void registerBvhFormats(std::vector<std::unique_ptr<FileFormat>> &formats);

} // namespace marionette
