#include "openmeshreader.h"

#include "openmeshimportabort.h"
#include "openmeshlogcapture.h"
#include "openmeshomimporter.h"
#include "openmeshprecheck.h"
#include "openmeshsoupbuilder.h"
#include "openmeshsoupimporter.h"

#include "model/documentcontent.h"
#include "model/meshproperties.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryFile>

#include <cstring>
#include <new>

namespace marionette {
namespace {

QString trn(const char *text, qint64 n)
{
    return QCoreApplication::translate("OpenMeshFormat", text, nullptr,
                                       static_cast<int>(std::min<qint64>(n, INT_MAX)));
}

// What a file's first bytes say it is, for messages about files whose extension lies.
QString guessFormat(const char *data, qint64 size)
{
    auto startsWith = [&](const char *magic) {
        const size_t n = std::strlen(magic);
        return static_cast<size_t>(size) >= n && std::memcmp(data, magic, n) == 0;
    };
    if (startsWith("ply\n") || startsWith("ply\r\n"))
        return QStringLiteral("PLY");
    if (startsWith("MS3D000000"))
        return QStringLiteral("MilkShape 3D");
    if (startsWith("OM") && size >= 16)
        return QStringLiteral("OpenMesh");
    if (startsWith("solid"))
        return QStringLiteral("STL");
    if (size >= 84) {
        quint32 n = 0;
        std::memcpy(&n, data + 80, 4);
        if (84 + 50 * static_cast<qint64>(n) == size)
            return QStringLiteral("STL");
    }
    const QByteArray head =
        QByteArray::fromRawData(data, static_cast<int>(std::min<qint64>(size, 256)));
    const QByteArray firstLine = head.left(head.indexOf('\n'));
    if (firstLine.contains("OFF"))
        return QStringLiteral("OFF");
    if (head.startsWith("v ") || head.contains("\nv ") || head.contains("\nf "))
        return QStringLiteral("OBJ");
    return {};
}

QString formatName(const QString &format)
{
    if (format == QLatin1String("obj"))
        return QStringLiteral("OBJ");
    if (format == QLatin1String("om"))
        return QStringLiteral("OpenMesh");
    return format.toUpper();
}

bool isCancelled(const ReadOptions &options)
{
    return options.cancel && options.cancel->load(std::memory_order_relaxed);
}

// A file OpenMesh can open by name: the path itself, or a temporary copy of a Qt resource.
struct NativeFile
{
    std::string name;
    std::unique_ptr<QTemporaryFile> copy;
};

bool nativeFile(const QString &path, const QByteArray &bytes, NativeFile *out, QString *reason)
{
    if (!path.startsWith(QLatin1Char(':')) && !path.startsWith(QLatin1String("qrc:"))) {
        out->name = QFile::encodeName(QFileInfo(path).absoluteFilePath()).toStdString();
        return true;
    }
    // OpenMesh picks its reader by extension: keep it on the copy.
    out->copy = std::make_unique<QTemporaryFile>(
        QDir::temp().filePath(QStringLiteral("marionette-XXXXXX.") + QFileInfo(path).suffix()));
    if (!out->copy->open() || out->copy->write(bytes) != bytes.size() || !out->copy->flush()) {
        *reason = QCoreApplication::translate("OpenMeshFormat", "cannot make a temporary copy: %1")
                      .arg(out->copy->errorString());
        return false;
    }
    out->name = QFile::encodeName(out->copy->fileName()).toStdString();
    return true;
}

} // namespace

bool OpenMeshReader::read(const QString &path, const QString &format, DocumentContent *out,
                          IoError *error, QStringList *warnings, const ReadOptions &options)
{
    auto fail = [&](const QString &reason, qint64 offset = -1) {
        if (error)
            *error = {path, {}, offset, reason};
        return false;
    };
    auto progress = [&](int percent) {
        if (options.progress)
            options.progress(std::clamp(percent, 0, 100));
    };

    if (!out)
        return fail(
            QCoreApplication::translate("OpenMeshFormat", "no destination for the content"));
    const QFileInfo info(path);
    if (!info.exists())
        return fail(QCoreApplication::translate("OpenMeshFormat", "the file does not exist"));
    if (info.isDir())
        return fail(QCoreApplication::translate("OpenMeshFormat", "this is a folder, not a file"));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return fail(QCoreApplication::translate("OpenMeshFormat", "cannot open the file: %1")
                        .arg(file.errorString()));
    const qint64 size = file.size();
    if (size == 0)
        return fail(QCoreApplication::translate("OpenMeshFormat", "the file is empty"), 0);
    // Mapping keeps a 1M-triangle file out of the heap while it is checked.
    QByteArray bytes;
    const char *data = nullptr;
    if (uchar *mapped = file.map(0, size)) {
        data = reinterpret_cast<const char *>(mapped);
    } else {
        bytes = file.readAll();
        if (bytes.size() != size)
            return fail(QCoreApplication::translate("OpenMeshFormat", "cannot read the file: %1")
                            .arg(file.errorString()));
        data = bytes.constData();
    }
    progress(1);

    OpenMeshFileInfo fileInfo;
    QString reason;
    qint64 offset = -1;
    if (!OpenMeshPrecheck::check(data, size, format, &fileInfo, &reason, &offset)) {
        const QString looksLike = guessFormat(data, size);
        if (!looksLike.isEmpty() && looksLike != formatName(format))
            reason = QCoreApplication::translate(
                         "OpenMeshFormat",
                         "%1 (the content looks like a %2 file; is the extension right?)")
                         .arg(reason, looksLike);
        return fail(reason, offset);
    }
    if (isCancelled(options))
        return fail(QCoreApplication::translate("OpenMeshFormat", "cancelled"));
    progress(5);

    NativeFile native;
    if (!nativeFile(path, QByteArray::fromRawData(data, static_cast<qsizetype>(size)), &native,
                    &reason))
        return fail(reason);

    // Limits a well-formed file cannot exceed (the counts were checked against the file size).
    const qint64 maxVertices = std::max<qint64>(fileInfo.vertices, 1);
    const qint64 maxFaces = std::max<qint64>(fileInfo.faces, 1);
    const qint64 maxCorners = std::max<qint64>(fileInfo.corners, 3);
    const qint64 expected = std::max<qint64>(fileInfo.vertices + fileInfo.faces, 1);
    auto tick = [&](qint64 vertices, qint64 faces) {
        const double done =
            std::min(1.0, static_cast<double>(vertices + faces) / static_cast<double>(expected));
        progress(5 + static_cast<int>(65.0 * done));
    };

    OpenMeshPolygonSoup soup;
    // OpenMesh's OBJ reader skips 'v' lines it cannot parse ("nan", "1e999"), which shifts
    // every later index: compare with the lines counted, and point at the first bad one.
    auto objVerticesLost = [&] {
        return format == QLatin1String("obj") && soup.vertexCount() != fileInfo.vertices;
    };
    auto objVertexProblem = [&] {
        QString line;
        const qint64 number = OpenMeshPrecheck::findUnreadableObjVertex(data, size, &line);
        if (number > 0)
            return QCoreApplication::translate(
                       "OpenMeshFormat",
                       "line %1 (%2): OpenMesh cannot read this vertex, and skipping it would "
                       "shift every later vertex index")
                .arg(number)
                .arg(line.left(60));
        return QCoreApplication::translate("OpenMeshFormat",
                                           "OpenMesh read %1 of the %2 vertices in the file")
            .arg(soup.vertexCount())
            .arg(fileInfo.vertices);
    };
    qint64 degenerate = 0;
    qint64 repaired = 0;
    QStringList openMeshMessages;
    bool ok = false;
    OpenMesh::IO::Options request = OpenMesh::IO::Options::VertexNormal |
                                    OpenMesh::IO::Options::VertexTexCoord |
                                    OpenMesh::IO::Options::FaceTexCoord;
    if (format == QLatin1String("stl"))
        request += OpenMesh::IO::Options::FaceNormal;
    try {
        if (format == QLatin1String("om")) {
            OpenMeshOmMesh omMesh;
            omMesh.request_vertex_normals();
            omMesh.request_vertex_texcoords2D();
            omMesh.request_halfedge_texcoords2D();
            // Marionette's duplicate map, restored by the OM reader when the file has it.
            OpenMesh::VPropHandleT<int> sourceProperty;
            OpenMesh::MPropHandleT<int> countProperty;
            omMesh.add_property(sourceProperty, meshprops::kSourceVertex);
            omMesh.add_property(countProperty, meshprops::kSourceVertexCount);
            omMesh.property(countProperty) = 0;
            OpenMeshOmImporter importer(
                omMesh, {maxVertices, maxFaces, std::max<qint64>(fileInfo.edges, 1)},
                options.cancel);
            {
                OpenMeshLogCapture capture;
                ok = OpenMesh::IO::IOManager().read(native.name, importer, request);
                openMeshMessages = capture.messages();
            }
            if (ok && !importer.toSoup(soup, &degenerate, &reason))
                return fail(reason);
        } else {
            OpenMeshSoupImporter importer(soup, {maxVertices, maxFaces, maxCorners},
                                          format == QLatin1String("obj") ? 1 : 0, options.cancel,
                                          tick);
            soup.positions.reserve(static_cast<size_t>(std::min<qint64>(fileInfo.vertices, size)));
            soup.polygonStart.reserve(static_cast<size_t>(std::min<qint64>(fileInfo.faces, size)) +
                                      1);
            {
                OpenMeshLogCapture capture;
                ok = OpenMesh::IO::IOManager().read(native.name, importer, request);
                openMeshMessages = capture.messages();
            }
            degenerate = importer.degenerateFaces();
            repaired = importer.repairedFaces();
            if (ok) {
                const qint64 vertices = soup.vertexCount();
                if (objVerticesLost())
                    return fail(objVertexProblem());
                if ((format == QLatin1String("off") || format == QLatin1String("ply")) &&
                    (vertices != fileInfo.vertices || importer.faceCalls() != fileInfo.faces))
                    return fail(QCoreApplication::translate(
                                    "OpenMeshFormat",
                                    "OpenMesh read %1 of the %2 vertices and %3 of the %4 faces "
                                    "the header declares")
                                    .arg(vertices)
                                    .arg(fileInfo.vertices)
                                    .arg(importer.faceCalls())
                                    .arg(fileInfo.faces));
                // The OBJ and STL readers drop faces with repeated corners (and OBJ face lines
                // they cannot parse) without telling the importer: count them from the file.
                if (format == QLatin1String("obj") || format == QLatin1String("stl"))
                    degenerate += std::max<qint64>(0, fileInfo.faces - importer.faceCalls());
            }
        }
    } catch (const OpenMeshImportAbort &abort) {
        // OBJ faces are read after all vertices: a lost vertex line explains bad indices.
        if (objVerticesLost())
            return fail(objVertexProblem());
        return fail(abort.reason, abort.offset);
    } catch (const std::bad_alloc &) {
        return fail(
            QCoreApplication::translate("OpenMeshFormat", "not enough memory to read the file"));
    } catch (const std::exception &e) {
        return fail(QCoreApplication::translate("OpenMeshFormat", "OpenMesh failed: %1")
                        .arg(QString::fromLocal8Bit(e.what())));
    }
    if (!ok) {
        QString details = openMeshMessages.mid(0, 3).join(QStringLiteral("; "));
        if (details.isEmpty())
            details = QCoreApplication::translate("OpenMeshFormat", "no details");
        return fail(QCoreApplication::translate("OpenMeshFormat",
                                                "OpenMesh could not read the file as %1 (%2)")
                        .arg(formatName(format), details));
    }
    if (isCancelled(options))
        return fail(QCoreApplication::translate("OpenMeshFormat", "cancelled"));
    progress(70);

    // Last step: the builder replaces *out only when it succeeds (nothing after it can fail).
    OpenMeshSoupBuilder::Report report;
    const auto buildProgress = [&](int percent) { progress(70 + percent * 30 / 100); };
    if (!OpenMeshSoupBuilder::build(soup, info.completeBaseName(),
                                    format == QLatin1String("obj") ? 1 : 0, options.cancel,
                                    buildProgress, out, &report, &reason))
        return fail(reason);

    if (warnings) {
        if (report.duplicatedTriangles > 0)
            *warnings << trn("%n faces could not share vertices with their neighbours (an edge "
                             "used by more than two faces, or a face wound against its "
                             "neighbours); they were kept with their own copies of their "
                             "corners",
                             report.duplicatedTriangles);
        if (degenerate > 0)
            *warnings << trn("%n faces with fewer than three distinct corners (or that could "
                             "not be read) were skipped",
                             degenerate);
        if (repaired > 0)
            *warnings << trn("%n faces listed a corner more than once; the repeats were removed",
                             repaired);
        if (report.polygonsSplit > 0)
            *warnings << QCoreApplication::translate(
                             "OpenMeshFormat",
                             "%1 polygons with more than three corners were split into %2 "
                             "triangles")
                             .arg(report.polygonsSplit)
                             .arg(report.trianglesFromPolygons);
        if (report.invalidNormals > 0)
            *warnings << trn("%n normals in the file were zero or not finite and were "
                             "recomputed",
                             report.invalidNormals);
        if (report.invalidUvs > 0)
            *warnings << trn("%n texture coordinates in the file were not finite and were "
                             "dropped",
                             report.invalidUvs);
        for (const QString &message : std::as_const(openMeshMessages))
            *warnings << QCoreApplication::translate("OpenMeshFormat", "OpenMesh: %1").arg(message);
    }
    progress(100);
    return true;
}

} // namespace marionette
