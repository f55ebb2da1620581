#include "ms3dwriter.h"

#include "ms3dweights.h"

#include <QCoreApplication>
#include <QSaveFile>
#include <QSet>
#include <QtEndian>

#include <cstring>

namespace marionette {

namespace {

/// Gives the free functions below the translation context "Ms3dWriter".
class Ms3dWriter
{
    Q_DECLARE_TR_FUNCTIONS(Ms3dWriter)
};

QString latin1(const QByteArray &bytes)
{
    return QString::fromLatin1(bytes);
}

/// Writes little-endian fields into a buffer sized in advance.
class Out
{
public:
    explicit Out(char *p) : m_p(p) {}
    char *pos() const { return m_p; }
    void u8(quint8 v) { *m_p++ = char(v); }
    void s8(qint8 v) { *m_p++ = char(v); }
    void u16(quint16 v) { put(v); }
    void s32(qint32 v) { put(v); }
    void u32(quint32 v) { put(v); }
    void f32(float v)
    {
        quint32 bits;
        std::memcpy(&bits, &v, sizeof bits);
        put(bits);
    }
    void f32s(const float *v, int n)
    {
        for (int i = 0; i < n; ++i)
            f32(v[i]);
    }
    /// A char[n] field: the text, then NUL padding (checkMs3dLimits made sure it fits).
    void fixedString(const QByteArray &text, int n)
    {
        const int length = int(std::min<qsizetype>(text.size(), n - 1));
        std::memcpy(m_p, text.constData(), size_t(length));
        std::memset(m_p + length, 0, size_t(n - length));
        m_p += n;
    }
    void raw(const char *data, qsizetype n)
    {
        std::memcpy(m_p, data, size_t(n));
        m_p += n;
    }
    void bytes(const QByteArray &b) { raw(b.constData(), b.size()); }

private:
    template <typename T> void put(T v)
    {
        qToLittleEndian(v, m_p);
        m_p += sizeof(T);
    }
    char *m_p;
};

QByteArray writeChecked(const Ms3dFile &file, const Ms3dWriteOptions &options,
                        QStringList *warnings)
{
    const qsizetype V = file.vertices.size();
    const qsizetype T = file.triangles.size();
    const qsizetype J = file.joints.size();

    // Weights: copied as stored, except sub-version 1 files on the 0..255 scale, which are
    // re-encoded to percents because sub-version 2 is always percent.
    QList<Ms3dEncodedWeights> converted;
    if (file.vertexExtra.present && ms3dWeightScale(file.vertexExtra) != 100) {
        const int scale = ms3dWeightScale(file.vertexExtra);
        converted.reserve(V);
        for (qsizetype i = 0; i < V; ++i)
            converted.append(encodeMs3dInfluences(ms3dVertexInfluences(file, int(i), scale)));
    }

    const bool writeComments = file.comments.present && !options.compatible;
    if (warnings && options.compatible) {
        const Ms3dComments &c = file.comments;
        const int dropped =
            int(c.groupComments.size() + c.materialComments.size() + c.jointComments.size()) +
            (c.hasModelComment ? 1 : 0);
        if (c.present && dropped > 0)
            warnings->append(
                Ms3dWriter::tr("compatible export: %n comment(s) left out (Assimp refuses "
                               "files with comments)",
                               nullptr, dropped));
        if (file.groups.isEmpty())
            warnings->append(
                Ms3dWriter::tr("compatible export: Assimp refuses files with no group"));
        if (T > 32767)
            warnings->append(
                Ms3dWriter::tr("compatible export: Assimp refuses files with more than 32767 "
                               "triangles (%1)")
                    .arg(T));
        QSet<QByteArray> names;
        for (const Ms3dJoint &joint : file.joints)
            names.insert(joint.name);
        for (const Ms3dJoint &joint : file.joints)
            if (!joint.parentName.isEmpty() && !names.contains(joint.parentName))
                warnings->append(
                    Ms3dWriter::tr("compatible export: Assimp drops joint '%1' and its "
                                   "children (parent '%2' does not exist)")
                        .arg(latin1(joint.name), latin1(joint.parentName)));
    }
    if (warnings && !file.unparsedTail.isEmpty())
        warnings->append(
            Ms3dWriter::tr("%1 bytes of uninterpreted data (from byte %2 of the file read) "
                           "were not written")
                .arg(file.unparsedTail.size())
                .arg(file.unparsedTailOffset));

    // Exact size first, so the buffer is allocated once.
    qint64 size = 14 + 2 + 15 * qint64(V) + 2 + 70 * qint64(T) + 2;
    for (const Ms3dGroup &group : file.groups)
        size += 36 + 2 * qint64(group.triangleIndices.size());
    size += 2 + 361 * qint64(file.materials.size()) + 12 + 2;
    for (const Ms3dJoint &joint : file.joints)
        size += 93 + 16 * (qint64(joint.rotationKeys.size()) + joint.translationKeys.size());
    auto commentListSize = [](const QList<Ms3dComment> &list) {
        qint64 s = 4;
        for (const Ms3dComment &c : list)
            s += 8 + c.text.size();
        return s;
    };
    if (file.comments.present) {
        size += 4 + 4; // sub-version + model comment flag
        if (writeComments) {
            size += commentListSize(file.comments.groupComments) +
                    commentListSize(file.comments.materialComments) +
                    commentListSize(file.comments.jointComments);
            if (file.comments.hasModelComment)
                size += 4 + file.comments.modelComment.size();
        } else {
            size += 3 * 4;
        }
    }
    if (file.vertexExtra.present)
        size += 4 + 10 * qint64(V);
    if (file.jointExtra.present)
        size += 4 + 12 * qint64(J);
    if (file.modelExtra.present)
        size += 4 + 12;

    QList<quint8> references(V, 0);
    for (const Ms3dTriangle &t : file.triangles)
        for (quint16 index : t.vertexIndices)
            if (references[index] < 255)
                ++references[index];

    QByteArray bytes(qsizetype(size), Qt::Uninitialized);
    Out out(bytes.data());
    out.raw("MS3D000000", 10);
    out.s32(4);

    out.u16(quint16(V));
    for (qsizetype i = 0; i < V; ++i) {
        const Ms3dVertex &v = file.vertices[i];
        out.u8(v.flags);
        out.f32s(v.position, 3);
        out.s8(converted.isEmpty() ? v.boneId : converted[i].boneId);
        out.u8(references[i]);
    }
    out.u16(quint16(T));
    for (const Ms3dTriangle &t : file.triangles) {
        out.u16(t.flags);
        for (quint16 index : t.vertexIndices)
            out.u16(index);
        out.f32s(&t.normals[0][0], 9);
        out.f32s(t.s, 3);
        out.f32s(t.t, 3);
        out.u8(t.smoothingGroup);
        out.u8(t.groupIndex);
    }
    out.u16(quint16(file.groups.size()));
    for (const Ms3dGroup &group : file.groups) {
        out.u8(group.flags);
        out.fixedString(group.name, 32);
        out.u16(quint16(group.triangleIndices.size()));
        for (quint16 index : group.triangleIndices)
            out.u16(index);
        out.s8(group.materialIndex);
    }
    out.u16(quint16(file.materials.size()));
    for (const Ms3dMaterial &m : file.materials) {
        out.fixedString(m.name, 32);
        out.f32s(m.ambient, 4);
        out.f32s(m.diffuse, 4);
        out.f32s(m.specular, 4);
        out.f32s(m.emissive, 4);
        out.f32(m.shininess);
        out.f32(m.transparency);
        out.u8(m.mode);
        out.fixedString(m.texture, 128);
        out.fixedString(m.alphaMap, 128);
    }
    out.f32(file.keyframer.fps);
    out.f32(file.keyframer.currentTime);
    out.s32(file.keyframer.totalFrames);
    out.u16(quint16(J));
    for (const Ms3dJoint &joint : file.joints) {
        out.u8(joint.flags);
        out.fixedString(joint.name, 32);
        out.fixedString(joint.parentName, 32);
        out.f32s(joint.rotation, 3);
        out.f32s(joint.position, 3);
        out.u16(quint16(joint.rotationKeys.size()));
        out.u16(quint16(joint.translationKeys.size()));
        for (const Ms3dKey &key : joint.rotationKeys) {
            out.f32(key.time);
            out.f32s(key.v, 3);
        }
        for (const Ms3dKey &key : joint.translationKeys) {
            out.f32(key.time);
            out.f32s(key.v, 3);
        }
    }

    if (file.comments.present) {
        out.s32(1);
        const QList<Ms3dComment> none;
        for (const QList<Ms3dComment> *list :
             {&file.comments.groupComments, &file.comments.materialComments,
              &file.comments.jointComments}) {
            const QList<Ms3dComment> &l = writeComments ? *list : none;
            out.s32(qint32(l.size()));
            for (const Ms3dComment &c : l) {
                out.s32(c.index);
                out.s32(qint32(c.text.size()));
                out.bytes(c.text);
            }
        }
        const bool model = writeComments && file.comments.hasModelComment;
        out.s32(model ? 1 : 0);
        if (model) {
            out.s32(qint32(file.comments.modelComment.size()));
            out.bytes(file.comments.modelComment);
        }
    }
    if (file.vertexExtra.present) {
        out.s32(2);
        for (qsizetype i = 0; i < V; ++i) {
            const Ms3dVertexExtraRecord &r = file.vertexExtra.records[i];
            const qint8 *boneIds = converted.isEmpty() ? r.boneIds : converted[i].boneIds;
            const quint8 *weights = converted.isEmpty() ? r.weights : converted[i].weights;
            for (int k = 0; k < 3; ++k)
                out.s8(boneIds[k]);
            for (int k = 0; k < 3; ++k)
                out.u8(weights[k]);
            out.u32(0); // extra: free-for-all data that some writers fill with garbage
        }
    }
    if (file.jointExtra.present) {
        out.s32(1);
        for (const auto &color : file.jointExtra.colors)
            out.f32s(color.data(), 3);
    }
    if (file.modelExtra.present) {
        out.s32(1);
        out.f32(file.modelExtra.jointSize);
        out.s32(file.modelExtra.transparencyMode);
        out.f32(file.modelExtra.alphaRef);
    }
    Q_ASSERT(out.pos() == bytes.constData() + bytes.size());
    return bytes;
}

} // namespace

QByteArray writeMs3d(const Ms3dFile &file, const Ms3dWriteOptions &options, QStringList *warnings)
{
    QString problem;
    if (!checkMs3dLimits(file, &problem)) {
        if (warnings)
            warnings->append(problem);
        return QByteArray();
    }
    return writeChecked(file, options, warnings);
}

bool writeMs3dFile(const QString &path, const Ms3dFile &file, const Ms3dWriteOptions &options,
                   IoError *error, QStringList *warnings)
{
    auto setError = [&](const QString &reason) {
        if (error)
            *error = IoError{path, QString(), -1, reason};
        return false;
    };
    QString problem;
    if (!checkMs3dLimits(file, &problem))
        return setError(problem);
    const QByteArray bytes = writeChecked(file, options, warnings);
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly))
        return setError(Ms3dWriter::tr("cannot write the file: %1").arg(out.errorString()));
    if (out.write(bytes) != bytes.size()) {
        const QString reason = Ms3dWriter::tr("cannot write the file: %1").arg(out.errorString());
        out.cancelWriting();
        return setError(reason);
    }
    if (!out.commit())
        return setError(Ms3dWriter::tr("cannot save the file: %1").arg(out.errorString()));
    return true;
}

} // namespace marionette
