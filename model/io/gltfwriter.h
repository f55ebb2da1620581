#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace marionette {

struct DocumentContent;

/// How writeGltf() lays out its output.
struct GltfWriteOptions
{
    /// .glb (one binary file, textures embedded) or .gltf (JSON + a .bin, textures referenced).
    bool binary = true;
    /// Skeleton nodes in the joints' current pose instead of the rest pose (the mesh stays in
    /// its bind pose: the skin poses it).
    bool posed = false;
    /// Folder that relative texture paths of materials are found in (the project's folder).
    QString textureDirectory;
    /// .gltf: the folder the .gltf is written to (texture URIs are relative to it) and the name
    /// of its buffer file.
    QString outputDirectory;
    QString binFileName;
};

/// The bytes to write: `main` is the .glb or the .gltf JSON; `bin` is the .gltf's buffer file
/// (empty for .glb).
struct GltfOutput
{
    QByteArray main;
    QByteArray bin;
};

/// Document content → glTF 2.0 (docs/interchange.md): the mesh split per corner into one
/// primitive per group with normals, UVs, JOINTS_0/WEIGHTS_0 (summing to 1); the skeleton as
/// nodes (rest or current pose) with inverse bind matrices; materials as PBR
/// metallic-roughness; the MS3D keys as one linear animation; H-Anim names and DOF limits in
/// the joint nodes' extras; and every other project field in the asset's extras.marionette, so
/// that reading the file back gives the same document. False + message when it cannot be
/// written (it never refuses a size MS3D refuses); warnings say what other tools will not see.
bool writeGltf(const DocumentContent &content, const GltfWriteOptions &options, GltfOutput *out,
               QString *problem, QStringList *warnings);

} // namespace marionette
