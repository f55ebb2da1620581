#pragma once

// Helpers shared by the OpenMesh format tests (tst_openmeshformat, tst_openmeshhostile).

#include "../model/generatedmeshes.h"

#include "model/documentcontent.h"
#include "model/io/formatregistry.h"
#include "model/meshproperties.h"

#include <QFile>
#include <QRegularExpression>
#include <QStringList>

#include <Eigen/Core>

#include <algorithm>
#include <vector>

namespace openmeshtest {

using namespace marionette;

inline const FileFormat &format(const char *id)
{
    const FileFormat *f = FormatRegistry::instance().formatById(QString::fromLatin1(id));
    if (!f)
        qFatal("format %s is not registered", id);
    return *f;
}

inline void writeBytes(const QString &path, const QByteArray &bytes)
{
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size())
        qFatal("cannot write %s", qPrintable(path));
}

inline QByteArray readBytes(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

template <typename T> QByteArray raw(const T &value)
{
    return QByteArray(reinterpret_cast<const char *>(&value), sizeof value);
}

// Peak resident memory of this process in kB (Linux).
inline long peakMemoryKb()
{
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly))
        return 0;
    for (const QByteArray &line : status.readAll().split('\n')) {
        if (line.startsWith("VmHWM:"))
            return line.mid(6).trimmed().split(' ').value(0).toLong();
    }
    return 0;
}

inline DocumentContent contentOf(Mesh mesh)
{
    DocumentContent content;
    content.mesh = std::move(mesh);
    MeshGroup group;
    group.name = QStringLiteral("sheet");
    content.groups.push_back(group);
    return content;
}

inline Eigen::Vector3d position(const Mesh &mesh, OpenMesh::VertexHandle vh)
{
    const OpenMesh::Vec3f p = mesh.point(vh);
    return {p[0], p[1], p[2]};
}

// Corner c of face f: its vertex, normal of that vertex, UV of the corner.
struct Corner
{
    Eigen::Vector3d position;
    Eigen::Vector3d vertexNormal;
    Eigen::Vector2d uv;
};

inline std::vector<Corner> corners(const Mesh &mesh)
{
    std::vector<Corner> out;
    for (auto face : mesh.faces()) {
        for (auto heh : mesh.fh_range(face)) {
            const auto vh = mesh.to_vertex_handle(heh);
            const OpenMesh::Vec3f n = mesh.normal(vh);
            const OpenMesh::Vec2f uv = mesh.texcoord2D(heh);
            out.push_back({position(mesh, vh), Eigen::Vector3d(n[0], n[1], n[2]).normalized(),
                           Eigen::Vector2d(uv[0], uv[1])});
        }
    }
    return out;
}

inline bool closeEnough(const Eigen::VectorXd &a, const Eigen::VectorXd &b, double tolerance)
{
    return (a - b).lpNorm<Eigen::Infinity>() <=
           tolerance * std::max(1.0, b.lpNorm<Eigen::Infinity>());
}

// Triangle corners may start at a different corner after a reload (OpenMesh picks the face's
// first halfedge); compare each triangle as a rotation of the original.
inline int matchRotation(const std::vector<Corner> &expected, const std::vector<Corner> &actual,
                         size_t t, double tolerance)
{
    for (int r = 0; r < 3; ++r) {
        bool all = true;
        for (int k = 0; k < 3 && all; ++k)
            all = closeEnough(actual[3 * t + (k + r) % 3].position, expected[3 * t + k].position,
                              tolerance);
        if (all)
            return r;
    }
    return -1;
}

inline bool readOk(const QString &path, DocumentContent *out, QStringList *warnings = nullptr,
                   const ReadOptions &options = {})
{
    IoError error;
    QStringList ignored;
    const bool ok =
        FormatRegistry::readFile(path, out, &error, warnings ? warnings : &ignored, options);
    if (!ok)
        qWarning("read failed: %s", qPrintable(error.message()));
    return ok;
}

inline bool writeOk(const QString &path, const DocumentContent &content,
                    const WriteOptions &options = {}, QStringList *warnings = nullptr)
{
    IoError error;
    QStringList ignored;
    const bool ok =
        FormatRegistry::writeFile(path, content, options, &error, warnings ? warnings : &ignored);
    if (!ok)
        qWarning("write failed: %s", qPrintable(error.message()));
    return ok;
}

inline QString joined(const QStringList &list)
{
    return list.join(QStringLiteral(" | "));
}

// Does some warning mention `number` together with `word`?
inline bool warns(const QStringList &warnings, qint64 number, const QString &word)
{
    for (const QString &w : warnings) {
        if (w.contains(word, Qt::CaseInsensitive) &&
            w.contains(QRegularExpression(QStringLiteral("\\b%1\\b").arg(number))))
            return true;
    }
    return false;
}

} // namespace openmeshtest
