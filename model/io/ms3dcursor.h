#pragma once

// A bounds-checked little-endian byte cursor over a QByteArray, for the MS3D reader.
// Written here rather than using QDataStream: QDataStream has no cheap "how many bytes remain"
// test before a bulk read, reads strings with its own length prefix, and costs a virtual call
// per field; the reader needs one bounds check per record and plain memcpy loads.

#include <QtEndian>
#include <QtGlobal>

#include <cstring>

namespace marionette {

/// Reads fixed-size little-endian fields. Callers check has(n) once per record (or per array)
/// and then use the unchecked getters for the fields inside it.
class Ms3dCursor
{
public:
    Ms3dCursor(const char *data, qint64 size) : m_data(data), m_size(size) {}

    qint64 pos() const { return m_pos; }
    qint64 size() const { return m_size; }
    qint64 remaining() const { return m_size - m_pos; }
    /// True when n more bytes can be read; n may be any value (negative is false).
    bool has(qint64 n) const { return n >= 0 && n <= m_size - m_pos; }
    const char *ptr() const { return m_data + m_pos; }
    void skip(qint64 n) { m_pos += n; }

    quint8 u8() { return quint8(m_data[m_pos++]); }
    qint8 s8() { return qint8(m_data[m_pos++]); }
    quint16 u16() { return take<quint16>(); }
    qint32 s32() { return take<qint32>(); }
    quint32 u32() { return take<quint32>(); }
    /// The raw float; finiteness is checked by the caller where it matters.
    float f32()
    {
        const quint32 bits = take<quint32>();
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
    }
    /// n floats into out; returns the index of the first NaN or infinite one, or -1.
    int f32s(float *out, int n)
    {
        int bad = -1;
        for (int i = 0; i < n; ++i) {
            const quint32 bits = take<quint32>();
            // An exponent of all ones is Inf or NaN.
            if ((bits & 0x7f800000u) == 0x7f800000u && bad < 0)
                bad = i;
            std::memcpy(&out[i], &bits, sizeof(float));
        }
        return bad;
    }
    /// A char[n] field: the bytes before the first NUL, or all n when there is none.
    QByteArray fixedString(int n)
    {
        const char *begin = m_data + m_pos;
        const void *nul = std::memchr(begin, 0, size_t(n));
        const qsizetype length = nul ? static_cast<const char *>(nul) - begin : n;
        m_pos += n;
        return QByteArray(begin, length);
    }
    QByteArray bytes(qint64 n)
    {
        QByteArray result(m_data + m_pos, qsizetype(n));
        m_pos += n;
        return result;
    }

private:
    template <typename T> T take()
    {
        // qFromLittleEndian reads unaligned memory and compiles to a plain load on x86.
        const T value = qFromLittleEndian<T>(m_data + m_pos);
        m_pos += qint64(sizeof(T));
        return value;
    }

    const char *m_data;
    qint64 m_size;
    qint64 m_pos = 0;
};

/// True for a finite float (not NaN, not ±Inf).
inline bool ms3dFinite(float f)
{
    quint32 bits;
    std::memcpy(&bits, &f, sizeof bits);
    return (bits & 0x7f800000u) != 0x7f800000u;
}

} // namespace marionette
