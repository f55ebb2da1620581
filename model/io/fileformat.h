#pragma once

#include "ioerror.h"

#include <QFlags>
#include <QString>
#include <QStringList>

#include <atomic>
#include <functional>

namespace marionette {

struct DocumentContent;

/// Options a reader honours.
struct ReadOptions
{
    /// Called now and then with 0..100 (may be called from a worker thread).
    std::function<void(int percent)> progress;
    /// Set to true (from any thread) to abandon the read; the reader then fails with "cancelled".
    const std::atomic<bool> *cancel = nullptr;
    /// Where a reader says what it did as a normal step of importing (polygons split into
    /// triangles, names made MS3D-safe, a material library that is missing): things to show in
    /// a status bar or an import report, not in a dialog. Null: not wanted. Warnings (the
    /// `warnings` list of read()) are kept for data that was lost or changed.
    QStringList *notes = nullptr;
};

/// Options a writer honours.
struct WriteOptions
{
    /// MS3D: write what every MS3D reader accepts (no comment block; Assimp refuses comments).
    bool compatible = false;
    /// Mesh formats: write the skinned mesh in the current preview pose instead of the rest pose.
    /// glTF, X3D: the skeleton in the current pose (the mesh stays in its bind pose); BVH: the
    /// pose as the motion when there are no keys.
    bool posed = false;
    /// Folder that materials' relative texture paths are found in (the project's folder);
    /// empty = the folder written to.
    QString sourceDirectory;
};

/// One file format (Tiled's FileFormat): capabilities, names, read into a DocumentContent, write
/// one. Readers never touch `*out` unless they succeed, so a failed load changes nothing.
class FileFormat
{
public:
    enum Capability {
        Read = 1,
        Write = 2,
        /// Holds a whole project (rig, weights, limits, sketches), not just a mesh.
        Project = 4,
        /// Writes the skeleton (with the skin weights when the format has a mesh).
        Skeleton = 8,
        /// Writes the keyframe animation.
        Motion = 16,
        /// Writes no mesh at all (motion formats such as BVH).
        NoMesh = 32,
    };
    Q_DECLARE_FLAGS(Capabilities, Capability)

    virtual ~FileFormat() = default;

    /// Short stable id: "ms3d", "obj", "off", "ply", "stl", "om", "glb", "gltf", "x3d", "bvh".
    virtual QString id() const = 0;
    /// Translated name for file dialogs, e.g. "MilkShape 3D".
    virtual QString displayName() const = 0;
    /// Lower-case extensions without dot.
    virtual QStringList extensions() const = 0;
    virtual Capabilities capabilities() const = 0;

    /// Reads `path` into `*out` (left untouched on failure). Warnings are things the user should
    /// know that did not stop the read (faces kept with duplicated corners, a broken sketch, ...).
    virtual bool read(const QString &path, DocumentContent *out, IoError *error,
                      QStringList *warnings, const ReadOptions &options = {}) const = 0;
    /// Writes `content` to `path` atomically (QSaveFile): on failure the old file is intact.
    virtual bool write(const QString &path, const DocumentContent &content,
                       const WriteOptions &options, IoError *error,
                       QStringList *warnings) const = 0;

    /// "MilkShape 3D (*.ms3d)" for QFileDialog.
    QString nameFilter() const;
    bool can(Capability capability) const { return capabilities().testFlag(capability); }
};

Q_DECLARE_OPERATORS_FOR_FLAGS(FileFormat::Capabilities)

} // namespace marionette
