#pragma once

// Small model files for the CLI tests, built at the raw MS3D level (Ms3dFile + writeMs3d) so
// that every count, weight and comment is known by construction, plus a hand-written OBJ.

#include "model/io/marionetteblock.h"
#include "model/io/ms3dfile.h"
#include "model/io/ms3dweights.h"
#include "model/io/ms3dwriter.h"

#include <QDir>
#include <QFile>
#include <QString>
#include <QStringList>

#include <initializer_list>
#include <utility>
#include <vector>

namespace clitest {

/// A vertex at `p` with the given (joint, percent) influences (percents summing to 100; none =
/// unskinned), encoded the way MS3D stores them.
inline void addVertex(marionette::Ms3dFile *file, float x, float y, float z,
                      std::initializer_list<std::pair<int, int>> influences)
{
    using namespace marionette;
    std::vector<Ms3dInfluence> in;
    for (const auto &[joint, percent] : influences)
        in.push_back({joint, percent / 100.0f});
    const Ms3dEncodedWeights e = encodeMs3dInfluences(in.data(), static_cast<int>(in.size()));
    Ms3dVertex v;
    v.position[0] = x;
    v.position[1] = y;
    v.position[2] = z;
    v.boneId = e.boneId;
    file->vertices.push_back(v);
    Ms3dVertexExtraRecord r;
    for (int k = 0; k < 3; ++k) {
        r.boneIds[k] = e.boneIds[k];
        r.weights[k] = e.weights[k];
    }
    file->vertexExtra.records.push_back(r);
}

inline void addTriangle(marionette::Ms3dFile *file, int a, int b, int c, int group)
{
    marionette::Ms3dTriangle t;
    t.vertexIndices[0] = quint16(a);
    t.vertexIndices[1] = quint16(b);
    t.vertexIndices[2] = quint16(c);
    for (auto &n : t.normals)
        n[2] = 1.0f;
    t.groupIndex = quint8(group);
    file->groups[group].triangleIndices.push_back(quint16(file->triangles.size()));
    file->triangles.push_back(t);
}

inline marionette::Ms3dJoint joint(const char *name, const char *parent, float x, float y, float z,
                                   float rx = 0, float ry = 0, float rz = 0)
{
    marionette::Ms3dJoint j;
    j.name = name;
    j.parentName = parent;
    j.position[0] = x;
    j.position[1] = y;
    j.position[2] = z;
    j.rotation[0] = rx;
    j.rotation[1] = ry;
    j.rotation[2] = rz;
    return j;
}

/// Turns on the 1.8 blocks after the comments (vertex extra sub-version 2, joint colours,
/// model extra); the caller has filled one vertex extra record per vertex.
inline void finish18(marionette::Ms3dFile *file)
{
    file->comments.present = true;
    file->vertexExtra.present = true;
    file->vertexExtra.subVersion = 2;
    file->jointExtra.present = true;
    file->jointExtra.colors.clear();
    for (qsizetype i = 0; i < file->joints.size(); ++i)
        file->jointExtra.colors.push_back({0.5f, 0.5f, 0.5f});
    file->modelExtra.present = true;
}

/// Counts of infoModel(), stated by construction.
struct InfoModelFacts
{
    static constexpr int vertices = 7, triangles = 4, groups = 2, materials = 3, joints = 4;
    static constexpr int rotationKeys = 4, positionKeys = 2;
    /// Vertices with 0, 1, 2, 3, 4 influences.
    static constexpr int influences[5] = {1, 2, 1, 1, 2};
    /// Group, material, joint and model comments.
    static constexpr int comments[4] = {2, 1, 3, 1};
};

/// 7 vertices with 0, 1, 1, 2, 3, 4, 4 influences; 4 triangles in 2 groups; 3 materials;
/// a chain of 4 joints with 4 rotation and 2 position keys; comments 2/1/3/1.
inline marionette::Ms3dFile infoModel()
{
    using namespace marionette;
    Ms3dFile f;
    f.groups.resize(2);
    f.groups[0].name = "body";
    f.groups[0].materialIndex = 0;
    f.groups[1].name = "head";
    f.groups[1].materialIndex = 2;
    for (const char *name : {"skin", "cloth", "hair"}) {
        Ms3dMaterial m;
        m.name = name;
        f.materials.push_back(m);
    }
    f.joints = {joint("root", "", 0, 0, 0), joint("spine", "root", 0, 1, 0),
                joint("neck", "spine", 0, 1, 0), joint("head", "neck", 0, 0.5f, 0)};
    f.joints[0].rotationKeys = {{0.0f, {0, 0, 0}}, {1.0f, {0.1f, 0, 0}}, {2.0f, {0, 0, 0}}};
    f.joints[0].translationKeys = {{0.0f, {0, 0, 0}}, {2.0f, {0, 0.1f, 0}}};
    f.joints[2].rotationKeys = {{1.0f, {0, 0.2f, 0}}};
    addVertex(&f, 0, 0, 0, {});
    addVertex(&f, 1, 0, 0, {{0, 100}});
    addVertex(&f, 0, 1, 0, {{1, 100}});
    addVertex(&f, 1, 1, 0, {{1, 60}, {2, 40}});
    addVertex(&f, 0, 2, 0, {{1, 50}, {2, 30}, {3, 20}});
    addVertex(&f, 1, 2, 0, {{0, 40}, {1, 30}, {2, 20}, {3, 10}});
    addVertex(&f, 0, 3, 0, {{3, 25}, {2, 25}, {1, 25}, {0, 25}});
    addTriangle(&f, 0, 1, 2, 0);
    addTriangle(&f, 1, 3, 2, 0);
    addTriangle(&f, 2, 3, 4, 1);
    addTriangle(&f, 4, 5, 6, 1);
    f.comments.groupComments = {{0, "group zero"}, {1, "group one"}};
    f.comments.materialComments = {{2, "hair material"}};
    f.comments.jointComments = {{0, "the root"}, {1, "spine"}, {3, "head joint"}};
    f.comments.hasModelComment = true;
    f.comments.modelComment = "made by the CLI tests";
    finish18(&f);
    return f;
}

/// Two joints: "a" at the origin, "b" at (0, 1, 0) with rest rotation Rz(90°). Vertices 0, 1 on
/// a, 2, 3, 4 on b, 5 half and half. With `limits`, the model comment carries a Marionette block
/// limiting b to x ∈ [-45°, 45°].
inline marionette::Ms3dFile twoJointModel(bool limits = false)
{
    using namespace marionette;
    Ms3dFile f;
    f.groups.resize(1);
    f.groups[0].name = "arm";
    const float quarter = 1.57079632679489662f;
    f.joints = {joint("a", "", 0, 0, 0), joint("b", "a", 0, 1, 0, 0, 0, quarter)};
    addVertex(&f, 0, 0, 0, {{0, 100}});
    addVertex(&f, 1, 0, 0, {{0, 100}});
    addVertex(&f, 0, 2, 0, {{1, 100}});
    addVertex(&f, 1, 1, 0, {{1, 100}});
    addVertex(&f, 0, 1, 1, {{1, 100}});
    addVertex(&f, 1, 1, 1, {{0, 50}, {1, 50}});
    addTriangle(&f, 0, 1, 3, 0);
    addTriangle(&f, 2, 3, 4, 0);
    addTriangle(&f, 4, 3, 5, 0);
    addTriangle(&f, 0, 3, 2, 0);
    if (limits) {
        MarionetteBlock block;
        MarionetteJointData a;
        a.name = QStringLiteral("a");
        MarionetteJointData b;
        b.name = QStringLiteral("b");
        b.limits.axis[0].min = -0.25 * 3.14159265358979323846;
        b.limits.axis[0].max = 0.25 * 3.14159265358979323846;
        b.offset = {0, 1, 0};
        b.restRotation = {0, 0, 0.5 * 3.14159265358979323846};
        block.joints = {a, b};
        f.comments.hasModelComment = true;
        f.comments.modelComment = MarionetteBlock::join(QByteArray(), block.encode());
    }
    finish18(&f);
    return f;
}

/// Writes `file` to dir/name; the path, or an empty string if writing failed.
inline QString writeModel(const QDir &dir, const QString &name, const marionette::Ms3dFile &file,
                          bool compatible = false)
{
    marionette::Ms3dWriteOptions options;
    options.compatible = compatible;
    const QByteArray bytes = marionette::writeMs3d(file, options);
    if (bytes.isEmpty())
        return {};
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(bytes) != bytes.size())
        return {};
    return path;
}

/// The "v x y z" lines of an OBJ file, in order.
inline std::vector<std::array<double, 3>> objVertices(const QString &path)
{
    std::vector<std::array<double, 3>> out;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return out;
    while (!f.atEnd()) {
        const QList<QByteArray> parts = f.readLine().simplified().split(' ');
        if (parts.size() >= 4 && parts[0] == "v")
            out.push_back({parts[1].toDouble(), parts[2].toDouble(), parts[3].toDouble()});
    }
    return out;
}

/// Number of "f" lines of an OBJ file.
inline int objFaceCount(const QString &path)
{
    int n = 0;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return -1;
    while (!f.atEnd())
        n += f.readLine().startsWith("f ") ? 1 : 0;
    return n;
}

} // namespace clitest
