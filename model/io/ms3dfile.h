#pragma once

// The raw MilkShape 3D (.ms3d) file, section by section, as ../shared/docs/ms3d-format.md
// describes it. This layer knows nothing of the Document: it mirrors the bytes so that a
// read → write round trip keeps every field (except those the format documents as garbage:
// vertex extra `extra`/`extra2` and the padding after the NUL of fixed-size strings).

#include <QByteArray>
#include <QList>

#include <array>
#include <cstdint>

namespace marionette {

/// Limits of the 1.8 format (§5.4): u16 counts, u8 groupIndex, s8 material and bone indices.
namespace Ms3dLimits {
constexpr int MaxVertices = 65534;
constexpr int MaxTriangles = 65534;
constexpr int MaxGroups = 255;
constexpr int MaxMaterials = 128;
constexpr int MaxJoints = 128;
constexpr int MaxKeysPerChannel = 65535; // u16 key counts; the old 216 limit is ignored
constexpr int MaxGroupTriangles = 65535; // u16 per-group triangle count
constexpr int MaxNameLength = 31;        // char[32] fields: 31 bytes + NUL when written
constexpr int MaxPathLength = 127;       // char[128] texture and alpha-map paths
} // namespace Ms3dLimits

/// One 15-byte vertex record.
struct Ms3dVertex
{
    quint8 flags = 0; ///< 1 selected, 2 hidden, 4 selected2 (editor state)
    float position[3] = {0, 0, 0};
    qint8 boneId = -1;         ///< first influence's joint, -1 = none
    quint8 referenceCount = 0; ///< corners using the vertex; the writer recomputes it
    bool operator==(const Ms3dVertex &) const = default;
};

/// One 70-byte triangle record; normals and UVs are per corner.
struct Ms3dTriangle
{
    quint16 flags = 0;
    quint16 vertexIndices[3] = {0, 0, 0};
    float normals[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    float s[3] = {0, 0, 0};
    float t[3] = {0, 0, 0}; ///< origin at the top of the image
    quint8 smoothingGroup = 1;
    quint8 groupIndex = 0;
    bool operator==(const Ms3dTriangle &) const = default;
};

/// A group (mesh): its triangle list is kept exactly as stored, duplicates and order included.
struct Ms3dGroup
{
    quint8 flags = 0;
    QByteArray name; ///< bytes before the first NUL of the 32-byte field
    QList<quint16> triangleIndices;
    qint8 materialIndex = -1; ///< -1 = no material
    bool operator==(const Ms3dGroup &) const = default;
};

/// One 361-byte material record.
struct Ms3dMaterial
{
    QByteArray name;
    float ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
    float diffuse[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    float specular[4] = {0, 0, 0, 1.0f};
    float emissive[4] = {0, 0, 0, 1.0f};
    float shininess = 0;
    float transparency = 1.0f; ///< really opacity: 1 = opaque
    quint8 mode = 0;
    QByteArray texture;  ///< at most 127 bytes when written
    QByteArray alphaMap; ///< at most 127 bytes when written
    bool operator==(const Ms3dMaterial &) const = default;
};

/// The 12-byte keyframer section.
struct Ms3dKeyframer
{
    float fps = 24.0f;
    float currentTime = 1.0f; ///< in practice the editor's current frame
    qint32 totalFrames = 30;
    bool operator==(const Ms3dKeyframer &) const = default;
};

/// A rotation (Euler radians, XYZ) or translation key; time in seconds.
struct Ms3dKey
{
    float time = 0;
    float v[3] = {0, 0, 0};
    bool operator==(const Ms3dKey &) const = default;
};

/// A joint record with its keys. The parent is referenced by name (resolved by ms3dhierarchy).
struct Ms3dJoint
{
    quint8 flags = 0;
    QByteArray name;
    QByteArray parentName;         ///< empty = root; kept even when it matches no joint
    float rotation[3] = {0, 0, 0}; ///< rest rotation, Euler radians, R = Rz·Ry·Rx
    float position[3] = {0, 0, 0}; ///< rest translation relative to the parent
    QList<Ms3dKey> rotationKeys;
    QList<Ms3dKey> translationKeys;
    bool operator==(const Ms3dJoint &) const = default;
};

/// One comment entry: the index of the commented group, material or joint, and the raw text.
struct Ms3dComment
{
    qint32 index = 0;
    QByteArray text;
    bool operator==(const Ms3dComment &) const = default;
};

/// The 1.8 comments block (sub-version 1).
struct Ms3dComments
{
    bool present = false;
    qint32 subVersion = 1;
    QList<Ms3dComment> groupComments;
    QList<Ms3dComment> materialComments;
    QList<Ms3dComment> jointComments;
    bool hasModelComment = false;
    QByteArray modelComment;
    bool operator==(const Ms3dComments &) const = default;
    /// True when the block holds no comment at all (what compatible export writes).
    bool isEmpty() const
    {
        return groupComments.isEmpty() && materialComments.isEmpty() && jointComments.isEmpty() &&
               !hasModelComment;
    }
};

/// One vertex extra record: bones of slots 1..3 and the stored weights of slots 0..2.
struct Ms3dVertexExtraRecord
{
    qint8 boneIds[3] = {-1, -1, -1};
    quint8 weights[3] = {0, 0, 0};
    quint32 extra = 0;  ///< sub-versions 2 and 3; documented garbage, written as 0
    quint32 extra2 = 0; ///< sub-version 3 only; documented garbage, never written
    bool operator==(const Ms3dVertexExtraRecord &) const = default;
};

/// The vertex extra block: sub-version 1 (6-byte records), 2 (10) or 3 (14), as read.
struct Ms3dVertexExtra
{
    bool present = false;
    qint32 subVersion = 2;
    QList<Ms3dVertexExtraRecord> records; ///< one per vertex, same order
    bool operator==(const Ms3dVertexExtra &) const = default;
};

/// The joint extra block (sub-version 1): one display colour per joint.
struct Ms3dJointExtra
{
    bool present = false;
    qint32 subVersion = 1;
    QList<std::array<float, 3>> colors;
    bool operator==(const Ms3dJointExtra &) const = default;
};

/// The model extra block (sub-version 1). transparencyMode is kept as the exact integer.
struct Ms3dModelExtra
{
    bool present = false;
    qint32 subVersion = 1;
    float jointSize = 1.0f;
    qint32 transparencyMode = 0;
    float alphaRef = 0.5f;
    bool operator==(const Ms3dModelExtra &) const = default;
};

/// A whole .ms3d file. The optional blocks are positional: a block can only be present when
/// every block before it is present too (checkMs3dLimits refuses anything else).
struct Ms3dFile
{
    qint32 version = 4;
    QList<Ms3dVertex> vertices;
    QList<Ms3dTriangle> triangles;
    QList<Ms3dGroup> groups;
    QList<Ms3dMaterial> materials;
    Ms3dKeyframer keyframer;
    QList<Ms3dJoint> joints;
    Ms3dComments comments;
    Ms3dVertexExtra vertexExtra;
    Ms3dJointExtra jointExtra;
    Ms3dModelExtra modelExtra;
    /// Bytes the reader could not interpret (a block with an unknown sub-version and
    /// everything after it, or bytes after the model extra block), kept so nothing is lost.
    /// The writer does NOT write them (their meaning, and so their validity after an edit,
    /// is unknown); it says so in its warning list.
    QByteArray unparsedTail;
    qint64 unparsedTailOffset = -1; ///< where unparsedTail started in the file read, or -1

    bool operator==(const Ms3dFile &) const = default;
};

/// Size in bytes of one vertex extra record for a sub-version (6, 10, 14), or 0 if unknown.
int ms3dVertexExtraRecordSize(qint32 subVersion);

/// Byte offset of each joint record in the file this structure serialises to with the
/// layout as read (every section's size follows from its content). Used for error offsets.
QList<qint64> ms3dJointRecordOffsets(const Ms3dFile &file);

} // namespace marionette
