#pragma once

// Shared by the modelling tests (tst_vertextransforms, tst_meshcreation, tst_meshedits, ...):
// a small rigged, grouped, textured model that starts as an MS3D file gives it (saved and
// reloaded once), the real MilkShape samples, and the three checks every operation must pass:
// one undo step that restores the exact fingerprint, an exact MS3D round trip of the result,
// and OpenMesh's own view of the topology.

#include "commandtestsupport.h"
#include "generatedmeshes.h"

#include "model/commands/editmeshcommand.h"
#include "model/document.h"
#include "model/io/ms3dformat.h"
#include "model/meshproperties.h"
#include "model/modelling/mesheditresult.h"

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

namespace marionette::testing {

/// Where two fingerprints first differ, by section, for failure messages.
inline QByteArray firstDifference(const QByteArray &a, const QByteArray &b)
{
    qsizetype i = 0;
    while (i < a.size() && i < b.size() && a[i] == b[i])
        ++i;
    if (i == a.size() && i == b.size())
        return "equal";
    QByteArray section = "mesh";
    qsizetype best = -1;
    for (const char *tag : {"weights", "source", "vflags", "fgroup", "fflags", "smoothing",
                            "groups", "materials", "rig", "animation", "images", "ms3d", "hanim"}) {
        const qsizetype at = a.left(i).lastIndexOf(tag);
        if (at > best) {
            best = at;
            section = tag;
        }
    }
    return section + " at byte " + QByteArray::number(i);
}

/// `content` saved as MS3D and read back (false with a message on failure).
inline bool ms3dRoundTrip(const DocumentContent &content, DocumentContent *reloaded,
                          QString *message)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("model.ms3d"));
    Ms3dFormat format;
    IoError error;
    QStringList warnings;
    if (!format.write(path, content, {}, &error, &warnings)) {
        *message = QStringLiteral("save: ") + error.message();
        return false;
    }
    if (!format.read(path, reloaded, &error, &warnings)) {
        *message = QStringLiteral("reload: ") + error.message();
        return false;
    }
    return true;
}

/// Saving `content` as MS3D and reading it back gives the same document.
inline void checkRoundTrip(const DocumentContent &content)
{
    DocumentContent reloaded;
    QString message;
    QVERIFY2(ms3dRoundTrip(content, &reloaded, &message), qPrintable(message));
    QCOMPARE(firstDifference(Document::fingerprint(reloaded), Document::fingerprint(content)),
             QByteArray("equal"));
}

/// `content` as a file gives it back (what every fixture starts from).
inline DocumentContent canonical(const DocumentContent &content)
{
    DocumentContent reloaded;
    QString message;
    if (!ms3dRoundTrip(content, &reloaded, &message))
        qFatal("fixture does not save: %s", qPrintable(message));
    return reloaded;
}

/// A closed tube (12 around, 8 along) with the LOA 1 rig and whole-percent weights, two groups
/// (legs below, torso above) with two materials, smoothing group 1, a few hidden triangles
/// and, in a third group, a triangle repeated on the same corners (corner copies).
inline DocumentContent modelContent(int around = 12, int along = 8)
{
    DocumentContent c = testmeshes::riggedBody(around, along, false);
    Mesh &mesh = c.mesh;
    for (SkinInfluences &w : meshprops::weights(mesh))
        w = w.quantisedToPercent();
    c.groups.clear();
    c.groups.push_back({QStringLiteral("legs"), 0, 0, QStringLiteral("lower half"), {}});
    c.groups.push_back({QStringLiteral("torso"), 0, 1, QString(), {}});
    Material skin;
    skin.name = QStringLiteral("skin");
    skin.texture = QStringLiteral("textures/skin.png");
    Material cloth;
    cloth.name = QStringLiteral("cloth");
    cloth.diffuse = {0.2f, 0.3f, 0.8f, 1.0f};
    c.materials = {skin, cloth};
    auto group = meshprops::faceGroup(mesh);
    auto flags = meshprops::faceFlags(mesh);
    auto smoothing = meshprops::smoothingGroup(mesh);
    const int half = static_cast<int>(mesh.n_faces()) / 2;
    for (int f = 0; f < static_cast<int>(mesh.n_faces()); ++f) {
        group[f] = f < half ? 0 : 1;
        flags[f] = f % 17 == 3 ? 2 : 0; // hidden
        smoothing[f] = 1;
    }
    // One more triangle on the corners of face 0, in group 2: OpenMesh cannot share them.
    MeshBuilder builder;
    for (auto v : mesh.vertices())
        builder.addVertex(mesh.point(v));
    for (auto f : mesh.faces()) {
        std::array<OpenMesh::Vec3f, 3> n;
        std::array<OpenMesh::Vec2f, 3> uv;
        int v[3], k = 0;
        for (auto h : mesh.fh_range(f)) {
            v[k] = mesh.to_vertex_handle(h).idx();
            n[k] = mesh.normal(h);
            uv[k++] = mesh.texcoord2D(h);
        }
        builder.addTriangle(v[0], v[1], v[2], &n, &uv);
    }
    const auto h0 = mesh.halfedge_handle(OpenMesh::FaceHandle(0));
    const int a = mesh.to_vertex_handle(h0).idx();
    const int b = mesh.to_vertex_handle(mesh.next_halfedge_handle(h0)).idx();
    const int d = mesh.to_vertex_handle(mesh.prev_halfedge_handle(h0)).idx();
    builder.addTriangle(a, b, d);
    Mesh rebuilt = builder.finish();
    auto weights = meshprops::weights(rebuilt);
    const auto oldWeights = meshprops::weights(mesh);
    const auto source = meshprops::sourceVertex(rebuilt);
    for (size_t v = 0; v < rebuilt.n_vertices(); ++v)
        weights[v] = oldWeights[source[v]];
    auto g2 = meshprops::faceGroup(rebuilt);
    auto f2 = meshprops::faceFlags(rebuilt);
    auto s2 = meshprops::smoothingGroup(rebuilt);
    for (size_t f = 0; f < mesh.n_faces(); ++f) {
        g2[f] = group[f];
        f2[f] = flags[f];
        s2[f] = smoothing[f];
    }
    const size_t extra = mesh.n_faces();
    g2[extra] = 2;
    s2[extra] = 1;
    c.groups.push_back({QStringLiteral("patch"), 0, -1, QString(), {}});
    c.mesh = rebuilt;
    return canonical(c);
}

/// A document holding `content`.
inline std::unique_ptr<Document> documentWith(const DocumentContent &content)
{
    auto doc = std::make_unique<Document>();
    doc->resetContent(content);
    return doc;
}

/// Applies `result` as one EditMeshCommand and checks the three rules: undo gives the exact
/// fingerprint back (and redo the edit, twice), and the edited document survives an MS3D save
/// and reload exactly.
inline void checkEdit(Document &doc, MeshEditResult result)
{
    QVERIFY2(result.ok(), qPrintable(result.error));
    QVERIFY2(result.changes(), "the operation changed nothing");
    QVERIFY(!result.text.isEmpty());
    const QByteArray before = doc.fingerprint();
    const int steps = doc.undoStack()->count();
    PUSH(std::make_unique<EditMeshCommand>(&doc, std::move(result)));
    QCOMPARE(doc.undoStack()->count(), steps + 1);
    checkUndoRedo(doc, before);
    if (QTest::currentTestFailed())
        return;
    checkRoundTrip(doc.content());
}

/// The operation refused, saying why, and an EditMeshCommand of it is refused too.
inline void checkRefused(Document &doc, MeshEditResult result, const char *expected = nullptr)
{
    QVERIFY2(!result.ok(), qPrintable(QStringLiteral("should have been refused: ") + result.text));
    QVERIFY(!result.error.isEmpty());
    if (expected)
        QVERIFY2(result.error.contains(QLatin1String(expected), Qt::CaseInsensitive),
                 qPrintable(result.error));
    REFUSE(doc, std::make_unique<EditMeshCommand>(&doc, std::move(result)));
}

/// Every vertex manifold and no corner copies (OpenMesh's own checks).
inline bool isManifold(const Mesh &mesh)
{
    if (meshprops::sourceVertexCount(mesh) != static_cast<int>(mesh.n_vertices()))
        return false;
    for (auto v : mesh.vertices()) {
        if (!mesh.is_manifold(v))
            return false;
    }
    return true;
}

/// No boundary edge.
inline bool isClosed(const Mesh &mesh)
{
    for (auto h : mesh.halfedges()) {
        if (mesh.is_boundary(h))
            return false;
    }
    return true;
}

/// Volume enclosed by a closed, outward-wound mesh (divergence theorem, in double).
inline double enclosedVolume(const Mesh &mesh)
{
    double volume = 0.0;
    for (auto f : mesh.faces()) {
        Eigen::Vector3d p[3];
        int k = 0;
        for (auto v : mesh.fv_range(f)) {
            const auto q = mesh.point(v);
            p[k++] = Eigen::Vector3d(q[0], q[1], q[2]);
        }
        volume += p[0].dot(p[1].cross(p[2])) / 6.0;
    }
    return volume;
}

inline Eigen::Vector3d point(const Mesh &mesh, int v)
{
    const auto p = mesh.point(OpenMesh::VertexHandle(v));
    return {p[0], p[1], p[2]};
}

/// The real MilkShape samples folder; skips (fails on CI) when it is not there.
#define REQUIRE_SHARED_MS3D(dir)                                                                   \
    const QDir dir(QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d"));                        \
    do {                                                                                           \
        if (!dir.exists()) {                                                                       \
            if (qEnvironmentVariable("CI") == QLatin1String("true"))                               \
                QFAIL("../shared/testdata/ms3d is missing on CI");                                 \
            QSKIP("../shared/testdata/ms3d is not there; the generated models still run");         \
        }                                                                                          \
    } while (false)

/// A real sample read into `content`.
inline bool readSample(const QDir &dir, const QString &name, DocumentContent *content)
{
    Ms3dFormat format;
    IoError error;
    return format.read(dir.filePath(name), content, &error, nullptr);
}

} // namespace marionette::testing
