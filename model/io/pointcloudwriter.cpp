#include "pointcloudwriter.h"

#include "openmeshlogcapture.h"

#include "model/mesh.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/exporter/ExporterT.hh>

#include <QCoreApplication>
#include <QSaveFile>

#include <new>
#include <sstream>

namespace marionette {

bool writePointCloudPly(const QString &path, std::span<const Eigen::Vector3d> points,
                        IoError *error)
{
    auto fail = [&](const QString &reason) {
        if (error)
            *error = {path, {}, -1, reason};
        return false;
    };
    std::string bytes;
    QStringList messages;
    bool ok = false;
    try {
        // A mesh of vertices only: OpenMesh's PLY writer then writes "element face 0".
        Mesh cloud;
        cloud.reserve(points.size(), 0, 0);
        for (const Eigen::Vector3d &p : points)
            cloud.add_vertex(Mesh::Point(float(p.x()), float(p.y()), float(p.z())));
        OpenMeshLogCapture capture;
        OpenMesh::IO::ExporterT<Mesh> exporter(cloud);
        std::ostringstream memory;
        ok = OpenMesh::IO::IOManager().write(memory, ".ply", exporter,
                                             OpenMesh::IO::Options::Binary, 9);
        bytes = std::move(memory).str();
        messages = capture.messages();
    } catch (const std::bad_alloc &) {
        return fail(
            QCoreApplication::translate("OpenMeshFormat", "not enough memory to write the file"));
    }
    if (!ok)
        return fail(QCoreApplication::translate("OpenMeshFormat", "writing failed: %1")
                        .arg(messages.isEmpty() ? QStringLiteral("OpenMesh")
                                                : messages.join(QStringLiteral("; "))));
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(QCoreApplication::translate("OpenMeshFormat", "cannot create the file: %1")
                        .arg(file.errorString()));
    if (file.write(bytes.data(), qint64(bytes.size())) != qint64(bytes.size()) || !file.commit())
        return fail(QCoreApplication::translate("OpenMeshFormat", "writing failed: %1")
                        .arg(file.errorString()));
    return true;
}

} // namespace marionette
