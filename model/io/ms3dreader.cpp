#include "ms3dreader.h"

#include "regularfile.h"

#include "ms3dcursor.h"
#include "ms3dhierarchy.h"

#include <QCoreApplication>
#include <QFile>
#include <QSysInfo>

#include <cstddef>
#include <cstring>
#include <utility>

namespace marionette {

namespace {

// On-disk sizes (format doc §2-§4).
constexpr qint64 HeaderSize = 14;
constexpr qint64 VertexSize = 15;
constexpr qint64 TriangleSize = 70;
constexpr qint64 GroupFixedSize = 36; // flags, name, count, materialIndex
constexpr qint64 MaterialSize = 361;
constexpr qint64 KeyframerSize = 12;
constexpr qint64 JointFixedSize = 93;
constexpr qint64 KeySize = 16;
constexpr qint64 CommentFixedSize = 8; // index + length

QString latin1(const QByteArray &bytes)
{
    return QString::fromLatin1(bytes);
}

/// One read: the cursor, the structure being filled and the first error. A class only so that
/// the sections can share that state; it never outlives readMs3d().
class Reader
{
    Q_DECLARE_TR_FUNCTIONS(Ms3dReader)

public:
    Reader(const QByteArray &bytes, const QString &fileName, QStringList *warnings)
        : m_bytes(bytes), m_c(bytes.constData(), bytes.size()), m_fileName(fileName),
          m_warnings(warnings)
    {}

    bool run()
    {
        return readHeader() && readVertices() && readTriangles() && readGroups() &&
               readMaterials() && readKeyframer() && readJoints() && readExtensions();
    }

    Ms3dFile file;
    IoError error;

private:
    bool fail(const char *section, qint64 offset, const QString &reason)
    {
        error.file = m_fileName;
        error.section = QString::fromLatin1(section);
        error.offset = offset;
        error.reason = reason;
        return false;
    }

    /// Fails with a "truncated" reason unless n bytes remain; what() names the item needed
    /// (a callable, so that the message is only built on failure).
    template <typename What> bool need(const char *section, qint64 n, What what)
    {
        if (m_c.has(n))
            return true;
        return fail(section, m_c.pos(),
                    tr("truncated: %1 needs %2 bytes but only %3 remain")
                        .arg(what())
                        .arg(n)
                        .arg(m_c.remaining()));
    }

    /// Reads a u16 count and checks it against the format's limit and the bytes left.
    /// what is the plural noun of the records, marked with QT_TRANSLATE_NOOP.
    bool readCount(const char *section, int limit, qint64 minRecordSize, const char *what,
                   int *count)
    {
        if (!need(section, 2, [&] { return tr("the count of %1").arg(tr(what)); }))
            return false;
        const qint64 at = m_c.pos();
        const int n = m_c.u16();
        if (n > limit)
            return fail(section, at,
                        tr("%1 %2: MS3D holds at most %3").arg(n).arg(tr(what)).arg(limit));
        if (!m_c.has(n * minRecordSize))
            return fail(section, at,
                        tr("truncated: %1 %2 need at least %3 bytes but only %4 remain")
                            .arg(n)
                            .arg(tr(what))
                            .arg(n * minRecordSize)
                            .arg(m_c.remaining()));
        *count = n;
        return true;
    }

    bool readHeader()
    {
        if (!m_c.has(HeaderSize))
            return fail("header", 0,
                        tr("truncated: the header needs %1 bytes but the file has %2")
                            .arg(HeaderSize)
                            .arg(m_c.size()));
        if (std::memcmp(m_c.ptr(), "MS3D000000", 10) != 0)
            return fail("header", 0, tr("not a MilkShape 3D file (the magic is not MS3D000000)"));
        m_c.skip(10);
        file.version = m_c.s32();
        if (file.version != 3 && file.version != 4)
            return fail("header", 10,
                        tr("unsupported version %1 (3 or 4 expected)").arg(file.version));
        return true;
    }

    bool readVertices()
    {
        int count = 0;
        if (!readCount("vertices", Ms3dLimits::MaxVertices, VertexSize,
                       QT_TRANSLATE_NOOP("Ms3dReader", "vertices"), &count))
            return false;
        m_verticesOffset = m_c.pos();
        file.vertices.reserve(count); // exactly: resize() alone may round the block up
        file.vertices.resize(count);
        Ms3dVertex *v = file.vertices.data();
        for (int i = 0; i < count; ++i) {
            const qint64 at = m_c.pos();
            v[i].flags = m_c.u8();
            if (const int bad = m_c.f32s(v[i].position, 3); bad >= 0)
                return fail("vertices", at + 1 + 4 * bad,
                            tr("vertex %1: the position is not a finite number").arg(i));
            v[i].boneId = m_c.s8();
            v[i].referenceCount = m_c.u8();
        }
        return true;
    }

    bool readTriangles()
    {
        int count = 0;
        if (!readCount("triangles", Ms3dLimits::MaxTriangles, TriangleSize,
                       QT_TRANSLATE_NOOP("Ms3dReader", "triangles"), &count))
            return false;
        m_trianglesOffset = m_c.pos();
        const int vertexCount = int(file.vertices.size());
        file.triangles.reserve(count); // exactly: resize() alone may round the block up
        file.triangles.resize(count);
        Ms3dTriangle *t = file.triangles.data();
        if constexpr (QSysInfo::ByteOrder == QSysInfo::LittleEndian)
            return readTrianglesLittleEndian(t, count, vertexCount);
        for (int i = 0; i < count; ++i) {
            const qint64 at = m_c.pos();
            t[i].flags = m_c.u16();
            for (int k = 0; k < 3; ++k) {
                const quint16 index = m_c.u16();
                if (index >= vertexCount)
                    return fail("triangles", at + 2 + 2 * k,
                                tr("triangle %1: vertex index %2 is out of range (%3 vertices)")
                                    .arg(i)
                                    .arg(index)
                                    .arg(vertexCount));
                t[i].vertexIndices[k] = index;
            }
            if (const int bad = m_c.f32s(&t[i].normals[0][0], 9); bad >= 0)
                return fail("triangles", at + 8 + 4 * bad,
                            tr("triangle %1: a normal is not a finite number").arg(i));
            if (const int bad = m_c.f32s(t[i].s, 3); bad >= 0)
                return fail("triangles", at + 44 + 4 * bad,
                            tr("triangle %1: a texture coordinate is not a finite number").arg(i));
            if (const int bad = m_c.f32s(t[i].t, 3); bad >= 0)
                return fail("triangles", at + 56 + 4 * bad,
                            tr("triangle %1: a texture coordinate is not a finite number").arg(i));
            t[i].smoothingGroup = m_c.u8();
            t[i].groupIndex = m_c.u8();
        }
        return true;
    }

    /// readTriangles() on a little-endian machine, where a record's 15 floats are stored
    /// exactly as Ms3dTriangle holds them (normals, s, t at the file's offsets 8..67): one copy
    /// and one finiteness pass per record instead of field-by-field reads, with the same checks
    /// in the same order, so the same first error. readCount() checked the bytes.
    bool readTrianglesLittleEndian(Ms3dTriangle *t, int count, int vertexCount)
    {
        static_assert(offsetof(Ms3dTriangle, s) == offsetof(Ms3dTriangle, normals) + 36 &&
                      offsetof(Ms3dTriangle, t) == offsetof(Ms3dTriangle, s) + 12);
        const char *records = m_c.ptr();
        for (int i = 0; i < count; ++i) {
            const char *r = records + TriangleSize * i;
            const qint64 at = m_trianglesOffset + TriangleSize * i;
            t[i].flags = qFromLittleEndian<quint16>(r);
            for (int k = 0; k < 3; ++k) {
                const quint16 index = qFromLittleEndian<quint16>(r + 2 + 2 * k);
                if (index >= vertexCount)
                    return fail("triangles", at + 2 + 2 * k,
                                tr("triangle %1: vertex index %2 is out of range (%3 vertices)")
                                    .arg(i)
                                    .arg(index)
                                    .arg(vertexCount));
                t[i].vertexIndices[k] = index;
            }
            std::memcpy(&t[i].normals[0][0], r + 8, 15 * sizeof(float));
            quint32 bits[15];
            std::memcpy(bits, r + 8, sizeof bits);
            quint32 allOnes = 0; // any float whose exponent is all ones (Inf or NaN)?
            for (quint32 b : bits)
                allOnes |= (b & 0x7f800000u) == 0x7f800000u ? 1u : 0u;
            if (allOnes) {
                int bad = 0;
                while ((bits[bad] & 0x7f800000u) != 0x7f800000u)
                    ++bad;
                if (bad < 9)
                    return fail("triangles", at + 8 + 4 * bad,
                                tr("triangle %1: a normal is not a finite number").arg(i));
                return fail("triangles", at + 8 + 4 * bad,
                            tr("triangle %1: a texture coordinate is not a finite number").arg(i));
            }
            t[i].smoothingGroup = quint8(r[68]);
            t[i].groupIndex = quint8(r[69]);
        }
        m_c.skip(TriangleSize * count);
        return true;
    }

    bool readGroups()
    {
        int count = 0;
        if (!readCount("groups", Ms3dLimits::MaxGroups, GroupFixedSize,
                       QT_TRANSLATE_NOOP("Ms3dReader", "groups"), &count))
            return false;
        const int triangleCount = int(file.triangles.size());
        file.groups.resize(count);
        m_materialIndexOffsets.resize(count);
        for (int g = 0; g < count; ++g) {
            Ms3dGroup &group = file.groups[g];
            if (!need("groups", 35, [&] { return tr("group %1").arg(g); }))
                return false;
            group.flags = m_c.u8();
            group.name = m_c.fixedString(32);
            const int n = m_c.u16();
            if (!need("groups", 2 * qint64(n) + 1,
                      [&] { return tr("the %1 triangle indices of group %2").arg(n).arg(g); }))
                return false;
            group.triangleIndices.reserve(n);
            group.triangleIndices.resize(n);
            quint16 *indices = group.triangleIndices.data();
            for (int k = 0; k < n; ++k) {
                const qint64 at = m_c.pos();
                indices[k] = m_c.u16();
                if (indices[k] >= triangleCount)
                    return fail("groups", at,
                                tr("group %1: triangle index %2 is out of range (%3 triangles)")
                                    .arg(g)
                                    .arg(indices[k])
                                    .arg(triangleCount));
            }
            m_materialIndexOffsets[g] = m_c.pos();
            group.materialIndex = m_c.s8();
        }
        // groupIndex could only be checked once the group count was known.
        for (qsizetype i = 0; i < file.triangles.size(); ++i) {
            const int groupIndex = file.triangles[i].groupIndex;
            if (groupIndex >= count)
                return fail("triangles", m_trianglesOffset + TriangleSize * i + 69,
                            tr("triangle %1: group index %2 is out of range (%3 groups)")
                                .arg(i)
                                .arg(groupIndex)
                                .arg(count));
        }
        return true;
    }

    bool readMaterials()
    {
        int count = 0;
        if (!readCount("materials", Ms3dLimits::MaxMaterials, MaterialSize,
                       QT_TRANSLATE_NOOP("Ms3dReader", "materials"), &count))
            return false;
        file.materials.resize(count);
        for (int m = 0; m < count; ++m) {
            Ms3dMaterial &material = file.materials[m];
            const qint64 at = m_c.pos();
            material.name = m_c.fixedString(32);
            // The 18 floats from ambient to transparency are contiguous on disk.
            float values[18];
            if (const int bad = m_c.f32s(values, 18); bad >= 0)
                return fail("materials", at + 32 + 4 * bad,
                            tr("material %1: a colour, shininess or transparency is not a finite "
                               "number")
                                .arg(m));
            std::memcpy(material.ambient, values, sizeof material.ambient);
            std::memcpy(material.diffuse, values + 4, sizeof material.diffuse);
            std::memcpy(material.specular, values + 8, sizeof material.specular);
            std::memcpy(material.emissive, values + 12, sizeof material.emissive);
            material.shininess = values[16];
            material.transparency = values[17];
            material.mode = m_c.u8();
            material.texture = m_c.fixedString(128);
            material.alphaMap = m_c.fixedString(128);
        }
        for (qsizetype g = 0; g < file.groups.size(); ++g) {
            const int materialIndex = file.groups[g].materialIndex;
            if (materialIndex != -1 && (materialIndex < 0 || materialIndex >= count))
                return fail("groups", m_materialIndexOffsets[g],
                            tr("group %1: material index %2 is out of range (%3 materials)")
                                .arg(g)
                                .arg(materialIndex)
                                .arg(count));
        }
        return true;
    }

    bool readKeyframer()
    {
        if (!need("keyframer", KeyframerSize, [&] { return tr("the keyframer section"); }))
            return false;
        const qint64 at = m_c.pos();
        float values[2];
        if (const int bad = m_c.f32s(values, 2); bad >= 0)
            return fail("keyframer", at + 4 * bad,
                        tr("the frame rate or current time is not a finite number"));
        file.keyframer.fps = values[0];
        file.keyframer.currentTime = values[1];
        file.keyframer.totalFrames = m_c.s32();
        return true;
    }

    bool readKeys(int jointIndex, bool rotation, int n, QList<Ms3dKey> *keys)
    {
        keys->resize(n);
        Ms3dKey *k = keys->data();
        for (int i = 0; i < n; ++i) {
            const qint64 at = m_c.pos();
            float values[4];
            const int bad = m_c.f32s(values, 4);
            k[i].time = values[0];
            std::memcpy(k[i].v, values + 1, sizeof k[i].v);
            if (bad >= 0)
                return fail("joints", at + 4 * bad,
                            (rotation
                                 ? tr("joint %1 ('%2'): rotation key %3 is not a finite number")
                                 : tr("joint %1 ('%2'): translation key %3 is not a finite "
                                      "number"))
                                .arg(jointIndex)
                                .arg(latin1(file.joints[jointIndex].name))
                                .arg(i));
        }
        return true;
    }

    bool readJoints()
    {
        int count = 0;
        if (!readCount("joints", Ms3dLimits::MaxJoints, JointFixedSize,
                       QT_TRANSLATE_NOOP("Ms3dReader", "joints"), &count))
            return false;
        file.joints.resize(count);
        for (int j = 0; j < count; ++j) {
            Ms3dJoint &joint = file.joints[j];
            if (!need("joints", JointFixedSize, [&] { return tr("joint %1").arg(j); }))
                return false;
            const qint64 at = m_c.pos();
            joint.flags = m_c.u8();
            joint.name = m_c.fixedString(32);
            joint.parentName = m_c.fixedString(32);
            float values[6];
            if (const int bad = m_c.f32s(values, 6); bad >= 0)
                return fail("joints", at + 65 + 4 * bad,
                            tr("joint %1 ('%2'): the rest rotation or position is not a finite "
                               "number")
                                .arg(j)
                                .arg(latin1(joint.name)));
            std::memcpy(joint.rotation, values, sizeof joint.rotation);
            std::memcpy(joint.position, values + 3, sizeof joint.position);
            const int rotationKeys = m_c.u16();
            const int translationKeys = m_c.u16();
            if (!need("joints", KeySize * (rotationKeys + translationKeys), [&] {
                    return tr("the %1 rotation and %2 translation keys of joint %3")
                        .arg(rotationKeys)
                        .arg(translationKeys)
                        .arg(j);
                }))
                return false;
            if (!readKeys(j, true, rotationKeys, &joint.rotationKeys) ||
                !readKeys(j, false, translationKeys, &joint.translationKeys))
                return false;
        }
        for (qsizetype i = 0; i < file.vertices.size(); ++i) {
            const int boneId = file.vertices[i].boneId;
            if (boneId != -1 && (boneId < 0 || boneId >= count))
                return fail("vertices", m_verticesOffset + VertexSize * i + 13,
                            tr("vertex %1: joint index %2 is out of range (%3 joints)")
                                .arg(i)
                                .arg(boneId)
                                .arg(count));
        }
        return resolveMs3dParents(file, m_fileName, nullptr, &error, m_warnings);
    }

    /// Stops parsing extensions: keeps the bytes from `from` on, with a warning.
    bool keepTail(qint64 from, const QString &why)
    {
        file.unparsedTailOffset = from;
        file.unparsedTail = m_bytes.mid(from);
        m_c.skip(m_c.remaining());
        m_stop = true;
        if (m_warnings)
            m_warnings->append(why);
        return true;
    }

    bool unknownSubVersion(const char *section, qint64 blockStart, qint32 subVersion)
    {
        return keepTail(blockStart,
                        tr("%1 at byte %2: unknown sub-version %3; the last %4 bytes are kept "
                           "but not interpreted")
                            .arg(QString::fromLatin1(section))
                            .arg(blockStart)
                            .arg(subVersion)
                            .arg(m_c.size() - blockStart));
    }

    /// what: the plural noun of the list, marked with QT_TRANSLATE_NOOP.
    bool readCommentList(const char *what, int limit, QList<Ms3dComment> *list)
    {
        if (!need("comments", 4, [&] { return tr("the count of %1").arg(tr(what)); }))
            return false;
        const qint64 at = m_c.pos();
        const qint32 n = m_c.s32();
        if (n < 0)
            return fail("comments", at, tr("negative count %2 of %1").arg(tr(what)).arg(n));
        if (!m_c.has(CommentFixedSize * n))
            return fail("comments", at,
                        tr("truncated: %1 %2 need at least %3 bytes but only %4 remain")
                            .arg(n)
                            .arg(tr(what))
                            .arg(CommentFixedSize * n)
                            .arg(m_c.remaining()));
        list->resize(n);
        for (qint32 i = 0; i < n; ++i) {
            Ms3dComment &comment = (*list)[i];
            if (!need("comments", CommentFixedSize, [&] { return tr("comment %1").arg(i); }))
                return false;
            const qint64 entry = m_c.pos();
            comment.index = m_c.s32();
            if (comment.index < 0 || comment.index >= limit)
                return fail("comments", entry,
                            tr("%1, entry %2: index %3 is out of range (%4 items)")
                                .arg(tr(what))
                                .arg(i)
                                .arg(comment.index)
                                .arg(limit));
            if (!readText(what, &comment.text))
                return false;
        }
        return true;
    }

    /// An s32 length followed by that many bytes.
    bool readText(const char *what, QByteArray *text)
    {
        if (!need("comments", 4, [&] { return tr("a comment length"); }))
            return false;
        const qint64 at = m_c.pos();
        const qint32 length = m_c.s32();
        if (length < 0)
            return fail("comments", at, tr("%1: negative length %2").arg(tr(what)).arg(length));
        if (!m_c.has(length))
            return fail("comments", at,
                        tr("truncated: %1: a text of %2 bytes runs past the end of the file (%3 "
                           "bytes left)")
                            .arg(tr(what))
                            .arg(length)
                            .arg(m_c.remaining()));
        *text = m_c.bytes(length);
        return true;
    }

    bool readComments()
    {
        const qint64 blockStart = m_c.pos();
        if (!need("comments", 4, [&] { return tr("the comments sub-version"); }))
            return false;
        const qint32 subVersion = m_c.s32();
        if (subVersion != 1)
            return unknownSubVersion("comments", blockStart, subVersion);
        Ms3dComments &comments = file.comments;
        comments.subVersion = subVersion;
        if (!readCommentList(QT_TRANSLATE_NOOP("Ms3dReader", "group comments"),
                             int(file.groups.size()), &comments.groupComments) ||
            !readCommentList(QT_TRANSLATE_NOOP("Ms3dReader", "material comments"),
                             int(file.materials.size()), &comments.materialComments) ||
            !readCommentList(QT_TRANSLATE_NOOP("Ms3dReader", "joint comments"),
                             int(file.joints.size()), &comments.jointComments))
            return false;
        if (!need("comments", 4, [&] { return tr("the model comment flag"); }))
            return false;
        const qint64 at = m_c.pos();
        const qint32 has = m_c.s32();
        if (has != 0 && has != 1)
            return fail("comments", at, tr("model comment flag %1 (0 or 1 expected)").arg(has));
        comments.hasModelComment = has == 1;
        if (comments.hasModelComment &&
            !readText(QT_TRANSLATE_NOOP("Ms3dReader", "model comment"), &comments.modelComment))
            return false;
        comments.present = true;
        return true;
    }

    bool readVertexExtra()
    {
        const qint64 blockStart = m_c.pos();
        if (!need("vertex extra", 4, [&] { return tr("the vertex extra sub-version"); }))
            return false;
        const qint32 subVersion = m_c.s32();
        const int recordSize = ms3dVertexExtraRecordSize(subVersion);
        if (recordSize == 0)
            return unknownSubVersion("vertex extra", blockStart, subVersion);
        const qsizetype count = file.vertices.size();
        if (!need("vertex extra", recordSize * qint64(count),
                  [&] { return tr("%1 vertex extra records").arg(count); }))
            return false;
        const int jointCount = int(file.joints.size());
        Ms3dVertexExtra &extra = file.vertexExtra;
        extra.subVersion = subVersion;
        extra.records.reserve(count); // exactly: resize() alone may round the block up
        extra.records.resize(count);
        Ms3dVertexExtraRecord *r = extra.records.data();
        for (qsizetype i = 0; i < count; ++i) {
            const qint64 at = m_c.pos();
            for (int k = 0; k < 3; ++k) {
                r[i].boneIds[k] = m_c.s8();
                if (r[i].boneIds[k] != -1 && (r[i].boneIds[k] < 0 || r[i].boneIds[k] >= jointCount))
                    return fail("vertex extra", at + k,
                                tr("vertex %1: joint index %2 is out of range (%3 joints)")
                                    .arg(i)
                                    .arg(r[i].boneIds[k])
                                    .arg(jointCount));
            }
            for (int k = 0; k < 3; ++k)
                r[i].weights[k] = m_c.u8();
            if (subVersion >= 2)
                r[i].extra = m_c.u32();
            if (subVersion >= 3)
                r[i].extra2 = m_c.u32();
        }
        extra.present = true;
        return true;
    }

    bool readJointExtra()
    {
        const qint64 blockStart = m_c.pos();
        if (!need("joint extra", 4, [&] { return tr("the joint extra sub-version"); }))
            return false;
        const qint32 subVersion = m_c.s32();
        if (subVersion != 1)
            return unknownSubVersion("joint extra", blockStart, subVersion);
        const qsizetype count = file.joints.size();
        if (!need("joint extra", 12 * qint64(count),
                  [&] { return tr("%1 joint colours").arg(count); }))
            return false;
        Ms3dJointExtra &extra = file.jointExtra;
        extra.subVersion = subVersion;
        extra.colors.resize(count);
        for (qsizetype j = 0; j < count; ++j) {
            const qint64 at = m_c.pos();
            if (const int bad = m_c.f32s(extra.colors[j].data(), 3); bad >= 0)
                return fail("joint extra", at + 4 * bad,
                            tr("joint %1: the colour is not a finite number").arg(j));
        }
        extra.present = true;
        return true;
    }

    bool readModelExtra()
    {
        const qint64 blockStart = m_c.pos();
        if (!need("model extra", 4, [&] { return tr("the model extra sub-version"); }))
            return false;
        const qint32 subVersion = m_c.s32();
        if (subVersion != 1)
            return unknownSubVersion("model extra", blockStart, subVersion);
        if (!need("model extra", 12, [&] { return tr("the model extra values"); }))
            return false;
        Ms3dModelExtra &extra = file.modelExtra;
        extra.subVersion = subVersion;
        const qint64 at = m_c.pos();
        if (m_c.f32s(&extra.jointSize, 1) >= 0)
            return fail("model extra", at, tr("the joint size is not a finite number"));
        extra.transparencyMode = m_c.s32();
        if (m_c.f32s(&extra.alphaRef, 1) >= 0)
            return fail("model extra", at + 8, tr("the alpha reference is not a finite number"));
        extra.present = true;
        return true;
    }

    bool readExtensions()
    {
        // Each block is optional at the end of the file (the viewer checks for data left
        // before each one); m_stop is set when a block's sub-version is unknown.
        bool (Reader::*const blocks[])() = {&Reader::readComments, &Reader::readVertexExtra,
                                            &Reader::readJointExtra, &Reader::readModelExtra};
        for (auto block : blocks) {
            if (m_c.remaining() == 0)
                return true;
            if (!(this->*block)())
                return false;
            if (m_stop)
                return true;
        }
        if (m_c.remaining() > 0)
            keepTail(m_c.pos(), tr("%1 bytes after the model extra block at byte %2 are kept "
                                   "but not interpreted")
                                    .arg(m_c.remaining())
                                    .arg(m_c.pos()));
        return true;
    }

    const QByteArray &m_bytes;
    Ms3dCursor m_c;
    QString m_fileName;
    QStringList *m_warnings;
    qint64 m_verticesOffset = 0;
    qint64 m_trianglesOffset = 0;
    QList<qint64> m_materialIndexOffsets;
    bool m_stop = false;
};

} // namespace

bool readMs3d(const QByteArray &bytes, const QString &fileNameForMessages, Ms3dFile *out,
              IoError *error, QStringList *warnings)
{
    QStringList localWarnings;
    Reader reader(bytes, fileNameForMessages, &localWarnings);
    if (!reader.run()) {
        if (error)
            *error = reader.error;
        return false;
    }
    if (out)
        *out = std::move(reader.file);
    if (warnings)
        warnings->append(localWarnings);
    return true;
}

bool readMs3dFile(const QString &path, Ms3dFile *out, IoError *error, QStringList *warnings)
{
    // The largest file the format can describe is far below this (65,534 vertices and
    // triangles, 128 joints with 65,535 keys each, comments): anything bigger is not an MS3D.
    constexpr qint64 kMaxMs3dSize = qint64(1) << 30;
    QByteArray bytes;
    QString reason;
    if (!readRegularFile(path, kMaxMs3dSize, &bytes, &reason)) {
        if (error)
            *error = IoError{path, QString(), -1, reason};
        return false;
    }
    return readMs3d(bytes, path, out, error, warnings);
}

} // namespace marionette
