// OpenMesh-based mesh formats (OBJ, OFF, PLY, STL, OM): round trips of generated meshes,
// triangulation, faces OpenMesh rejects, degenerate faces, hostile files, atomic and posed
// export, and (when Assimp is there) an independent reader's view of our exports.

#include "openmeshtestutil.h"

#include "model/deformedmesh.h"
#include "model/documentcontent.h"
#include "model/io/formatregistry.h"
#include "model/io/openmeshformat.h"
#include "model/meshproperties.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <limits>
#include <sys/resource.h>
#include <unistd.h>

#ifdef MARIONETTE_HAVE_ASSIMP
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#endif

using namespace marionette;

using namespace openmeshtest;

class TestOpenMeshFormat : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString path(const QString &name) const { return m_dir.filePath(name); }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void registry()
    {
        for (const char *id : {"obj", "off", "ply", "stl", "om"}) {
            const FileFormat &f = format(id);
            QCOMPARE(f.id(), QString::fromLatin1(id));
            QVERIFY(!f.displayName().isEmpty());
            QCOMPARE(f.extensions(), QStringList(QString::fromLatin1(id)));
            QVERIFY(f.can(FileFormat::Read));
            QVERIFY(f.can(FileFormat::Write));
            QVERIFY(!f.can(FileFormat::Project));
            QCOMPARE(FormatRegistry::instance().formatForPath(
                         QStringLiteral("/x/Model.%1").arg(QString::fromLatin1(id).toUpper()),
                         FileFormat::Read),
                     &f);
        }
        QVERIFY(FormatRegistry::instance()
                    .nameFilters(FileFormat::Write)
                    .join(' ')
                    .contains(QStringLiteral("*.ply")));
    }

    void roundTrip_data()
    {
        QTest::addColumn<QString>("id");
        QTest::addColumn<bool>("normals");
        QTest::addColumn<bool>("perCornerUvs");
        QTest::addColumn<bool>("anyUvs");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("obj") << "obj" << true << true << true << 1e-7;
        QTest::newRow("off") << "off" << true << false << true << 1e-6;
        QTest::newRow("ply") << "ply" << true << false << true << 0.0;
        QTest::newRow("stl") << "stl" << false << false << false << 0.0;
        QTest::newRow("om") << "om" << true << true << true << 0.0;
    }

    void roundTrip()
    {
        QFETCH(QString, id);
        QFETCH(bool, normals);
        QFETCH(bool, perCornerUvs);
        QFETCH(bool, anyUvs);
        QFETCH(double, tolerance);
        const DocumentContent original = contentOf(testmeshes::wavySheet(13, 9));
        const QString file = path(QStringLiteral("sheet.%1").arg(id));
        QVERIFY(writeOk(file, original));
        DocumentContent back;
        QStringList warnings;
        QVERIFY(readOk(file, &back, &warnings));

        QCOMPARE(int(back.mesh.n_vertices()), 13 * 9);
        QCOMPARE(int(back.mesh.n_faces()), 2 * 12 * 8);
        QCOMPARE(meshprops::sourceVertexCount(back.mesh), 13 * 9);
        QCOMPARE(int(back.groups.size()), 1);
        QCOMPARE(back.groups[0].name, QStringLiteral("sheet"));
        QCOMPARE(int(back.groups[0].triangleOrder.size()), 2 * 12 * 8);
        QCOMPARE(int(back.materials.size()), 1);
        QCOMPARE(back.groups[0].materialIndex, 0);
        QVERIFY(back.rig.isEmpty());
        const auto groups = meshprops::faceGroup(back.mesh);
        QVERIFY(std::all_of(groups.begin(), groups.end(), [](int g) { return g == 0; }));

        const std::vector<Corner> expected = corners(original.mesh);
        const std::vector<Corner> actual = corners(back.mesh);
        QCOMPARE(actual.size(), expected.size());
        for (size_t t = 0; t < expected.size() / 3; ++t) {
            const int r = matchRotation(expected, actual, t, tolerance);
            QVERIFY2(r >= 0, qPrintable(QStringLiteral("triangle %1 differs").arg(t)));
            for (int k = 0; k < 3; ++k) {
                const Corner &e = expected[3 * t + k];
                const Corner &a = actual[3 * t + (k + r) % 3];
                if (normals)
                    QVERIFY2(closeEnough(a.vertexNormal, e.vertexNormal, 1e-6),
                             qPrintable(QStringLiteral("normal of triangle %1").arg(t)));
                if (anyUvs)
                    QVERIFY2(closeEnough(a.uv, e.uv, 1e-6),
                             qPrintable(QStringLiteral("uv of triangle %1").arg(t)));
            }
        }
        Q_UNUSED(perCornerUvs);
    }

    void nonAsciiPaths()
    {
        const QString dir = path(QStringLiteral("dossier été"));
        QVERIFY(QDir().mkpath(dir));
        const DocumentContent original = contentOf(testmeshes::wavySheet(4, 3));
        for (const char *id : {"obj", "ply", "om"}) {
            const QString file = dir + QStringLiteral("/modèle ü.%1").arg(QLatin1String(id));
            QVERIFY(writeOk(file, original));
            DocumentContent back;
            QVERIFY(readOk(file, &back));
            QCOMPARE(back.mesh.n_faces(), original.mesh.n_faces());
            QCOMPARE(back.groups[0].name, QStringLiteral("modèle ü"));
        }
    }

    void perCornerUvsSurviveWhereTheFormatHoldsThem()
    {
        // A tube has a UV seam: corners of one vertex with u = 0 and u = 1.
        const DocumentContent original = contentOf(testmeshes::bodyTube(8, 5));
        for (const char *id : {"obj", "om", "ply"}) {
            const QString file = path(QStringLiteral("tube.%1").arg(QLatin1String(id)));
            QStringList writeWarnings;
            QVERIFY(writeOk(file, original, {}, &writeWarnings));
            DocumentContent back;
            QVERIFY(readOk(file, &back));
            const std::vector<Corner> e = corners(original.mesh), a = corners(back.mesh);
            QCOMPARE(a.size(), e.size());
            int seamCornersDiffer = 0;
            for (size_t t = 0; t < e.size() / 3; ++t) {
                const int r = matchRotation(e, a, t, 1e-7);
                QVERIFY(r >= 0);
                for (int k = 0; k < 3; ++k)
                    seamCornersDiffer +=
                        !closeEnough(a[3 * t + (k + r) % 3].uv, e[3 * t + k].uv, 1e-6);
            }
            if (std::strcmp(id, "ply") == 0) {
                // One UV per vertex: the seam corners cannot all survive, and we are told.
                QVERIFY(seamCornersDiffer > 0);
                // One seam vertex per ring of the 8 × 5 tube.
                QVERIFY2(warns(writeWarnings, 5, QStringLiteral("texture")),
                         qPrintable(joined(writeWarnings)));
            } else {
                QCOMPARE(seamCornersDiffer, 0);
            }
        }
    }

    void polygonsAreTriangulated()
    {
        // A quad, a concave pentagon (an arrow notch at corner 3) and a regular hexagon, all in
        // z = 0 facing +z. A fan from corner 0 would put triangles outside the pentagon.
        const QString file = path(QStringLiteral("polygons.obj"));
        writeBytes(file, "# quads and n-gons\n"
                         "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"            // 1-4 quad
                         "v 2 0 0\nv 4 0 0\nv 4 2 0\nv 3 0.5 0\nv 2 2 0\n" // 5-9 pentagon
                         "v 6 0 0\nv 7 0.5 0\nv 7 1.5 0\nv 6 2 0\nv 5 1.5 0\nv 5 0.5 0\n" // hexagon
                         "f 1 2 3 4\n"
                         "f 9 5 6 7 8\n" // starts at a corner a fan would get wrong
                         "f 10 11 12 13 14 15\n");
        DocumentContent content;
        QStringList warnings, notes;
        ReadOptions options;
        options.notes = &notes;
        QVERIFY(readOk(file, &content, &warnings, options));
        QCOMPARE(int(content.mesh.n_faces()), 2 + 3 + 4);
        QCOMPARE(int(content.mesh.n_vertices()), 15);
        // Splitting polygons is a normal import step: a note, not a warning (issue 10 §6).
        QVERIFY2(warnings.isEmpty(), qPrintable(joined(warnings)));
        QVERIFY2(warns(notes, 3, QStringLiteral("polygon")), qPrintable(joined(notes)));
        QVERIFY2(warns(notes, 9, QStringLiteral("triangle")), qPrintable(joined(notes)));
        // Areas: every triangle faces +z and the areas add up to each polygon's area.
        double area[3] = {0, 0, 0};
        const int polygonOf[15] = {0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2};
        for (auto face : content.mesh.faces()) {
            Eigen::Vector3d p[3];
            int k = 0;
            for (auto vh : content.mesh.fv_range(face))
                p[k++] = position(content.mesh, vh);
            const double z = (p[1] - p[0]).cross(p[2] - p[0]).z() / 2.0;
            QVERIFY2(z > 0, "a triangle is flipped or degenerate");
            area[polygonOf[content.mesh.fv_range(face).begin()->idx()]] += z;
        }
        QCOMPARE(area[0], 1.0);
        QVERIFY(std::abs(area[1] - 2.5) < 1e-9); // 2x2 square minus the notch (area 1.5)
        QVERIFY(std::abs(area[2] - 3.0) < 1e-9);
    }

    void complexEdgeKeepsEveryFace()
    {
        // Three triangles on the edge 1-2 (a "book" of pages) plus a fourth using vertex 1.
        const QString file = path(QStringLiteral("complex.obj"));
        writeBytes(file, "v 0 0 0\nv 0 1 0\nv 1 0 0\nv -1 0 0\nv 0 0 1\nv 1 1 1\n"
                         "f 1 2 3\nf 2 1 4\nf 1 2 5\nf 1 3 6\n");
        DocumentContent content;
        QStringList warnings;
        QVERIFY(readOk(file, &content, &warnings));
        const Mesh &mesh = content.mesh;
        QCOMPARE(int(mesh.n_faces()), 4);
        QCOMPARE(meshprops::sourceVertexCount(mesh), 6);
        QVERIFY(int(mesh.n_vertices()) > 6);
        const int duplicated = (int(mesh.n_vertices()) - 6) / 3;
        QCOMPARE(int(mesh.n_vertices()) - 6, 3 * duplicated);
        QVERIFY2(warns(warnings, duplicated, QStringLiteral("copies")),
                 qPrintable(joined(warnings)));
        // Duplicates map back to the file's vertices; every face still uses the file's corners.
        const auto source = meshprops::sourceVertex(mesh);
        for (int v = 6; v < int(mesh.n_vertices()); ++v) {
            QVERIFY(source[v] >= 0 && source[v] < 6);
            QCOMPARE(position(mesh, OpenMesh::VertexHandle(v)),
                     position(mesh, OpenMesh::VertexHandle(source[v])));
        }
        const int expected[4][3] = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {0, 2, 5}};
        for (auto face : mesh.faces()) {
            std::vector<int> got;
            for (auto vh : mesh.fv_range(face))
                got.push_back(source[vh.idx()]);
            const int *e = expected[face.idx()];
            const bool rotated = (got == std::vector<int>{e[0], e[1], e[2]}) ||
                                 (got == std::vector<int>{e[1], e[2], e[0]}) ||
                                 (got == std::vector<int>{e[2], e[0], e[1]});
            QVERIFY2(rotated, qPrintable(QStringLiteral("face %1").arg(face.idx())));
        }

        // Exports write the file's vertices only, and a reload rebuilds the same mesh.
        const QString exported = path(QStringLiteral("complex-out.obj"));
        QVERIFY(writeOk(exported, content));
        const QByteArray text = readBytes(exported);
        QCOMPARE(int(text.count("\nv ")) + int(text.startsWith("v ")), 6);
        DocumentContent again;
        QVERIFY(readOk(exported, &again));
        QCOMPARE(int(again.mesh.n_faces()), 4);
        QCOMPARE(meshprops::sourceVertexCount(again.mesh), 6);
        QCOMPARE(again.mesh.n_vertices(), mesh.n_vertices());

        // OM holds OpenMesh's topology with the duplicates, and maps them back on reading.
        const QString om = path(QStringLiteral("complex.om"));
        QVERIFY(writeOk(om, content));
        DocumentContent fromOm;
        QVERIFY(readOk(om, &fromOm));
        QCOMPARE(int(fromOm.mesh.n_faces()), 4);
        QCOMPARE(meshprops::sourceVertexCount(fromOm.mesh), 6);
        QCOMPARE(fromOm.mesh.n_vertices(), mesh.n_vertices());
    }

    void inconsistentWindingKeepsEveryFace_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("bytes");
        // Two triangles on edge 0-1 listed in the same direction: OpenMesh refuses the second.
        QTest::newRow("obj") << "winding.obj"
                             << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                           "f 1 2 3\nf 1 2 4\nf 3 2 4\n");
        QTest::newRow("off") << "winding.off"
                             << QByteArray("OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
                                           "3 0 1 2\n3 0 1 3\n3 2 1 3\n");
    }

    void inconsistentWindingKeepsEveryFace()
    {
        QFETCH(QString, name);
        QFETCH(QByteArray, bytes);
        const QString file = path(name);
        writeBytes(file, bytes);
        DocumentContent content;
        QStringList warnings;
        QVERIFY(readOk(file, &content, &warnings));
        QCOMPARE(int(content.mesh.n_faces()), 3);
        QCOMPARE(meshprops::sourceVertexCount(content.mesh), 4);
        const int duplicated = (int(content.mesh.n_vertices()) - 4) / 3;
        QVERIFY(duplicated >= 1);
        QVERIFY2(warns(warnings, duplicated, QStringLiteral("copies")),
                 qPrintable(joined(warnings)));
        const auto source = meshprops::sourceVertex(content.mesh);
        for (int v = 4; v < int(content.mesh.n_vertices()); ++v)
            QVERIFY(source[v] >= 0 && source[v] < 4);
    }

    void degenerateFacesAreSkippedAndCounted_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<int>("kept");
        QTest::addColumn<int>("skipped");
        QTest::newRow("obj repeated corner") << "degenerate.obj"
                                             << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                                           "f 1 2 3\nf 2 4 4\nf 3 3 3\nf 2 4 3\n")
                                             << 2 << 2;
        QTest::newRow("off repeated corner")
            << "degenerate.off"
            << QByteArray("OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
                          "3 0 1 2\n3 1 3 3\n3 1 3 2\n")
            << 2 << 1;
        QTest::newRow("off quad with a repeat") // 4 corners, 3 distinct: kept as a triangle
            << "repeat.off" << QByteArray("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n4 0 1 1 2\n")
            << 1 << 0;
    }

    void degenerateFacesAreSkippedAndCounted()
    {
        QFETCH(QString, name);
        QFETCH(QByteArray, bytes);
        QFETCH(int, kept);
        QFETCH(int, skipped);
        writeBytes(path(name), bytes);
        DocumentContent content;
        QStringList warnings;
        QVERIFY(readOk(path(name), &content, &warnings));
        QCOMPARE(int(content.mesh.n_faces()), kept);
        if (skipped > 0)
            QVERIFY2(warns(warnings, skipped, QStringLiteral("skipped")),
                     qPrintable(joined(warnings)));
        else
            QVERIFY2(!joined(warnings).contains(QStringLiteral("skipped")),
                     qPrintable(joined(warnings)));
    }

    void missingMaterialLibraryIsANoteNotNoise()
    {
        // A missing material library only costs colours: a note naming it, and nothing on
        // stderr (OpenMesh's reader used to print there).
        const QString file = path(QStringLiteral("mtl.obj"));
        writeBytes(file, "mtllib nowhere.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl skin\nf 1 2 3\n");
        const QString captured = path(QStringLiteral("stderr.txt"));
        fflush(stderr);
        const int saved = dup(2);
        const int fd =
            open(QFile::encodeName(captured).constData(), O_CREAT | O_TRUNC | O_WRONLY, 0600);
        QVERIFY(saved >= 0 && fd >= 0);
        dup2(fd, 2);
        DocumentContent content;
        QStringList warnings, notes;
        ReadOptions options;
        options.notes = &notes;
        IoError error;
        const bool ok = FormatRegistry::readFile(file, &content, &error, &warnings, options);
        std::cerr.flush();
        fflush(stderr);
        dup2(saved, 2);
        ::close(fd);
        ::close(saved);
        QVERIFY2(ok, qPrintable(error.message()));
        QVERIFY2(warnings.isEmpty(), qPrintable(joined(warnings)));
        QVERIFY2(joined(notes).contains(QStringLiteral("nowhere.mtl")), qPrintable(joined(notes)));
        QCOMPARE(readBytes(captured), QByteArray());
    }

    void progressAndCancel()
    {
        const QString file = path(QStringLiteral("progress.obj"));
        QVERIFY(writeOk(file, contentOf(testmeshes::wavySheet(120, 120))));
        std::vector<int> seen;
        ReadOptions options;
        options.progress = [&seen](int p) { seen.push_back(p); };
        DocumentContent content;
        QVERIFY(readOk(file, &content, nullptr, options));
        QVERIFY(seen.size() >= 3);
        QVERIFY(std::is_sorted(seen.begin(), seen.end()));
        QCOMPARE(seen.back(), 100);

        std::atomic<bool> cancel{true};
        options.cancel = &cancel;
        IoError error;
        QStringList warnings;
        QVERIFY(!FormatRegistry::readFile(file, &content, &error, &warnings, options));
        QVERIFY(error.reason.contains(QStringLiteral("cancelled")));
        // Cancelled while OpenMesh reads: the importer stops it.
        cancel = false;
        ReadOptions late;
        late.cancel = &cancel;
        late.progress = [&cancel](int p) {
            if (p > 10)
                cancel = true;
        };
        QVERIFY(!FormatRegistry::readFile(file, &content, &error, &warnings, late));
        QVERIFY(error.reason.contains(QStringLiteral("cancelled")));
    }

    void failedWriteKeepsThePreviousFile()
    {
        const QString file = path(QStringLiteral("keep.obj"));
        const QByteArray before("# the user's previous file\n");
        writeBytes(file, before);
        const DocumentContent big = contentOf(testmeshes::wavySheet(60, 60));
        IoError error;
        QStringList warnings;
        for (const char *id : {"obj", "ply", "stl", "om", "off"}) {
            const QString target = path(QStringLiteral("keep.%1").arg(QLatin1String(id)));
            writeBytes(target, before);
            // Disk full: a file size limit makes write() fail (works for root, unlike
            // permissions).
            struct rlimit old;
            QCOMPARE(getrlimit(RLIMIT_FSIZE, &old), 0);
            const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
            struct rlimit limited = old;
            limited.rlim_cur = 4096;
            QCOMPARE(setrlimit(RLIMIT_FSIZE, &limited), 0);
            const bool written = format(id).write(target, big, {}, &error, &warnings);
            QCOMPARE(setrlimit(RLIMIT_FSIZE, &old), 0);
            std::signal(SIGXFSZ, oldHandler);
            QVERIFY(!written);
            QCOMPARE(error.file, target);
            QVERIFY(!error.reason.isEmpty());
            QCOMPARE(readBytes(target), before);
        }
        // No temporary files left behind.
        for (const QString &entry : QDir(m_dir.path()).entryList(QDir::Files))
            QVERIFY2(!entry.contains(QLatin1Char('~')) && entry.count(QLatin1Char('.')) <= 1,
                     qPrintable(entry));
        if (geteuid() != 0) { // root ignores directory permissions
            const QString dir = path(QStringLiteral("readonly"));
            QDir().mkpath(dir);
            const QString inside = dir + QStringLiteral("/model.obj");
            writeBytes(inside, before);
            QFile::setPermissions(dir, QFileDevice::ReadOwner | QFileDevice::ExeOwner);
            QVERIFY(!format("obj").write(inside, big, {}, &error, &warnings));
            QFile::setPermissions(dir, QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                           QFileDevice::ExeOwner);
            QCOMPARE(readBytes(inside), before);
        }
        QVERIFY(!format("obj").write(path(QStringLiteral("no/such/dir/x.obj")), big, {}, &error,
                                     &warnings));
        QVERIFY(error.file.endsWith(QStringLiteral("x.obj")));
        // A successful write replaces the file.
        QVERIFY(format("obj").write(file, big, {}, &error, &warnings));
        QVERIFY(readBytes(file) != before);
    }

    void posedExportIsTheSkinnedMesh_data()
    {
        QTest::addColumn<QString>("id");
        QTest::newRow("obj") << "obj";
        QTest::newRow("ply") << "ply";
    }

    void posedExportIsTheSkinnedMesh()
    {
        QFETCH(QString, id);
        const DocumentContent content = testmeshes::riggedBody(24, 20, true, 7);
        const QString rest = path(QStringLiteral("rest.%1").arg(id));
        const QString posed = path(QStringLiteral("posed.%1").arg(id));
        QVERIFY(writeOk(rest, content));
        WriteOptions options;
        options.posed = true;
        QVERIFY(writeOk(posed, content, options));
        DocumentContent restBack, posedBack;
        QVERIFY(readOk(rest, &restBack));
        QVERIFY(readOk(posed, &posedBack));
        QCOMPARE(restBack.mesh.n_vertices(), content.mesh.n_vertices());
        QCOMPARE(posedBack.mesh.n_vertices(), content.mesh.n_vertices());
        // Rest export = the rest mesh; posed export = the double-precision reference skinning.
        const std::vector<Eigen::Vector3d> expected =
            testmeshes::referenceSkinning(content.mesh, content.rig);
        const std::vector<Eigen::Vector3d> expectedNormals =
            testmeshes::referenceSkinning(content.mesh, content.rig, true);
        double maxMoved = 0.0;
        for (auto vh : content.mesh.vertices()) {
            const Eigen::Vector3d original = position(content.mesh, vh);
            QVERIFY((position(restBack.mesh, vh) - original).norm() < 1e-6);
            const Eigen::Vector3d p = position(posedBack.mesh, vh);
            QVERIFY2((p - expected[vh.idx()]).norm() < 2e-5,
                     qPrintable(QStringLiteral("vertex %1").arg(vh.idx())));
            const OpenMesh::Vec3f n = posedBack.mesh.normal(vh);
            QVERIFY((Eigen::Vector3d(n[0], n[1], n[2]) - expectedNormals[vh.idx()].normalized())
                        .norm() < 1e-4);
            maxMoved = std::max(maxMoved, (p - original).norm());
        }
        QVERIFY2(maxMoved > 0.05, "the pose did not move the mesh");
        QCOMPARE(posedBack.mesh.n_faces(), restBack.mesh.n_faces());
    }

#ifdef MARIONETTE_HAVE_ASSIMP
    void assimpReadsOurExports_data()
    {
        QTest::addColumn<QString>("id");
        QTest::addColumn<bool>("checkVertices"); // STL/OFF readers make vertices per corner
        QTest::newRow("obj") << "obj" << true;
        QTest::newRow("ply") << "ply" << true;
        QTest::newRow("stl") << "stl" << false;
        QTest::newRow("off") << "off" << false;
    }

    void assimpReadsOurExports()
    {
        QFETCH(QString, id);
        QFETCH(bool, checkVertices);
        const DocumentContent content = contentOf(testmeshes::wavySheet(17, 11));
        const QString file = path(QStringLiteral("assimp.%1").arg(id));
        QVERIFY(writeOk(file, content));
        Assimp::Importer importer;
        const aiScene *scene = importer.ReadFile(QFile::encodeName(file).toStdString(),
                                                 aiProcess_JoinIdenticalVertices);
        QVERIFY2(scene, importer.GetErrorString());
        unsigned faces = 0, vertices = 0;
        for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
            faces += scene->mMeshes[m]->mNumFaces;
            vertices += scene->mMeshes[m]->mNumVertices;
        }
        QCOMPARE(int(faces), int(content.mesh.n_faces()));
        if (checkVertices)
            QCOMPARE(int(vertices), int(content.mesh.n_vertices()));
        // Same first triangle corners (Assimp's own parsing of our numbers).
        const aiMesh *mesh = scene->mMeshes[0];
        const aiFace &face = mesh->mFaces[0];
        QCOMPARE(int(face.mNumIndices), 3);
        const std::vector<Corner> expected = corners(content.mesh);
        for (int k = 0; k < 3; ++k) {
            const aiVector3D &p = mesh->mVertices[face.mIndices[k]];
            QVERIFY(closeEnough(Eigen::Vector3d(p.x, p.y, p.z), expected[k].position, 1e-6));
        }
    }
#endif
};

QTEST_GUILESS_MAIN(TestOpenMeshFormat)
#include "tst_openmeshformat.moc"
