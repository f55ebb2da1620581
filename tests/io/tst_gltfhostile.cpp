// Damaged and hostile glTF: every case gives an error that names the file and the problem, no
// crash (this suite also runs under AddressSanitizer + UBSan, tools/dev.sh), and leaves the
// target document untouched. Cases are small files built here: bad accessors, out-of-range
// indices, huge counts, a missing .bin, truncated and lying .glb headers, deep JSON, node cycles.
#include "gltftestutil.h"

#include "model/io/gltfreader.h"
#include "model/io/gltfwriter.h"

#include <QJsonArray>
#include <QTemporaryDir>

using namespace marionette;
using namespace gltftest;

namespace {

/// A valid one-triangle glTF (JSON with an embedded buffer) whose parts the cases break.
QJsonObject triangle(quint16 lastIndex = 2)
{
    QByteArray bin;
    const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const quint16 indices[] = {0, 1, lastIndex, 0};
    bin.append(reinterpret_cast<const char *>(positions), sizeof positions);
    bin.append(reinterpret_cast<const char *>(indices), sizeof indices);
    const QString uri = QStringLiteral("data:application/octet-stream;base64,") +
                        QString::fromLatin1(bin.toBase64());
    return QJsonDocument::fromJson(QStringLiteral(R"({
      "asset": {"version": "2.0"},
      "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "buffers": [{"byteLength": 44, "uri": "%1"}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                      {"buffer": 0, "byteOffset": 36, "byteLength": 8}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                     "min": [0, 0, 0], "max": [1, 1, 0]},
                    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]
    })")
                                       .arg(uri)
                                       .toUtf8())
        .object();
}

QByteArray json(const QJsonObject &o)
{
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

/// `o` with `path` ("accessors/0/count") set to `value`.
QJsonObject with(QJsonObject o, const QStringList &path, const QJsonValue &value)
{
    if (path.size() == 1) {
        o[path[0]] = value;
        return o;
    }
    QJsonValue child = o[path[0]];
    if (child.isArray()) {
        QJsonArray a = child.toArray();
        const int i = path[1].toInt();
        a[i] = path.size() == 2 ? value : QJsonValue(with(a[i].toObject(), path.mid(2), value));
        o[path[0]] = a;
    } else {
        o[path[0]] = with(child.toObject(), path.mid(1), value);
    }
    return o;
}

/// A GLB container around `json` and `bin` (chunks padded as glTF requires).
QByteArray glb(QByteArray json, QByteArray bin)
{
    while (json.size() % 4)
        json.append(' ');
    while (bin.size() % 4)
        bin.append('\0');
    QByteArray out("glTF");
    auto u32 = [&out](quint32 v) { out.append(reinterpret_cast<const char *>(&v), 4); };
    u32(2);
    u32(quint32(12 + 8 + json.size() + (bin.isEmpty() ? 0 : 8 + bin.size())));
    u32(quint32(json.size()));
    u32(0x4E4F534A);
    out += json;
    if (!bin.isEmpty()) {
        u32(quint32(bin.size()));
        u32(0x004E4942);
        out += bin;
    }
    return out;
}

} // namespace

class TestGltfHostile : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void theBaseCaseIsValid()
    {
        DocumentContent c;
        IoError error;
        QVERIFY2(readGltf(json(triangle()), QStringLiteral("ok.gltf"), {}, &c, &error, nullptr),
                 qPrintable(error.message()));
        QCOMPARE(c.mesh.n_faces(), size_t(1));
    }

    void hostileFilesAreRefused_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("expected"); // part of the message
        const QJsonObject t = triangle();
        QTest::newRow("empty") << QByteArray() << "empty";
        QTest::newRow("not JSON") << QByteArray("{\"asset\": ") << "glTF";
        QTest::newRow("no version") << json(with(t, {"asset"}, QJsonObject{})) << "glTF";
        QTest::newRow("huge count")
            << json(with(t, {"accessors", "0", "count"}, 4000000000.0)) << "accessor 0";
        QTest::newRow("count beyond view")
            << json(with(t, {"accessors", "0", "count"}, 300)) << "accessor 0";
        QTest::newRow("offset beyond buffer")
            << json(with(t, {"bufferViews", "0", "byteOffset"}, 1 << 30)) << "accessor 0";
        QTest::newRow("view beyond buffer")
            << json(with(t, {"bufferViews", "1", "byteLength"}, 4096)) << "accessor 1";
        QTest::newRow("missing view")
            << json(with(t, {"accessors", "0", "bufferView"}, 7)) << "buffer view 7";
        QTest::newRow("missing accessor")
            << json(with(t, {"meshes", "0", "primitives", "0", "indices"}, 9)) << "accessor";
        QTest::newRow("wrong type")
            << json(with(t, {"accessors", "0", "type"}, "VEC2")) << "components";
        QTest::newRow("bad component type")
            << json(with(t, {"accessors", "0", "componentType"}, 1234)) << "componentType";
        QTest::newRow("integer positions")
            << json(with(t, {"accessors", "0", "componentType"}, 5125)) << "accessor 0";
        QTest::newRow("huge stride")
            << json(with(t, {"bufferViews", "0", "byteStride"}, 1 << 20)) << "byteStride";
        QTest::newRow("stride past the view")
            << json(with(t, {"bufferViews", "0", "byteStride"}, 248)) << "accessor 0";
        QTest::newRow("missing buffer")
            << json(with(t, {"bufferViews", "0", "buffer"}, 3)) << "glTF";
        QTest::newRow("index out of range") << json(triangle(7)) << "index 7";
        QTest::newRow("node cycle")
            << json(with(with(t, {"nodes"},
                              QJsonArray{QJsonObject{{"children", QJsonArray{1}}},
                                         QJsonObject{{"children", QJsonArray{0}}}}),
                         {"scenes", "0", "nodes"}, QJsonArray{0}))
            << "node";
        QTest::newRow("child does not exist")
            << json(with(t, {"nodes", "0", "children"}, QJsonArray{5})) << "node 0";
        QTest::newRow("bad skin joint")
            << json(with(with(t, {"skins"}, QJsonArray{QJsonObject{{"joints", QJsonArray{4}}}}),
                         {"nodes", "0", "skin"}, 0))
            << "skin 0";
        QTest::newRow("NaN translation")
            << QByteArray(json(t)).replace("{\"mesh\":0}",
                                           "{\"mesh\":0,\"translation\":[1e999,0,0]}")
            << "number";
        // Found by fuzz_gltfreader: finite node translations whose sum leaves float range, so
        // the joint's inverse bind matrix could not be written.
        QTest::newRow("joint beyond float range")
            << json(
                   with(with(with(t, {"nodes"},
                                  QJsonArray{QJsonObject{{"mesh", 0}, {"skin", 0}},
                                             QJsonObject{{"translation", QJsonArray{3e38, 0, 0}},
                                                         {"children", QJsonArray{2}}},
                                             QJsonObject{{"translation", QJsonArray{3e38, 0, 0}}}}),
                             {"skins"}, QJsonArray{QJsonObject{{"joints", QJsonArray{1, 2}}}}),
                        {"scenes", "0", "nodes"}, QJsonArray{0, 1}))
            << "32-bit floats";
        QByteArray deep(100000, '[');
        QTest::newRow("deep JSON")
            << QByteArray(json(t)).replace("\"asset\"", "\"extras\":" + deep + ",\"asset\"")
            << "nested";
        const QByteArray bin(64, '\0');
        QTest::newRow("truncated glb") << glb(json(t), bin).left(40) << "truncated";
        QByteArray lying = glb(json(t), bin);
        *reinterpret_cast<quint32 *>(lying.data() + 12) = 0x7fffffff; // JSON chunk length
        QTest::newRow("glb chunk longer than file") << lying << "chunk";
        QByteArray version = glb(json(t), bin);
        version[4] = 1;
        QTest::newRow("glb version 1") << version << "version";
        QTest::newRow("glb header only") << QByteArray("glTF\x02\0\0\0", 8) << "truncated";
    }
    void hostileFilesAreRefused()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, expected);
        DocumentContent c = makeTube(4, 2, 2, 1);
        const QByteArray before = Document::fingerprint(c);
        IoError error;
        QVERIFY(!readGltf(bytes, QStringLiteral("/tmp/hostile.gltf"), {}, &c, &error, nullptr));
        const QString message = error.message();
        QVERIFY2(message.startsWith(QStringLiteral("/tmp/hostile.gltf: ")), qPrintable(message));
        QVERIFY2(message.contains(expected, Qt::CaseInsensitive), qPrintable(message));
        QCOMPARE(Document::fingerprint(c), before);
    }

    void missingBinIsNamed()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("model.gltf");
        IoError error;
        QVERIFY(FormatRegistry::writeFile(path, makeTube(4, 2, 2, 1), {}, &error, nullptr));
        QVERIFY(QFile::remove(dir.filePath("model.bin")));
        DocumentContent c;
        QVERIFY(!FormatRegistry::readFile(path, &c, &error, nullptr));
        QVERIFY2(error.message().contains(QStringLiteral("model.bin")),
                 qPrintable(error.message()));
        QVERIFY2(error.message().startsWith(path), qPrintable(error.message()));
    }

    void binOutsideTheFolderIsNotRead()
    {
        // A .gltf may not make the reader open files outside its folder (nor in the working
        // directory, where tinygltf also looks).
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir("sub"));
        QFile bin(dir.filePath("secret.bin"));
        QVERIFY(bin.open(QIODevice::WriteOnly));
        bin.write(QByteArray(44, '\0'));
        bin.close();
        QJsonObject t = triangle();
        t = with(t, {"buffers", "0", "uri"}, "../secret.bin");
        DocumentContent c;
        IoError error;
        QVERIFY(!readGltf(json(t), dir.filePath("sub/x.gltf"), {}, &c, &error, nullptr));
        QVERIFY2(error.message().contains(QStringLiteral("secret.bin")),
                 qPrintable(error.message()));
    }

    void fuzzSeedsAreValid()
    {
        // The fuzz target's seed corpus (tests/fuzz/corpus/gltfreader): small valid files of each
        // kind. MARIONETTE_WRITE_GLTF_CORPUS=1 writes them again from the generators here.
        const QDir corpus(QStringLiteral(MARIONETTE_SOURCE_DIR "/tests/fuzz/corpus/gltfreader"));
        if (qEnvironmentVariableIsSet("MARIONETTE_WRITE_GLTF_CORPUS")) {
            QVERIFY(corpus.mkpath("."));
            auto save = [&corpus](const char *name, const QByteArray &bytes) {
                QFile f(corpus.filePath(QLatin1String(name)));
                QVERIFY(f.open(QIODevice::WriteOnly));
                f.write(bytes);
            };
            save("triangle.gltf", json(triangle()));
            for (const auto &[name, content] :
                 {std::pair{"tube_4x2_j2.glb", makeTube(4, 2, 2, 1)},
                  std::pair{"tube_3x2_j0.glb", makeTube(3, 2, 0, 1)},
                  std::pair{"tube_3x2_j3_floats.glb", makeTube(3, 2, 3, 2, false)}}) {
                GltfOutput out;
                QString problem;
                QVERIFY(writeGltf(content, {}, &out, &problem, nullptr));
                save(name, out.main);
            }
            GltfOutput plain;
            QString problem;
            QVERIFY(writeGltf(makeTube(3, 2, 2, 1), {}, &plain, &problem, nullptr));
            DocumentContent c;
            IoError error;
            GltfReadOptions options;
            options.ignoreProjectData = true;
            QVERIFY(readGltf(plain.main, "x.glb", options, &c, &error, nullptr));
        }
        const QStringList files = corpus.entryList(QDir::Files);
        QVERIFY(files.size() >= 4);
        for (const QString &name : files) {
            QFile f(corpus.filePath(name));
            QVERIFY(f.open(QIODevice::ReadOnly));
            DocumentContent c;
            IoError error;
            GltfReadOptions options;
            options.externalFiles = false;
            QVERIFY2(readGltf(f.readAll(), name, options, &c, &error, nullptr),
                     qPrintable(error.message()));
        }
    }

    void damagedProjectDataFallsBackToPlainGltf()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("p.gltf");
        IoError error;
        const DocumentContent project = makeTube(6, 3, 3, 2);
        QVERIFY(FormatRegistry::writeFile(path, project, {}, &error, nullptr));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray text = f.readAll();
        f.close();
        QVERIFY(text.contains("\"gltf_vertices\""));
        text.replace("\"gltf_vertices\"", "\"gltf_vertices_\"");
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(text);
        f.close();
        DocumentContent c;
        QStringList warnings;
        QVERIFY2(FormatRegistry::readFile(path, &c, &error, &warnings),
                 qPrintable(error.message()));
        QVERIFY2(warnings.join('\n').contains(QStringLiteral("plain glTF")),
                 qPrintable(warnings.join('\n')));
        QCOMPARE(c.mesh.n_faces(), project.mesh.n_faces());
        QCOMPARE(c.rig.jointCount(), project.rig.jointCount());
    }
};

QTEST_GUILESS_MAIN(TestGltfHostile)
#include "tst_gltfhostile.moc"
