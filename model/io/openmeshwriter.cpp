#include "openmeshwriter.h"

#include "openmeshomimporter.h"

#include "openmeshexporter.h"
#include "openmeshlogcapture.h"

#include "model/deformedmesh.h"
#include "model/documentcontent.h"
#include "model/meshproperties.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/exporter/ExporterT.hh>

#include <QCoreApplication>
#include <QSaveFile>

#include <ostream>
#include <sstream>
#include <streambuf>

namespace marionette {
namespace {

// std::ostream onto a QIODevice (the QSaveFile), so OpenMesh's stream writers write straight
// into the atomic save without a second copy of the file in memory.
class DeviceStreamBuf : public std::streambuf
{
public:
    explicit DeviceStreamBuf(QIODevice *device) : m_device(device)
    {
        setp(m_buffer, m_buffer + sizeof m_buffer);
    }
    bool failed() const { return m_failed; }

protected:
    int_type overflow(int_type c) override
    {
        if (!flush())
            return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override { return flush() ? 0 : -1; }

private:
    bool flush()
    {
        const qint64 n = pptr() - pbase();
        if (n > 0 && (m_failed || m_device->write(pbase(), n) != n)) {
            m_failed = true;
            return false;
        }
        setp(m_buffer, m_buffer + sizeof m_buffer);
        return true;
    }

    QIODevice *m_device;
    char m_buffer[1 << 16];
    bool m_failed = false;
};

bool hasTexCoords(const Mesh &mesh)
{
    for (auto heh : mesh.halfedges()) {
        if (!mesh.is_boundary(heh)) {
            const OpenMesh::Vec2f uv = mesh.texcoord2D(heh);
            if (uv[0] != 0.0f || uv[1] != 0.0f)
                return true;
        }
    }
    return false;
}

// The document mesh for OM: OpenMesh's own topology, posed if asked, with the duplicate map and
// the face groups stored as persistent properties (so a reload maps the duplicates back and
// keeps the groups).
Mesh meshForOm(const DocumentContent &content, std::span<const float> positions,
               std::span<const float> normals)
{
    Mesh copy = content.mesh;
    if (positions.size() == 3 * copy.n_vertices() && normals.size() == 3 * copy.n_vertices()) {
        for (auto vh : copy.vertices()) {
            const int v = vh.idx();
            copy.set_point(vh, {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]});
            OpenMesh::Vec3f n(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
            const float length = n.norm();
            copy.set_normal(vh, length > 0 ? n / length : n);
        }
    }
    OpenMesh::VPropHandleT<int> source;
    if (copy.get_property_handle(source, meshprops::kSourceVertex))
        copy.property(source).set_persistent(true);
    OpenMesh::MPropHandleT<int> count;
    if (copy.get_property_handle(count, meshprops::kSourceVertexCount))
        copy.mproperty(count).set_persistent(true);
    OpenMesh::FPropHandleT<int> group;
    if (!content.groups.empty() && copy.get_property_handle(group, meshprops::kFaceGroup)) {
        copy.property(group).set_persistent(true);
        QString lines;
        for (const MeshGroup &g : content.groups) {
            const bool hasMaterial =
                g.materialIndex >= 0 && size_t(g.materialIndex) < content.materials.size();
            lines +=
                QStringLiteral("%1\t%2\n")
                    .arg(QString(g.name).remove(QLatin1Char('\n')).remove(QLatin1Char('\t')),
                         hasMaterial ? content.materials[size_t(g.materialIndex)].name : QString());
        }
        // OpenMesh stores a string with a 16-bit length.
        const std::string text = lines.toStdString();
        if (text.size() < 65535) {
            OpenMesh::MPropHandleT<std::string> groups;
            copy.add_property(groups, kOmGroupsProperty);
            copy.property(groups) = text;
            copy.mproperty(groups).set_persistent(true);
        } else {
            copy.property(group).set_persistent(false);
        }
    }
    return copy;
}

} // namespace

bool OpenMeshWriter::write(const QString &path, const QString &format,
                           const DocumentContent &content, const WriteOptions &options,
                           IoError *error, QStringList *warnings)
{
    auto fail = [&](const QString &reason) {
        if (error)
            *error = {path, {}, -1, reason};
        return false;
    };
    const Mesh &mesh = content.mesh;
    if (mesh.n_faces() == 0)
        return fail(QCoreApplication::translate("OpenMeshFormat", "there is no mesh to write"));

    DeformedMesh deformed;
    std::span<const float> positions, normals;
    if (options.posed && !content.rig.isEmpty()) {
        if (!deformed.rebuild(content))
            return fail(QCoreApplication::translate("OpenMeshFormat",
                                                    "cannot pose the mesh: the rig is not valid"));
        deformed.update(content.rig);
        positions = deformed.vertexPositions();
        normals = deformed.vertexNormals();
    }

    using OpenMesh::IO::Options;
    const bool uvs = hasTexCoords(mesh);
    Options writeOptions;
    if (format == QLatin1String("obj")) {
        writeOptions = Options::VertexNormal;
        if (uvs)
            writeOptions += Options::FaceTexCoord;
    } else if (format == QLatin1String("ply") || format == QLatin1String("off")) {
        writeOptions = Options::VertexNormal;
        if (format == QLatin1String("ply"))
            writeOptions += Options::Binary;
        if (uvs)
            writeOptions += Options::VertexTexCoord;
    } else if (format == QLatin1String("stl")) {
        writeOptions = Options::Binary;
    } else if (format == QLatin1String("om")) {
        writeOptions = Options::VertexNormal;
        if (uvs)
            writeOptions += Options::FaceTexCoord;
    } else {
        return fail(QCoreApplication::translate("OpenMeshFormat", "cannot write this format"));
    }

    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(QCoreApplication::translate("OpenMeshFormat", "cannot create the file: %1")
                        .arg(file.errorString()));
    DeviceStreamBuf buffer(&file);
    std::ostream stream(&buffer);
    // Built as a QString: GCC 12 warns falsely (-Wrestrict) on "." + std::string.
    const std::string extension = (QLatin1Char('.') + format).toStdString();
    bool ok = false;
    QStringList messages;
    try {
        OpenMeshLogCapture capture;
        if (format == QLatin1String("om")) {
            // The OM writer asserts that every chunk reached the stream (a failed write would
            // abort the program): write to memory, then to the file.
            Mesh om = meshForOm(content, positions, normals);
            OpenMesh::IO::ExporterT<Mesh> exporter(om);
            std::ostringstream memory;
            ok = OpenMesh::IO::IOManager().write(memory, extension, exporter, writeOptions, 9);
            const std::string bytes = std::move(memory).str();
            stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        } else {
            OpenMeshExporter exporter(mesh, positions, normals);
            if (warnings && uvs && exporter.uvSeamVertices() > 0 &&
                writeOptions.check(Options::VertexTexCoord))
                *warnings << QCoreApplication::translate(
                    "OpenMeshFormat",
                    "%n vertices have different texture coordinates on different faces; this "
                    "format keeps one per vertex (the first)",
                    nullptr, exporter.uvSeamVertices());
            ok = OpenMesh::IO::IOManager().write(stream, extension, exporter, writeOptions, 9);
        }
        stream.flush();
        messages = capture.messages();
    } catch (const std::bad_alloc &) {
        file.cancelWriting();
        return fail(
            QCoreApplication::translate("OpenMeshFormat", "not enough memory to write the file"));
    }
    if (!ok || !stream || buffer.failed()) {
        const QString why =
            buffer.failed() ? file.errorString()
            : messages.isEmpty()
                ? QCoreApplication::translate("OpenMeshFormat", "OpenMesh could not write the mesh")
                : messages.join(QStringLiteral("; "));
        file.cancelWriting();
        return fail(QCoreApplication::translate("OpenMeshFormat", "writing failed: %1").arg(why));
    }
    if (!file.commit())
        return fail(QCoreApplication::translate("OpenMeshFormat", "writing failed: %1")
                        .arg(file.errorString()));
    if (warnings) {
        for (const QString &message : std::as_const(messages))
            *warnings << QCoreApplication::translate("OpenMeshFormat", "OpenMesh: %1").arg(message);
    }
    return true;
}

} // namespace marionette
