#pragma once

// Test helper shared by the tst_ms3d* suites: builds small .ms3d files byte by byte, directly
// from the format doc's tables and independently of Ms3dWriter, so the reader is checked
// against an encoding it did not produce. Every interesting field's offset is recorded by
// name so that the damaged-file corpus can patch exactly that field.

#include <QByteArray>
#include <QHash>
#include <QString>
#include <QtEndian>

#include <cstring>

namespace ms3dtest {

/// Appends little-endian fields and remembers named offsets.
struct Bytes
{
    QByteArray data;
    QHash<QString, qint64> at;

    void mark(const QString &name) { at.insert(name, data.size()); }
    void u8(int v) { data.append(char(quint8(v))); }
    void s8(int v) { data.append(char(qint8(v))); }
    void u16(int v)
    {
        char b[2];
        qToLittleEndian(quint16(v), b);
        data.append(b, 2);
    }
    void s32(qint32 v)
    {
        char b[4];
        qToLittleEndian(v, b);
        data.append(b, 4);
    }
    void u32(quint32 v)
    {
        char b[4];
        qToLittleEndian(v, b);
        data.append(b, 4);
    }
    void f32(float v)
    {
        quint32 bits;
        std::memcpy(&bits, &v, 4);
        u32(bits);
    }
    /// A char[n] field: the text (cut to n bytes), NUL padding.
    void str(const QByteArray &text, int n)
    {
        QByteArray field = text.left(n);
        field.append(QByteArray(n - field.size(), '\0'));
        data.append(field);
    }
};

/// Where a tiny file stops.
enum class Ending {
    AfterJoints,
    AfterComments,
    AfterVertexExtra,
    AfterJointExtra,
    AfterModelExtra
};

/// Content switches of the tiny model.
struct TinySpec
{
    int version = 4;
    Ending ending = Ending::AfterModelExtra;
    int vertexExtraSubVersion = 2;
    bool comments = true;         ///< one comment of each of the four kinds
    bool scale255Weights = false; ///< sub-version 1 weights summing over 100 (0..255 scale)
    QByteArray trailing;          ///< bytes appended after the last block
    bool name32 = false;          ///< joint 1's name fills its 32-byte field (no NUL)
};

/// Expected content of the tiny model (what a reader must report).
namespace tiny {
constexpr int V = 4, T = 2, G = 1, M = 1, J = 2;
constexpr float fps = 25.0f, currentTime = 3.0f;
constexpr int totalFrames = 40;
constexpr float positions[V][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.5f}};
constexpr int boneIds[V] = {-1, 0, 1, 0};
constexpr int triangles[T][3] = {{0, 1, 2}, {0, 2, 3}};
inline const QByteArray groupName = "body";
inline const QByteArray materialName = "skin";
inline const QByteArray texture = ".\\skin.png";
inline const QByteArray jointNames[J] = {"root", "arm"};
inline const QByteArray longJointName = "arm_with_a_name_of_32_characters"; // 32 bytes
inline const QByteArray modelComment = QByteArray("model\0comment", 13);
} // namespace tiny

/// A small, valid file with every feature selected by spec. Names of marked offsets:
/// "vertices", "triangles", "groups", "materials", "keyframer", "joints", "comments",
/// "vertex extra", "joint extra", "model extra" (section starts) and single fields such as
/// "vertex 0 position", "triangle 0 index 0", "triangle 0 group", "group 0 triangle 0",
/// "group 0 material", "vertex 1 bone", "joint 1 parent", "joint 0 rotation key 0 time", ...
inline Bytes buildTiny(const TinySpec &spec = {})
{
    using namespace tiny;
    Bytes b;
    b.mark("header");
    b.data.append("MS3D000000", 10);
    b.mark("version");
    b.s32(spec.version);

    b.mark("vertices");
    b.u16(V);
    const int references[V] = {2, 1, 2, 1};
    for (int i = 0; i < V; ++i) {
        b.u8(i == 3 ? 2 : 0); // vertex 3 hidden
        b.mark(QStringLiteral("vertex %1 position").arg(i));
        for (float c : positions[i])
            b.f32(c);
        b.mark(QStringLiteral("vertex %1 bone").arg(i));
        b.s8(boneIds[i]);
        b.u8(references[i]);
    }

    b.mark("triangles");
    b.u16(T);
    for (int t = 0; t < T; ++t) {
        b.u16(t == 1 ? 2 : 1);
        for (int k = 0; k < 3; ++k) {
            b.mark(QStringLiteral("triangle %1 index %2").arg(t).arg(k));
            b.u16(triangles[t][k]);
        }
        b.mark(QStringLiteral("triangle %1 normal").arg(t));
        for (int k = 0; k < 3; ++k) {
            b.f32(0);
            b.f32(0);
            b.f32(1);
        }
        b.mark(QStringLiteral("triangle %1 s").arg(t));
        for (int k = 0; k < 3; ++k)
            b.f32(0.25f * k);
        b.mark(QStringLiteral("triangle %1 t").arg(t));
        for (int k = 0; k < 3; ++k)
            b.f32(-0.5f * k);
        b.u8(t + 1);
        b.mark(QStringLiteral("triangle %1 group").arg(t));
        b.u8(0);
    }

    b.mark("groups");
    b.u16(G);
    b.u8(0);
    b.str(groupName, 32);
    b.mark("group 0 count");
    b.u16(3); // the triangle list exactly as stored: it repeats triangle 1
    for (int k = 0; k < 3; ++k) {
        b.mark(QStringLiteral("group 0 triangle %1").arg(k));
        b.u16(k == 0 ? 0 : 1);
    }
    b.mark("group 0 material");
    b.s8(0);

    b.mark("materials");
    b.u16(M);
    b.str(materialName, 32);
    b.mark("material 0 ambient");
    for (int k = 0; k < 16; ++k)
        b.f32(0.1f * (k % 4));
    b.f32(32);    // shininess
    b.f32(0.95f); // transparency
    b.u8(0x60);
    b.str(texture, 128);
    b.str("", 128);

    b.mark("keyframer");
    b.f32(fps);
    b.f32(currentTime);
    b.s32(totalFrames);

    b.mark("joints");
    b.u16(J);
    for (int j = 0; j < J; ++j) {
        b.u8(j == 0 ? 8 : 16);
        b.str(j == 1 && spec.name32 ? longJointName : jointNames[j], 32);
        b.mark(QStringLiteral("joint %1 parent").arg(j));
        b.str(j == 0 ? QByteArray() : jointNames[0], 32);
        b.mark(QStringLiteral("joint %1 rotation").arg(j));
        b.f32(0.5f * j);
        b.f32(0);
        b.f32(0);
        b.f32(0);
        b.f32(1.0f * j);
        b.f32(0);
        const int rotationKeys = j == 0 ? 2 : 1;
        const int translationKeys = j == 0 ? 1 : 0;
        b.mark(QStringLiteral("joint %1 key counts").arg(j));
        b.u16(rotationKeys);
        b.u16(translationKeys);
        for (int k = 0; k < rotationKeys; ++k) {
            b.mark(QStringLiteral("joint %1 rotation key %2 time").arg(j).arg(k));
            b.f32((k + 1) / fps);
            b.mark(QStringLiteral("joint %1 rotation key %2 value").arg(j).arg(k));
            b.f32(0.1f * k);
            b.f32(0.2f);
            b.f32(-0.3f);
        }
        for (int k = 0; k < translationKeys; ++k) {
            b.mark(QStringLiteral("joint %1 translation key %2 time").arg(j).arg(k));
            b.f32((k + 1) / fps);
            b.mark(QStringLiteral("joint %1 translation key %2 value").arg(j).arg(k));
            b.f32(0);
            b.f32(0.5f);
            b.f32(0);
        }
    }
    if (spec.ending == Ending::AfterJoints) {
        b.data.append(spec.trailing);
        return b;
    }

    b.mark("comments");
    b.s32(1);
    const char *kinds[3] = {"group", "material", "joint"};
    for (int kind = 0; kind < 3; ++kind) {
        b.mark(QStringLiteral("%1 comment count").arg(QLatin1String(kinds[kind])));
        b.s32(spec.comments ? 1 : 0);
        if (!spec.comments)
            continue;
        b.mark(QStringLiteral("%1 comment index").arg(QLatin1String(kinds[kind])));
        b.s32(kind == 2 ? 1 : 0);
        const QByteArray text = QByteArray(kinds[kind]) + " comment";
        b.mark(QStringLiteral("%1 comment length").arg(QLatin1String(kinds[kind])));
        b.s32(text.size());
        b.data.append(text);
    }
    b.mark("model comment flag");
    b.s32(spec.comments ? 1 : 0);
    if (spec.comments) {
        b.mark("model comment length");
        b.s32(modelComment.size());
        b.data.append(modelComment);
    }
    if (spec.ending == Ending::AfterComments) {
        b.data.append(spec.trailing);
        return b;
    }

    b.mark("vertex extra");
    b.s32(spec.vertexExtraSubVersion);
    for (int i = 0; i < V; ++i) {
        b.mark(QStringLiteral("vertex extra %1").arg(i));
        // vertex 1: (0,0,0) legacy; vertex 2: two bones 70/30; vertex 3: four bones
        // 40/30/20 + implied 10; vertex 0: unskinned (boneId -1).
        const int ids[V][3] = {{-1, -1, -1}, {-1, -1, -1}, {0, -1, -1}, {1, 1, 0}};
        int w[V][3] = {{0, 0, 0}, {0, 0, 0}, {70, 30, 0}, {40, 30, 20}};
        if (spec.scale255Weights) {
            w[2][0] = 178; // 178 + 77 = 255: a 0..255 scale file
            w[2][1] = 77;
            w[3][0] = 102;
            w[3][1] = 77;
            w[3][2] = 51; // implied 4th: 25
        }
        for (int k = 0; k < 3; ++k)
            b.s8(ids[i][k]);
        for (int k = 0; k < 3; ++k)
            b.u8(w[i][k]);
        if (spec.vertexExtraSubVersion >= 2)
            b.u32(0xDEADBEEFu); // garbage, as some writers leave there
        if (spec.vertexExtraSubVersion >= 3)
            b.u32(0x3F800000u);
    }
    if (spec.ending == Ending::AfterVertexExtra) {
        b.data.append(spec.trailing);
        return b;
    }

    b.mark("joint extra");
    b.s32(1);
    for (int j = 0; j < J; ++j) {
        b.mark(QStringLiteral("joint extra %1").arg(j));
        b.f32(1.0f);
        b.f32(0.5f * j);
        b.f32(0.25f);
    }
    if (spec.ending == Ending::AfterJointExtra) {
        b.data.append(spec.trailing);
        return b;
    }

    b.mark("model extra");
    b.s32(1);
    b.mark("model extra joint size");
    b.f32(0.25f);
    b.s32(2);
    b.mark("model extra alpha ref");
    b.f32(0.75f);
    b.data.append(spec.trailing);
    return b;
}

/// Overwrites 4 bytes at offset with a little-endian value.
inline void patch32(QByteArray *data, qint64 offset, quint32 value)
{
    char b[4];
    qToLittleEndian(value, b);
    std::memcpy(data->data() + offset, b, 4);
}

inline void patch16(QByteArray *data, qint64 offset, quint16 value)
{
    char b[2];
    qToLittleEndian(value, b);
    std::memcpy(data->data() + offset, b, 2);
}

} // namespace ms3dtest
