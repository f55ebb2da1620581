#include "gltfprojectdata.h"

#include "gltfmeshlayout.h"

#include "model/documentcontent.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <bit>
#include <cmath>

namespace marionette {
namespace {

class Text
{
    Q_DECLARE_TR_FUNCTIONS(GltfFormat)
};

// A float as a JSON number (as a double: exact), except what JSON numbers cannot hold bit for
// bit (-0, NaN, infinities: Qt turns -0.0 into 0), which goes as the string "bits:HEX".
QJsonValue exact(float value)
{
    if (std::isfinite(value) && !(value == 0.0f && std::signbit(value)))
        return double(value);
    return QStringLiteral("bits:%1").arg(std::bit_cast<std::uint32_t>(value), 8, 16,
                                         QLatin1Char('0'));
}

bool exactValue(const QJsonValue &value, float *out)
{
    if (value.isDouble()) {
        *out = static_cast<float>(value.toDouble());
        return true;
    }
    const QString s = value.toString();
    bool ok = false;
    const std::uint32_t bits = s.startsWith(QLatin1String("bits:")) ? s.mid(5).toUInt(&ok, 16) : 0;
    if (ok)
        *out = std::bit_cast<float>(bits);
    return ok;
}

float exactOr(const QJsonValue &value, float fallback)
{
    float f = fallback;
    return exactValue(value, &f) ? f : fallback;
}

QJsonArray floats(const float *values, int n)
{
    QJsonArray a;
    for (int i = 0; i < n; ++i)
        a.append(exact(values[i]));
    return a;
}

bool readFloats(const QJsonValue &value, float *out, int n)
{
    const QJsonArray a = value.toArray();
    if (a.size() != n)
        return false;
    for (int i = 0; i < n; ++i) {
        if (!exactValue(a[i], &out[i]))
            return false;
    }
    return true;
}

/// A whole number in [min, max] (JSON numbers are doubles).
bool readInt(const QJsonValue &value, double min, double max, qint64 *out)
{
    if (!value.isDouble())
        return false;
    const double d = value.toDouble();
    if (!(d >= min && d <= max) || std::floor(d) != d)
        return false;
    *out = static_cast<qint64>(d);
    return true;
}

qint64 intOr(const QJsonObject &o, const char *key, double min, double max, qint64 fallback)
{
    qint64 v = fallback;
    return readInt(o.value(QLatin1String(key)), min, max, &v) ? v : fallback;
}

QJsonObject encodeMaterial(const Material &m)
{
    QJsonObject o;
    o[QStringLiteral("name")] = m.name;
    o[QStringLiteral("ambient")] = floats(m.ambient.data(), 4);
    o[QStringLiteral("diffuse")] = floats(m.diffuse.data(), 4);
    o[QStringLiteral("specular")] = floats(m.specular.data(), 4);
    o[QStringLiteral("emissive")] = floats(m.emissive.data(), 4);
    o[QStringLiteral("shininess")] = exact(m.shininess);
    o[QStringLiteral("transparency")] = exact(m.transparency);
    o[QStringLiteral("mode")] = m.mode;
    o[QStringLiteral("texture")] = m.texture;
    o[QStringLiteral("alpha_map")] = m.alphaMap;
    o[QStringLiteral("comment")] = m.comment;
    return o;
}

bool decodeMaterial(const QJsonObject &o, Material *m)
{
    m->name = o.value(QStringLiteral("name")).toString();
    m->shininess = exactOr(o.value(QStringLiteral("shininess")), 0.0f);
    m->transparency = exactOr(o.value(QStringLiteral("transparency")), 1.0f);
    m->mode = static_cast<std::uint8_t>(intOr(o, "mode", 0, 255, 0));
    m->texture = o.value(QStringLiteral("texture")).toString();
    m->alphaMap = o.value(QStringLiteral("alpha_map")).toString();
    m->comment = o.value(QStringLiteral("comment")).toString();
    return readFloats(o.value(QStringLiteral("ambient")), m->ambient.data(), 4) &&
           readFloats(o.value(QStringLiteral("diffuse")), m->diffuse.data(), 4) &&
           readFloats(o.value(QStringLiteral("specular")), m->specular.data(), 4) &&
           readFloats(o.value(QStringLiteral("emissive")), m->emissive.data(), 4);
}

/// A channel's keys as (time, x, y, z) floats in a buffer view, -1 when there are none.
int encodeKeys(const std::vector<AnimationKey> &keys,
               const std::function<int(const QByteArray &)> &addView)
{
    if (keys.empty())
        return -1;
    QByteArray bytes;
    bytes.reserve(qsizetype(keys.size()) * 16);
    for (const AnimationKey &k : keys) {
        bytes.append(reinterpret_cast<const char *>(&k.time), 4);
        bytes.append(reinterpret_cast<const char *>(k.value.data()), 12);
    }
    return addView(bytes);
}

} // namespace

QJsonObject encodeGltfProjectData(const DocumentContent &content, const GltfMeshLayout &layout,
                                  const GltfProjectArrays &arrays,
                                  const std::function<int(const QByteArray &)> &addView)
{
    QJsonObject root;
    root[QStringLiteral("format")] = QStringLiteral("marionette-gltf");
    root[QStringLiteral("version")] = GltfProjectData::kVersion;

    MarionetteBlock block;
    block.hanimTemplate = content.hanimTemplate;
    block.inHanimFrame = content.inHanimFrame;
    block.unitsPerMetre = content.unitsPerMetre;
    block.referenceImages = content.referenceImages;
    QJsonArray joints;
    for (const RigJoint &j : content.rig.joints()) {
        block.joints.push_back(
            {j.name, j.hanimName, j.type, j.axis, j.limits, j.pose, j.offset, j.restRotation});
        QJsonObject o;
        o[QStringLiteral("id")] = double(j.id.value);
        o[QStringLiteral("parent")] = double(j.parent.value);
        if (!j.comment.isEmpty())
            o[QStringLiteral("comment")] = j.comment;
        o[QStringLiteral("color")] = floats(j.color.data(), 3);
        o[QStringLiteral("has_color")] = j.hasColor;
        o[QStringLiteral("ms3d_flags")] = j.ms3dFlags;
        if (!j.unresolvedParentName.isEmpty())
            o[QStringLiteral("unresolved_parent")] = j.unresolvedParentName;
        joints.append(o);
    }
    root[QStringLiteral("project")] = block.toJson();
    std::vector<double> doubles{content.unitsPerMetre};
    for (const RigJoint &j : content.rig.joints()) {
        for (const Eigen::Vector3d *v : {&j.offset, &j.restRotation, &j.axis, &j.pose})
            doubles.insert(doubles.end(), v->data(), v->data() + 3);
        for (const AxisLimit &a : j.limits.axis)
            doubles.insert(doubles.end(), {a.min, a.max});
    }
    for (const ReferenceImage &r : content.referenceImages)
        doubles.insert(doubles.end(), {r.centre.x(), r.centre.y(), r.width, r.opacity});
    root[QStringLiteral("exact_doubles")] =
        addView(QByteArray(reinterpret_cast<const char *>(doubles.data()),
                           qsizetype(doubles.size() * sizeof(double))));
    root[QStringLiteral("joints")] = joints;

    QJsonArray groups;
    for (size_t g = 0; g < content.groups.size(); ++g) {
        const MeshGroup &group = content.groups[g];
        QJsonObject o;
        o[QStringLiteral("name")] = group.name;
        o[QStringLiteral("flags")] = group.flags;
        o[QStringLiteral("material")] = group.materialIndex;
        o[QStringLiteral("comment")] = group.comment;
        o[QStringLiteral("triangle_order")] =
            g < arrays.groupTriangleOrder.size() ? arrays.groupTriangleOrder[g] : -1;
        groups.append(o);
    }
    root[QStringLiteral("groups")] = groups;
    QJsonArray materials;
    for (const Material &m : content.materials)
        materials.append(encodeMaterial(m));
    root[QStringLiteral("materials")] = materials;

    QJsonObject animation;
    animation[QStringLiteral("fps")] = exact(content.animation.fps);
    animation[QStringLiteral("current_time")] = exact(content.animation.currentTime);
    animation[QStringLiteral("total_frames")] = content.animation.totalFrames;
    // Every keyed joint, in id order (keys of joints not in the rig survive too: the
    // fingerprint counts them).
    QJsonArray keys;
    std::vector<JointId> keyed(content.animation.keys.keyBegin(), content.animation.keys.keyEnd());
    std::sort(keyed.begin(), keyed.end());
    for (JointId id : keyed) {
        const JointKeys &k = content.animation.keys.value(id);
        keys.append(
            QJsonObject{{QStringLiteral("joint"), double(id.value)},
                        {QStringLiteral("rotation"), encodeKeys(k.rotation, addView)},
                        {QStringLiteral("translation"), encodeKeys(k.translation, addView)}});
    }
    animation[QStringLiteral("keys")] = keys;
    root[QStringLiteral("animation")] = animation;

    const Ms3dModelInfo &info = content.ms3d;
    root[QStringLiteral("ms3d")] =
        QJsonObject{{QStringLiteral("version"), info.version},
                    {QStringLiteral("joint_size"), exact(info.jointSize)},
                    {QStringLiteral("transparency_mode"), info.transparencyMode},
                    {QStringLiteral("alpha_ref"), exact(info.alphaRef)},
                    {QStringLiteral("model_comment"), info.modelComment},
                    {QStringLiteral("has_model_comment"), info.hasModelComment},
                    {QStringLiteral("vertex_extra_sub_version"), info.vertexExtraSubVersion},
                    {QStringLiteral("optional_blocks"), info.optionalBlocks}};

    QJsonArray primitiveGroups;
    for (const GltfMeshLayout::Primitive &p : layout.primitives)
        primitiveGroups.append(p.group);
    QJsonObject mesh;
    mesh[QStringLiteral("vertices")] = layout.sourceVertexCount;
    mesh[QStringLiteral("faces")] = layout.faceCount;
    mesh[QStringLiteral("gltf_vertices")] = layout.vertexCount();
    mesh[QStringLiteral("primitive_groups")] = primitiveGroups;
    mesh[QStringLiteral("vertex_source")] = arrays.vertexSource;
    mesh[QStringLiteral("face_of_triangle")] = arrays.faceOfTriangle;
    mesh[QStringLiteral("vertex_flags")] = arrays.vertexFlags;
    mesh[QStringLiteral("stored_ms3d_weights")] = arrays.storedMs3dWeights;
    mesh[QStringLiteral("face_flags")] = arrays.faceFlags;
    mesh[QStringLiteral("smoothing")] = arrays.smoothing;
    mesh[QStringLiteral("loose_vertices")] = arrays.looseVertices;
    mesh[QStringLiteral("normal_fixes")] = arrays.normalFixes;
    mesh[QStringLiteral("weights")] = arrays.weights;
    root[QStringLiteral("mesh")] = mesh;
    return root;
}

bool decodeGltfProjectData(const QJsonObject &root, GltfProjectData *out, QString *problem,
                           QStringList *warnings)
{
    auto fail = [problem](const QString &why) {
        *problem = why;
        return false;
    };
    if (root.value(QStringLiteral("format")).toString() != QLatin1String("marionette-gltf"))
        return fail(Text::tr("its Marionette data has an unknown format"));
    const qint64 version = intOr(root, "version", 1, 1e9, 0);
    if (version < 1)
        return fail(Text::tr("its Marionette data has no valid version"));
    if (version > GltfProjectData::kVersion && warnings)
        warnings->append(Text::tr("the Marionette data was written by a newer version; what this "
                                  "version understands was read"));
    GltfProjectData d;
    if (!MarionetteBlock::fromJson(root.value(QStringLiteral("project")).toObject(), &d.block,
                                   warnings))
        return fail(Text::tr("its Marionette project block is damaged"));

    for (const QJsonValue &value : root.value(QStringLiteral("joints")).toArray()) {
        const QJsonObject o = value.toObject();
        GltfProjectData::Joint j;
        qint64 id = 0, parent = 0;
        if (!readInt(o.value(QStringLiteral("id")), 1, 4294967295.0, &id) ||
            !readInt(o.value(QStringLiteral("parent")), 0, 4294967295.0, &parent) ||
            !readFloats(o.value(QStringLiteral("color")), j.color.data(), 3))
            return fail(Text::tr("its Marionette joint data is damaged"));
        j.id = static_cast<std::uint32_t>(id);
        j.parent = static_cast<std::uint32_t>(parent);
        j.comment = o.value(QStringLiteral("comment")).toString();
        j.hasColor = o.value(QStringLiteral("has_color")).toBool();
        j.ms3dFlags = static_cast<std::uint8_t>(intOr(o, "ms3d_flags", 0, 255, 0));
        j.unresolvedParentName = o.value(QStringLiteral("unresolved_parent")).toString();
        d.joints.push_back(j);
    }
    for (const QJsonValue &value : root.value(QStringLiteral("groups")).toArray()) {
        const QJsonObject o = value.toObject();
        MeshGroup g;
        g.name = o.value(QStringLiteral("name")).toString();
        g.flags = static_cast<std::uint8_t>(intOr(o, "flags", 0, 255, 0));
        g.materialIndex = static_cast<int>(intOr(o, "material", -2147483648.0, 2147483647.0, -1));
        g.comment = o.value(QStringLiteral("comment")).toString();
        d.groups.push_back(g);
        d.arrays.groupTriangleOrder.push_back(
            static_cast<int>(intOr(o, "triangle_order", -1, 2147483647.0, -1)));
    }
    for (const QJsonValue &value : root.value(QStringLiteral("materials")).toArray()) {
        Material m;
        if (!decodeMaterial(value.toObject(), &m))
            return fail(Text::tr("its Marionette material data is damaged"));
        d.materials.push_back(m);
    }

    const QJsonObject animation = root.value(QStringLiteral("animation")).toObject();
    d.animation.fps = exactOr(animation.value(QStringLiteral("fps")), 24.0f);
    d.animation.currentTime = exactOr(animation.value(QStringLiteral("current_time")), 1.0f);
    d.animation.totalFrames =
        static_cast<int>(intOr(animation, "total_frames", -2147483648.0, 2147483647.0, 30));
    for (const QJsonValue &value : animation.value(QStringLiteral("keys")).toArray()) {
        const QJsonObject o = value.toObject();
        qint64 id = 0, rotation = -1, translation = -1;
        if (!readInt(o.value(QStringLiteral("joint")), 0, 4294967295.0, &id) ||
            !readInt(o.value(QStringLiteral("rotation")), -1, 2147483647.0, &rotation) ||
            !readInt(o.value(QStringLiteral("translation")), -1, 2147483647.0, &translation))
            return fail(Text::tr("its Marionette animation data is damaged"));
        d.keyViews.push_back({static_cast<std::uint32_t>(id), static_cast<int>(rotation),
                              static_cast<int>(translation)});
    }

    const QJsonObject ms3d = root.value(QStringLiteral("ms3d")).toObject();
    d.ms3d.version = static_cast<int>(intOr(ms3d, "version", 0, 1e9, 4));
    d.ms3d.jointSize = exactOr(ms3d.value(QStringLiteral("joint_size")), 1.0f);
    d.ms3d.transparencyMode =
        static_cast<int>(intOr(ms3d, "transparency_mode", -2147483648.0, 2147483647.0, 0));
    d.ms3d.alphaRef = exactOr(ms3d.value(QStringLiteral("alpha_ref")), 0.5f);
    d.ms3d.modelComment = ms3d.value(QStringLiteral("model_comment")).toString();
    d.ms3d.hasModelComment = ms3d.value(QStringLiteral("has_model_comment")).toBool();
    d.ms3d.vertexExtraSubVersion =
        static_cast<int>(intOr(ms3d, "vertex_extra_sub_version", 0, 1e9, 0));
    d.ms3d.optionalBlocks = static_cast<int>(intOr(ms3d, "optional_blocks", 0, 4, 4));

    d.arrays.exactDoubles = static_cast<int>(intOr(root, "exact_doubles", -1, 2147483647.0, -1));
    const QJsonObject mesh = root.value(QStringLiteral("mesh")).toObject();
    qint64 vertices = 0, faces = 0, gltfVertices = 0;
    if (!readInt(mesh.value(QStringLiteral("vertices")), 0, 2147483647.0, &vertices) ||
        !readInt(mesh.value(QStringLiteral("faces")), 0, 2147483647.0, &faces) ||
        !readInt(mesh.value(QStringLiteral("gltf_vertices")), 0, 2147483647.0, &gltfVertices))
        return fail(Text::tr("its Marionette mesh data is damaged"));
    d.sourceVertexCount = static_cast<int>(vertices);
    d.faceCount = static_cast<int>(faces);
    d.gltfVertexCount = static_cast<int>(gltfVertices);
    for (const QJsonValue &value : mesh.value(QStringLiteral("primitive_groups")).toArray()) {
        qint64 g = 0;
        if (!readInt(value, -2147483648.0, 2147483647.0, &g))
            return fail(Text::tr("its Marionette mesh data is damaged"));
        d.primitiveGroups.push_back(static_cast<int>(g));
    }
    auto view = [&mesh](const char *key) {
        return static_cast<int>(intOr(mesh, key, -1, 2147483647.0, -1));
    };
    d.arrays.vertexSource = view("vertex_source");
    d.arrays.faceOfTriangle = view("face_of_triangle");
    d.arrays.vertexFlags = view("vertex_flags");
    d.arrays.storedMs3dWeights = view("stored_ms3d_weights");
    d.arrays.faceFlags = view("face_flags");
    d.arrays.smoothing = view("smoothing");
    d.arrays.looseVertices = view("loose_vertices");
    d.arrays.normalFixes = view("normal_fixes");
    d.arrays.weights = view("weights");
    *out = std::move(d);
    return true;
}

} // namespace marionette
