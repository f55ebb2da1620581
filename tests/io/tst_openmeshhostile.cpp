// Hostile and broken files for the OpenMesh formats: each fails with a message naming the file
// and the problem, never crashes, never allocates by a header's word, and leaves the caller's
// content untouched.

#include "openmeshtestutil.h"

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <limits>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

using namespace marionette;
using namespace openmeshtest;

class TestOpenMeshHostile : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString path(const QString &name) const { return m_dir.filePath(name); }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void hostileFilesFailWithAMessage_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("expected"); // a word the reason must contain

        // A valid binary PLY triangle, then cut short.
        QByteArray ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                         "property float x\nproperty float y\nproperty float z\n"
                         "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
        for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
            ply += raw(f);
        QByteArray face(1, char(3));
        for (int i : {0, 1, 2})
            face += raw(i);
        QByteArray nanPly = ply;
        const float nan = std::numeric_limits<float>::quiet_NaN();
        std::memcpy(nanPly.data() + nanPly.indexOf("end_header\n") + 11 + 4, &nan, 4);
        nanPly += face;
        ply += face;

        QByteArray stl(80, ' ');
        stl += raw(quint32(2));
        for (int t = 0; t < 2; ++t) {
            for (float f : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, float(t), 1.f, 0.f})
                stl += raw(f);
            stl += QByteArray(2, '\0');
        }

        QTest::newRow("missing file") << "missing.obj" << QByteArray() << "does not exist";
        QTest::newRow("empty obj") << "empty.obj" << QByteArray("") << "empty";
        QTest::newRow("empty ply") << "empty.ply" << QByteArray("") << "empty";
        QTest::newRow("truncated binary ply")
            << "cut.ply" << ply.left(ply.size() - 7) << "truncated";
        QTest::newRow("truncated ply header") << "header.ply" << ply.left(60) << "end_header";
        QTest::newRow("truncated binary stl")
            << "cut.stl" << stl.left(stl.size() - 20) << "binary STL";
        QTest::newRow("text garbage as obj")
            << "garbage.obj" << QByteArray("Dear user,\nthis is not a mesh at all.\n") << "OBJ";
        QTest::newRow("binary garbage as obj")
            << "binary.obj" << QByteArray("\x01\x02\x00\xff", 4) << "binary";
        QTest::newRow("obj without faces")
            << "points.obj" << QByteArray("v 0 0 0\nv 1 0 0\n") << "no faces";
        QTest::newRow("nan in binary ply") << "nan.ply" << nanPly << "finite";
        QTest::newRow("nan in obj")
            << "nan.obj" << QByteArray("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n") << "line 2";
        QTest::newRow("infinity in off")
            << "inf.off" << QByteArray("OFF\n3 1 0\n0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n")
            << "vertex 1";
        QTest::newRow("obj index out of range")
            << "range.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n")
            << "vertex 9";
        QTest::newRow("obj index out of range with uv")
            << "rangeuv.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 7/1\n")
            << "vertex 7";
        QTest::newRow("obj index zero")
            << "zero.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n") << "vertex 0";
        QTest::newRow("off index out of range")
            << "range.off" << QByteArray("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n")
            << "vertex 5";
        QTest::newRow("off huge counts")
            << "huge.off" << QByteArray("OFF\n2000000000 1 0\n") << "2000000000";
        QTest::newRow("off huge face")
            << "hugeface.off"
            << QByteArray("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n4000000000 0 1 2\n")
            << "corners";
        QTest::newRow("off negative count")
            << "negative.off" << QByteArray("OFF\n-3 1 0\n0 0 0\n") << "counts";
        QTest::newRow("off truncated")
            << "cut.off" << QByteArray("OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1")
            << "truncated";
        QTest::newRow("ply huge count")
            << "huge.ply"
            << QByteArray("ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\n"
                          "property float y\nproperty float z\nelement face 1\n"
                          "property list uchar int vertex_indices\nend_header\n0 0 0\n")
            << "truncated";
        QTest::newRow("ply huge list")
            << "hugelist.ply"
            << QByteArray("ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                          "property float x\nproperty float y\nproperty float z\n"
                          "element face 1\nproperty list int int vertex_indices\nend_header\n") +
                   QByteArray(36, '\0') + raw(qint32(0x7fffffff)) + QByteArray(12, '\0')
            << "list";
        QTest::newRow("obj content named ply")
            << "wrong.ply" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n") << "OBJ";
        QTest::newRow("om garbage")
            << "garbage.om" << QByteArray("OMX\x01garbagegarbage", 18) << "OpenMesh";
        QByteArray om("OMT\x42", 4);
        om += raw(quint32(1000000)) + raw(quint32(1)) + raw(quint32(3));
        QTest::newRow("om huge header") << "huge.om" << om << "1000000";
        // Found by fuzz_om: OpenMesh's OMReader asserts that vertex positions are 3D
        // (OMReader.cc:313); a 2D position chunk is refused before it reads.
        QByteArray om2d("OMT\x42", 4);
        om2d += raw(quint32(3)) + raw(quint32(1)) + raw(quint32(3));
        om2d += raw(quint16((1 << 10) | (1 << 11))) + QByteArray(64, '\0');
        QTest::newRow("om 2d positions") << "flat.om" << om2d << "dimensional";
        // Found by fuzz_ply_ascii and fuzz_ply_binary: a format line whose version OpenMesh
        // cannot read sent its header parser into an endless loop.
        const QByteArray plyBody = "element vertex 3\nproperty float x\nproperty float y\n"
                                   "property float z\nelement face 1\n"
                                   "property list uchar int vertex_indices\nend_header\n";
        QTest::newRow("ply format version not a number")
            << "version.ply"
            << QByteArray("ply\nformat ascii ply\nformat ascii 1.0\n") + plyBody +
                   "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
            << "format line";
        QTest::newRow("ply binary format version garbage")
            << "version2.ply" << QByteArray("ply\nformat binary_big_endian \x89\xb0\n") + plyBody
            << "format line";
        // Found by fuzz_om: Marionette's group list ("marionette:groups", a mesh property) given
        // as a vertex property; format 2.2 made a string property of it for the vertices and
        // OpenMesh asserted on its size (OMReader.cc:812).
        const QByteArray groupsOnVertices =
            QByteArray::fromHex("4f4d54420500000003000000070000000016000000400000000000000000000080"
                                "4000000000000000000000"
                                "80400000004000000000000040400000003f000000000000004000000040000000"
                                "0020160000000000000000"
                                "0000803f00000000000000000000803f00000000000000000000803f0000000000"
                                "0000000000803f00000000"
                                "000000000000803ff8160204000d03ff0400010004ff0003000600010801010300"
                                "ff0503010a03020c020207"
                                "01ff0903020b02ffe00603070b0d01e80604080cc200186d6172696f6e65747465"
                                "3a736f757263655f766572"
                                "74657807696e7433325f7414000000000000000100000002000000030000000400"
                                "0000ca00106d6172696f6e"
                                "657474653a67726f757007696e7433325f740c0000000000000000000000000000"
                                "00c6001e6d6172696f6e65"
                                "7474653a736f757263655f7665727465785f636f756e7407696e7433325f740400"
                                "000005000000c3c0116d61"
                                "72696f6e657474653a67726f7570730b7374643a3a737472696e67120000001000"
                                "636f6e6361766509646566"
                                "61756c740a1c00");
        QTest::newRow("om group list on vertices")
            << "groups.om" << groupsOnVertices << "group list";
        QTest::newRow("folder") << "folder.obj" << QByteArray() << "folder";

        // Issue 10 §1: face lines OpenMesh's OBJ reader asserted on (OBJReader.cc:633,
        // '!vhandles.empty()'), which killed the editor. They are errors naming the line.
        const QByteArray triangleWithUvs("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n");
        QTest::newRow("obj stray bytes in a face")
            << "stray.obj" << triangleWithUvs + QByteArray("f \x80\x7f\x801 2/2/1 3/3/1\n")
            << "line 7";
        QTest::newRow("obj face corner without a vertex")
            << "slash.obj" << triangleWithUvs + QByteArray("f /1 2/2/1 3/3/1\n") << "line 7";
        // ASCII STL numbers are checked like OBJ/OFF/PLY ones (1e999 became 3.4e38, "2 abc 0"
        // became (2, 0, 0), both silently).
        auto asciiStl = [](const char *vertex) {
            return QByteArray("solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex ") +
                   vertex + "\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
        };
        QTest::newRow("stl ascii out of range") << "range.stl" << asciiStl("1e999 0 0") << "line 5";
        QTest::newRow("stl ascii not a number") << "abc.stl" << asciiStl("2 abc 0") << "line 5";
        QTest::newRow("stl ascii nan") << "nan.stl" << asciiStl("nan 0 0") << "line 5";
        QTest::newRow("stl ascii missing coordinate") << "short.stl" << asciiStl("1 0") << "line 5";
    }

    void hostileFilesFailWithAMessage()
    {
        QFETCH(QString, name);
        QFETCH(QByteArray, bytes);
        QFETCH(QString, expected);
        const QString file = path(name);
        if (name == QLatin1String("folder.obj"))
            QDir().mkpath(file);
        else if (name != QLatin1String("missing.obj"))
            writeBytes(file, bytes);

        // What a failed load must leave alone.
        DocumentContent content = contentOf(testmeshes::wavySheet(3, 3));
        content.groups[0].name = QStringLiteral("untouched");
        const int faces = int(content.mesh.n_faces());
        IoError error;
        QStringList warnings;
        const long memoryBefore = peakMemoryKb();
        QVERIFY(!FormatRegistry::readFile(file, &content, &error, &warnings));
        QVERIFY2(peakMemoryKb() - memoryBefore < 256 * 1024, "the read allocated hundreds of MB");
        QCOMPARE(error.file, file);
        QVERIFY(error.message().contains(file));
        QVERIFY2(error.reason.contains(expected, Qt::CaseInsensitive), qPrintable(error.message()));
        QCOMPARE(content.groups[0].name, QStringLiteral("untouched"));
        QCOMPARE(int(content.mesh.n_faces()), faces);
    }

    void specialFilesAreRefused_data();
    void specialFilesAreRefused();
};

// Issue 10 §1: a path that is not a regular file is refused before anything reads it (a link to
// /dev/zero aborted with std::bad_alloc; a FIFO blocked the reader for ever).
void TestOpenMeshHostile::specialFilesAreRefused_data()
{
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("extension");
    for (const char *kind : {"device", "folder", "fifo"}) {
        for (const char *extension : {"ms3d", "obj", "off", "ply", "stl", "om"})
            QTest::addRow("%s .%s", kind, extension)
                << QString::fromLatin1(kind) << QString::fromLatin1(extension);
    }
}

void TestOpenMeshHostile::specialFilesAreRefused()
{
    QFETCH(QString, kind);
    QFETCH(QString, extension);
    const QString file = path(QStringLiteral("%1.%2").arg(kind, extension));
    QFile::remove(file);
    if (kind == QLatin1String("device"))
        QVERIFY(QFile::link(QStringLiteral("/dev/zero"), file));
    else if (kind == QLatin1String("folder"))
        QVERIFY(QDir().mkpath(file));
    else
        QCOMPARE(mkfifo(QFile::encodeName(file).constData(), 0600), 0);

    // A reader that blocks on the FIFO is released after a few seconds (then it sees an empty
    // file), so a regression fails the test instead of hanging it.
    std::atomic<bool> done{false};
    std::thread release([&] {
        for (int i = 0; i < 100 && !done; ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        while (!done) {
            const int fd = ::open(QFile::encodeName(file).constData(), O_WRONLY | O_NONBLOCK);
            if (fd >= 0)
                ::close(fd);
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
    });
    DocumentContent content = contentOf(testmeshes::wavySheet(3, 3));
    IoError error;
    QStringList warnings;
    const long memoryBefore = peakMemoryKb();
    const bool read = FormatRegistry::readFile(file, &content, &error, &warnings);
    done = true;
    release.join();
    QVERIFY(!read);
    QVERIFY2(peakMemoryKb() - memoryBefore < 64 * 1024, "the read allocated by the file's word");
    QCOMPARE(error.file, file);
    QVERIFY2(error.reason.contains(QStringLiteral("not a file")), qPrintable(error.message()));
    QCOMPARE(int(content.mesh.n_faces()), 2 * 2 * 2);
}

QTEST_GUILESS_MAIN(TestOpenMeshHostile)
#include "tst_openmeshhostile.moc"
