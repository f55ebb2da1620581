#include "openmeshreader.h"

#include "mtlparser.h"
#include "objparser.h"
#include "openmeshimportabort.h"
#include "openmeshlogcapture.h"
#include "openmeshomimporter.h"
#include "openmeshprecheck.h"
#include "openmeshsoupbuilder.h"
#include "openmeshsoupimporter.h"
#include "regularfile.h"
#include "stltextparser.h"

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

QString withFormatGuess(const QString &reason, const char *data, qint64 size, const QString &format)
{
    const QString looksLike = guessFormat(data, size);
    if (looksLike.isEmpty() || looksLike == formatName(format))
        return reason;
    return QCoreApplication::translate(
               "OpenMeshFormat", "%1 (the content looks like a %2 file; is the extension right?)")
        .arg(reason, looksLike);
}

// Notes go where the caller asked for them (ReadOptions::notes), or nowhere.
struct ImportNotes
{
    QStringList *list;
    void add(const QString &note)
    {
        if (list)
            *list << note;
    }
};

// The .mtl files an OBJ names, beside it: colours and textures for its materials. A missing or
// unreadable library only costs colours, so it is a note, never an error.
void readMaterialLibraries(const QFileInfo &obj, const QStringList &libraries,
                           OpenMeshPolygonSoup *soup, ImportNotes *notes)
{
    constexpr qint64 kMaxMtlSize = qint64(64) << 20;
    for (const QString &library : libraries) {
        // Written on Windows as often as not.
        const QString relative = QString(library).replace(QLatin1Char('\\'), QLatin1Char('/'));
        const QString mtlPath = QDir(obj.absolutePath()).filePath(relative);
        QByteArray bytes;
        QString reason;
        if (!readRegularFile(mtlPath, kMaxMtlSize, &bytes, &reason)) {
            notes->add(QCoreApplication::translate(
                           "OpenMeshFormat",
                           "material library “%1” not read (%2); its materials get default "
                           "colours")
                           .arg(library, reason));
            continue;
        }
        QStringList mtlNotes;
        std::vector<Material> materials =
            MtlParser::parse(bytes.constData(), bytes.size(), library, &mtlNotes);
        for (const QString &note : std::as_const(mtlNotes))
            notes->add(note);
        for (Material &m : materials)
            soup->materials.push_back(std::move(m));
    }
}

// OFF, PLY, binary STL and OM: OpenMesh's readers, on bytes the precheck has validated.
bool readWithOpenMesh(const QString &path, const QString &format, const OpenMeshFileInfo &fileInfo,
                      const char *data, qint64 size, const ReadOptions &options,
                      OpenMeshPolygonSoup *soupOut, qint64 *degenerate, qint64 *repaired,
                      QStringList *openMeshMessages, QString *reason, qint64 *offset)
{
    OpenMeshPolygonSoup &soup = *soupOut;
    NativeFile native;
    if (!nativeFile(path, QByteArray::fromRawData(data, static_cast<qsizetype>(size)), &native,
                    reason))
        return false;
    auto progress = [&](int percent) {
        if (options.progress)
            options.progress(std::clamp(percent, 0, 100));
    };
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
            // The face groups of files Marionette wrote.
            OpenMesh::FPropHandleT<int> groupProperty;
            OpenMesh::MPropHandleT<std::string> groupsProperty;
            omMesh.add_property(groupProperty, meshprops::kFaceGroup);
            omMesh.add_property(groupsProperty, kOmGroupsProperty);
            OpenMeshOmImporter importer(
                omMesh, {maxVertices, maxFaces, std::max<qint64>(fileInfo.edges, 1)},
                options.cancel);
            {
                OpenMeshLogCapture capture;
                ok = OpenMesh::IO::IOManager().read(native.name, importer, request);
                *openMeshMessages = capture.messages();
            }
            if (ok && !importer.toSoup(soup, degenerate, reason))
                return false;
        } else {
            OpenMeshSoupImporter importer(soup, {maxVertices, maxFaces, maxCorners}, 0,
                                          options.cancel, tick);
            soup.positions.reserve(static_cast<size_t>(std::min<qint64>(fileInfo.vertices, size)));
            soup.polygonStart.reserve(static_cast<size_t>(std::min<qint64>(fileInfo.faces, size)) +
                                      1);
            {
                OpenMeshLogCapture capture;
                ok = OpenMesh::IO::IOManager().read(native.name, importer, request);
                *openMeshMessages = capture.messages();
            }
            *degenerate = importer.degenerateFaces();
            *repaired = importer.repairedFaces();
            if (ok) {
                const qint64 vertices = soup.vertexCount();
                if ((format == QLatin1String("off") || format == QLatin1String("ply")) &&
                    (vertices != fileInfo.vertices || importer.faceCalls() != fileInfo.faces)) {
                    *reason = QCoreApplication::translate(
                                  "OpenMeshFormat",
                                  "OpenMesh read %1 of the %2 vertices and %3 of the %4 faces "
                                  "the header declares")
                                  .arg(vertices)
                                  .arg(fileInfo.vertices)
                                  .arg(importer.faceCalls())
                                  .arg(fileInfo.faces);
                    return false;
                }
                // The STL reader drops faces with repeated corners without telling the
                // importer: count them from the file.
                if (format == QLatin1String("stl"))
                    *degenerate += std::max<qint64>(0, fileInfo.faces - importer.faceCalls());
            }
        }
    } catch (const OpenMeshImportAbort &abort) {
        *reason = abort.reason;
        *offset = abort.offset;
        return false;
    } catch (const std::bad_alloc &) {
        *reason =
            QCoreApplication::translate("OpenMeshFormat", "not enough memory to read the file");
        return false;
    } catch (const std::exception &e) {
        *reason = QCoreApplication::translate("OpenMeshFormat", "OpenMesh failed: %1")
                      .arg(QString::fromLocal8Bit(e.what()));
        return false;
    }
    if (!ok) {
        QString details = openMeshMessages->mid(0, 3).join(QStringLiteral("; "));
        if (details.isEmpty())
            details = QCoreApplication::translate("OpenMeshFormat", "no details");
        *reason = QCoreApplication::translate("OpenMeshFormat",
                                              "OpenMesh could not read the file as %1 (%2)")
                      .arg(formatName(format), details);
        return false;
    }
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
    // Before anything opens it: a FIFO would block, a device never ends.
    if (const QString problem = regularFileProblem(path); !problem.isEmpty())
        return fail(problem);
    const QFileInfo info(path);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return fail(QCoreApplication::translate("OpenMeshFormat", "cannot open the file: %1")
                        .arg(file.errorString()));
    const qint64 size = file.size();
    if (size == 0)
        return fail(QCoreApplication::translate("OpenMeshFormat", "the file is empty"), 0);
    // Mapping keeps a 1M-triangle file out of the heap while it is parsed. What is read is
    // bounded by the size the file had when opened.
    QByteArray bytes;
    const char *data = nullptr;
    if (uchar *mapped = file.map(0, size)) {
        data = reinterpret_cast<const char *>(mapped);
    } else {
        if (size >= (qint64(1) << 31))
            return fail(QCoreApplication::translate("OpenMeshFormat", "the file is too large"));
        bytes = QByteArray(size, Qt::Uninitialized);
        if (file.read(bytes.data(), size) != size)
            return fail(QCoreApplication::translate("OpenMeshFormat", "cannot read the file: %1")
                            .arg(file.errorString()));
        data = bytes.constData();
    }
    progress(1);

    ImportNotes notes{options.notes};
    OpenMeshPolygonSoup soup;
    qint64 degenerate = 0;
    qint64 repaired = 0;
    QStringList openMeshMessages;
    QString reason;
    qint64 offset = -1;
    auto parseProgress = [&](int percent) { progress(1 + percent * 69 / 100); };
    if (format == QLatin1String("obj")) {
        // Marionette's own parser (docs/mesh-import.md: faster, and OpenMesh's reader asserts).
        ObjParser::Report objReport;
        if (!ObjParser::parse(data, size, &soup, &objReport, options.cancel, parseProgress, &reason,
                              &offset))
            return fail(withFormatGuess(reason, data, size, format), offset);
        degenerate = objReport.degenerateFaces;
        repaired = objReport.repairedFaces;
        readMaterialLibraries(info, objReport.materialLibraries, &soup, &notes);
    } else {
        OpenMeshFileInfo fileInfo;
        if (!OpenMeshPrecheck::check(data, size, format, &fileInfo, &reason, &offset))
            return fail(withFormatGuess(reason, data, size, format), offset);
        if (isCancelled(options))
            return fail(QCoreApplication::translate("OpenMeshFormat", "cancelled"));
        progress(5);
        if (format == QLatin1String("stl") && !fileInfo.binary) {
            // OpenMesh's ASCII STL reader took "1e999" and "2 abc 0" without a word.
            if (!StlTextParser::parse(data, size, &soup, &degenerate, options.cancel, parseProgress,
                                      &reason, &offset))
                return fail(reason, offset);
        } else if (!readWithOpenMesh(path, format, fileInfo, data, size, options, &soup,
                                     &degenerate, &repaired, &openMeshMessages, &reason, &offset)) {
            return fail(reason, offset);
        }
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

    // Warnings: data the document does not hold as the file gave it. Notes: normal steps.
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
        if (report.fannedPolygons > 0)
            *warnings << trn("%n polygons have an outline that crosses itself (or is too "
                             "complex to follow); they were split from one corner, and some of "
                             "their triangles may lie outside the outline",
                             report.fannedPolygons);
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
    if (report.polygonsSplit > 0)
        notes.add(QCoreApplication::translate(
                      "OpenMeshFormat",
                      "%1 polygons with more than three corners were split into %2 triangles")
                      .arg(report.polygonsSplit)
                      .arg(report.trianglesFromPolygons));
    if (!report.renamedGroups.isEmpty())
        notes.add(QCoreApplication::translate("OpenMeshFormat",
                                              "group names changed to what MS3D can store: %1")
                      .arg(report.renamedGroups.join(QStringLiteral(", "))));
    if (!report.renamedMaterials.isEmpty())
        notes.add(QCoreApplication::translate("OpenMeshFormat",
                                              "material names changed to what MS3D can store: %1")
                      .arg(report.renamedMaterials.join(QStringLiteral(", "))));
    progress(100);
    return true;
}

} // namespace marionette
