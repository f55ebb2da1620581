#pragma once

// Helpers of the glTF / X3D / BVH suites: the independent readers (Khronos' glTF validator
// through Node, Assimp), the skip-or-fail rule for what a machine may lack, where two document
// fingerprints differ, and generated projects.

#include "model/document.h"
#include "model/documentcontent.h"
#include "model/io/formatregistry.h"
#include "model/meshbuilder.h"
#include "model/meshproperties.h"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QtTest>

#include <cmath>
#include <numbers>

namespace gltftest {

using namespace marionette;

/// True on CI (CI=true): a missing tool or data set must fail there, not skip.
inline bool onCi()
{
    return qEnvironmentVariable("CI") == QLatin1String("true");
}

} // namespace gltftest

/// Skips with `message` on a developer's machine; fails on CI, where everything must be there.
#define GLTFTEST_SKIP_OR_FAIL(message)                                                             \
    do {                                                                                           \
        if (gltftest::onCi())                                                                      \
            QFAIL(qPrintable(QStringLiteral("CI=true: ") + (message)));                            \
        QSKIP(qPrintable(message));                                                                \
    } while (false)

namespace gltftest {

inline QString sharedSampleDir()
{
    return QStringLiteral(MARIONETTE_SHARED_DIR "/testdata/ms3d");
}

inline QStringList sharedSamples()
{
    return QDir(sharedSampleDir()).entryList({QStringLiteral("*.ms3d")}, QDir::Files, QDir::Name);
}

/// Where two fingerprints first differ, as the name of the section (for failure messages).
inline QByteArray firstDifference(const QByteArray &a, const QByteArray &b)
{
    qsizetype i = 0;
    while (i < a.size() && i < b.size() && a[i] == b[i])
        ++i;
    if (i == a.size() && i == b.size())
        return "equal";
    QByteArray section = "mesh";
    qsizetype best = -1;
    for (const char *tag :
         {"weights", "source", "vflags", "fgroup", "fflags", "smoothing", "groups", "materials",
          "rig", "joint", "animation", "images", "ms3d", "hanim"}) {
        const qsizetype at = a.left(i).lastIndexOf(tag);
        if (at > best) {
            best = at;
            section = tag;
        }
    }
    return section + " at byte " + QByteArray::number(i);
}

/// Khronos' validator (tools/validate-gltf.mjs) on `path`: its JSON report line, or an empty
/// object with `*why` set when Node or the npm package is not there.
inline QJsonObject validate(const QString &path, QString *why)
{
    const QString script = QStringLiteral(MARIONETTE_SOURCE_DIR "/tools/validate-gltf.mjs");
    const QString package =
        QStringLiteral(MARIONETTE_SOURCE_DIR "/tools/node_modules/gltf-validator/package.json");
    if (!QFile::exists(package)) {
        *why = QStringLiteral("gltf-validator is not installed (tools/dev.sh deps installs it "
                              "into tools/node_modules)");
        return {};
    }
    QProcess node;
    node.start(QStringLiteral("node"), {script, path});
    if (!node.waitForStarted(10000)) {
        *why = QStringLiteral("node is not installed");
        return {};
    }
    node.waitForFinished(120000);
    const QByteArray line = node.readAllStandardOutput().trimmed();
    const QJsonObject report = QJsonDocument::fromJson(line).object();
    if (report.isEmpty())
        *why = QStringLiteral("the validator printed no report: ") +
               QString::fromUtf8(line + node.readAllStandardError());
    return report;
}

inline QByteArray pngBytes(QColor colour, int w = 8, int h = 4)
{
    QImage image(w, h, QImage::Format_RGB32);
    image.fill(colour);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return bytes;
}

/// A grid of `columns` × `rows` quads (two triangles each) bent into a tube, skinned along its
/// length to a chain of `joints` joints with up to 4 smooth influences, in `groups` groups,
/// with per-corner normals and UVs. Vertex count (columns + 1) × (rows + 1).
inline DocumentContent makeTube(int columns, int rows, int joints, int groups,
                                bool percentWeights = true)
{
    DocumentContent c;
    MeshBuilder builder((columns + 1) * (rows + 1), 2 * columns * rows);
    const double height = 1.8;
    for (int r = 0; r <= rows; ++r) {
        for (int col = 0; col <= columns; ++col) {
            const double a = 2 * std::numbers::pi * col / columns;
            builder.addVertex(
                {float(0.2 * std::cos(a)), float(height * r / rows), float(0.2 * std::sin(a))});
        }
    }
    auto index = [columns](int col, int r) { return r * (columns + 1) + col; };
    for (int r = 0; r < rows; ++r) {
        for (int col = 0; col < columns; ++col) {
            const int a = index(col, r), b = index(col + 1, r), d = index(col, r + 1),
                      e = index(col + 1, r + 1);
            std::array<OpenMesh::Vec3f, 3> n;
            std::array<OpenMesh::Vec2f, 3> uv;
            const double angle = 2 * std::numbers::pi * (col + 0.5) / columns;
            n.fill(OpenMesh::Vec3f(float(std::cos(angle)), 0, float(std::sin(angle))));
            uv = {OpenMesh::Vec2f(float(col) / columns, float(r) / rows),
                  OpenMesh::Vec2f(float(col) / columns, float(r + 1) / rows),
                  OpenMesh::Vec2f(float(col + 1) / columns, float(r) / rows)};
            builder.addTriangle(a, d, b, &n, &uv);
            uv = {OpenMesh::Vec2f(float(col + 1) / columns, float(r) / rows),
                  OpenMesh::Vec2f(float(col) / columns, float(r + 1) / rows),
                  OpenMesh::Vec2f(float(col + 1) / columns, float(r + 1) / rows)};
            builder.addTriangle(b, d, e, &n, &uv);
        }
    }
    builder.finish(&c.mesh);
    auto group = meshprops::faceGroup(c.mesh);
    for (size_t f = 0; f < c.mesh.n_faces(); ++f)
        group[f] = int(f * groups / c.mesh.n_faces());
    for (int g = 0; g < groups; ++g) {
        MeshGroup mg;
        mg.name = QStringLiteral("part %1").arg(g);
        mg.materialIndex = g % 2;
        c.groups.push_back(mg);
    }
    for (int m = 0; m < 2; ++m) {
        Material mat;
        mat.name = QStringLiteral("material %1").arg(m);
        mat.diffuse = {0.8f, 0.5f + 0.2f * m, 0.3f, 1.0f};
        mat.shininess = 32.0f * m;
        c.materials.push_back(mat);
    }
    std::vector<RigJoint> rig;
    for (int j = 0; j < joints; ++j) {
        RigJoint joint;
        joint.id = JointId{std::uint32_t(j + 1)};
        joint.parent = JointId{std::uint32_t(j)};
        joint.name = QStringLiteral("joint_%1").arg(j);
        joint.offset = {0.0, j == 0 ? 0.0 : height / joints, 0.0};
        joint.restRotation = {0.0, 0.01 * j, 0.0};
        joint.limits.axis[0] = {-1.0, 1.5};
        joint.type = j % 3 == 2 ? JointType::Hinge : JointType::Ball;
        rig.push_back(joint);
    }
    QString error;
    if (!c.rig.setJoints(rig, &error))
        qFatal("rig: %s", qPrintable(error));
    auto weights = meshprops::weights(c.mesh);
    for (size_t v = 0; v < c.mesh.n_vertices() && joints > 0; ++v) {
        const double y = c.mesh.point(Mesh::VertexHandle(int(v)))[1] / height * (joints - 1);
        std::vector<std::pair<JointId, float>> pairs;
        for (int j = 0; j < joints; ++j) {
            const double d = std::abs(y - j);
            if (d < 1.5)
                pairs.emplace_back(JointId{std::uint32_t(j + 1)}, float(1.5 - d));
        }
        SkinInfluences w = SkinInfluences::fromPairs(pairs);
        weights[v] = percentWeights ? w.quantisedToPercent() : w;
    }
    for (int j = 0; j < joints; j += 2) {
        JointKeys keys;
        for (int k = 0; k < 5; ++k) {
            keys.rotation.push_back({float(k + 1) / 24.0f, {0.1f * k, 0.05f * j, -0.02f * k}});
            if (j == 0)
                keys.translation.push_back({float(k + 1) / 24.0f, {0.0f, 0.01f * k, 0.0f}});
        }
        c.animation.keys.insert(JointId{std::uint32_t(j + 1)}, keys);
    }
    c.animation.totalFrames = 6;
    return c;
}

/// Writes `in` to `path` and reads it back through the registry; false with a warning on error.
inline bool saveAndReload(const DocumentContent &in, const QString &path, DocumentContent *out,
                          QStringList *warnings = nullptr, const WriteOptions &options = {})
{
    IoError error;
    if (!FormatRegistry::writeFile(path, in, options, &error, warnings)) {
        qWarning() << "write:" << error.message();
        return false;
    }
    if (!FormatRegistry::readFile(path, out, &error, warnings)) {
        qWarning() << "read:" << error.message();
        return false;
    }
    return true;
}

} // namespace gltftest
